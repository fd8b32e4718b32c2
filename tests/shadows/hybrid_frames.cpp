#include "hybrid_frames.h"

#include <glm/geometric.hpp>

namespace gnomon::testing {

FullFrame renderFull(ShadowSystem& system, const TriangleInput& triangles, const Camera& camera,
                     std::span<const Light> lights, TaskScheduler& scheduler) {
    const std::size_t n = std::size_t(camera.width) * camera.height;
    FullFrame f;
    // Filled with a value no output has, so a pixel left unwritten shows.
    f.color.assign(4 * n, 0x5a);
    f.depth.assign(n, -7.0f);
    f.ids.assign(n, 0x5a5a5a5au);
    f.masks.assign(lights.size() * n, 0x5a);
    FrameInput in;
    in.triangles = triangles;
    in.camera = camera;
    in.lights = lights;
    FrameOutput out;
    out.color = f.color.data();
    out.depth = f.depth.data();
    out.triangleIds = f.ids.data();
    out.masks = f.masks.data();
    f.result = system.renderFrame(in, scheduler, out, &f.stats);
    return f;
}

std::vector<glm::vec3> geometricNormals(const TriangleInput& triangles,
                                        std::span<const std::uint32_t> ids) {
    std::vector<glm::vec3> normals(ids.size(), glm::vec3(0.0f));
    for (std::size_t i = 0; i < ids.size(); ++i) {
        if (ids[i] == kNoTriangle) continue;
        const glm::vec3* v = triangles.positions + 3 * std::size_t(ids[i]);
        normals[i] = glm::normalize(glm::cross(v[1] - v[0], v[2] - v[0]));
    }
    return normals;
}

HybridInput hybridInput(const TriangleInput& triangles, const Camera& camera,
                        std::span<const Light> lights, const std::vector<float>& depth,
                        const std::vector<glm::vec3>* normals) {
    HybridInput in;
    in.triangles = triangles;
    in.camera = camera;
    in.lights = lights;
    in.depth.pixels.data = depth.data();
    in.depth.encoding = DepthEncoding::kRayDistance;
    if (normals) in.normals.data = normals->data();
    return in;
}

std::vector<std::uint8_t> renderMasks(ShadowSystem& system, const HybridInput& input,
                                      TaskScheduler& scheduler, RenderResult* result,
                                      FrameStats* stats) {
    std::vector<std::uint8_t> masks(
        input.lights.size() * std::size_t(input.camera.width) * input.camera.height, 0x5a);
    HybridOutput out;
    out.masks = masks.data();
    const RenderResult r = system.renderShadowMasks(input, scheduler, out, stats);
    if (result) *result = r;
    return masks;
}

}  // namespace gnomon::testing
