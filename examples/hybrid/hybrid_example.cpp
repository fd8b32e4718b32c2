#include "hybrid_example.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "gl_raster.h"
#include "gnomon/engine/image_io.h"
#include "gnomon/engine/job_system.h"
#include "gnomon/engine/scene_loader.h"
#include "gnomon/engine/world_triangles.h"
#include "gnomon/shadow_system.h"

namespace gnomon::example {
namespace {

// The scene's first glTF camera (it looks down its node's -Z, +Y up), else a view from above
// the front of its bounds.
void sceneView(const engine::Scene& scene, glm::vec3& eye, glm::vec3& target, glm::vec3& up,
               float& fovY) {
    std::vector<glm::mat4> world;
    scene.computeWorldMatrices(world);
    for (const engine::SceneCamera& c : scene.cameras) {
        if (c.node < 0 || std::size_t(c.node) >= world.size()) continue;
        const glm::mat4& m = world[std::size_t(c.node)];
        eye = glm::vec3(m[3]);
        target = eye + glm::normalize(glm::vec3(m * glm::vec4(0, 0, -1, 0)));
        up = glm::normalize(glm::vec3(m * glm::vec4(0, 1, 0, 0)));
        fovY = c.fovYDegrees;
        return;
    }
    const engine::Bounds b = scene.worldBounds();
    const float r = std::max(0.5f * glm::length(b.extent()), 1e-3f);
    target = b.center();
    eye = target + 2.2f * r * glm::normalize(glm::vec3(0.6f, 0.5f, 0.9f));
    up = {0, 1, 0};
    fovY = 50.0f;
}

// One light of each kind, placed for the courtyard (demo/courtyard/light_rig.cpp): a torch by
// the gate, the lamp over the fountain, and the sun 35 degrees along its circle (at 0 degrees
// it travels in a plane parallel to the north and south walls, which it then only grazes: every
// pixel of them a tie of the facing test).
std::vector<Light> exampleLights() {
    Light torch;
    torch.type = LightType::kPoint;
    torch.position = {3.2f, 3.2f, 18.4f};
    torch.color = {0.60f, 0.34f, 0.12f};
    Light lamp;
    lamp.type = LightType::kSpot;
    lamp.position = {8.0f, 5.6f, 8.0f};
    lamp.direction = glm::vec3(1.5f, 0.0f, 1.5f) - lamp.position;
    lamp.coneAngleDegrees = 60.0f;
    lamp.color = {0.40f, 0.46f, 0.58f};
    Light sun;
    sun.type = LightType::kDirectional;
    sun.direction = -glm::vec3(14.0f * std::cos(0.61f), 30.0f, 14.0f * std::sin(0.61f));
    sun.color = {1.0f, 0.93f, 0.80f};
    return {torch, lamp, sun};
}

// Rows of `lights` images, bottom first, into top first.
std::vector<std::uint8_t> topFirst(const std::vector<std::uint8_t>& masks, std::uint32_t w,
                                   std::uint32_t h, std::size_t lights) {
    std::vector<std::uint8_t> out(masks.size());
    for (std::size_t l = 0; l < lights; ++l)
        for (std::uint32_t y = 0; y < h; ++y)
            std::copy_n(masks.begin() + std::ptrdiff_t((l * h + y) * w), w,
                        out.begin() + std::ptrdiff_t((l * h + (h - 1 - y)) * w));
    return out;
}

}  // namespace

ExampleResult runHybridExample(const ExampleOptions& o) {
    ExampleResult r;
    engine::LoadResult loaded = engine::loadScene(o.scene);
    if (!loaded.ok) {
        r.error = loaded.error;
        return r;
    }
    engine::JobSystem jobs(o.threads);
    std::vector<glm::mat4> world;
    loaded.scene.computeWorldMatrices(world);
    engine::WorldTriangles flat;
    flat.flatten(loaded.scene, world, jobs);
    const TriangleInput triangles = flat.view();
    r.triangles = triangles.count;
    r.lights = exampleLights();
    const std::size_t pixels = std::size_t(o.width) * o.height;

    // The engine's camera, as an engine holds it: OpenGL view and projection matrices.
    glm::vec3 eye, target, up;
    float fovY = 60.0f;
    sceneView(loaded.scene, eye, target, up, fovY);
    const glm::mat4 view = glm::lookAt(eye, target, up);
    const glm::mat4 projection = glm::perspective(
        glm::radians(fovY), float(o.width) / float(o.height), o.nearPlane, o.farPlane);

    // 1. The engine's rasterizer: depth, normals and (for the measurement only) triangle ids.
    std::unique_ptr<GlRaster> gl = GlRaster::create(o.width, o.height, r.error);
    if (!gl) return r;
    r.renderer = gl->rendererName();
    if (r.error = gl->upload(triangles); !r.error.empty()) return r;
    SurfaceBuffers surface;
    gl->drawSurfaces(projection * view, surface);
    r.depth = measureDepthPrecision(surface, triangles, view, projection, o.width, o.height);

    // 2. Gnomon traces the shadow rays of exactly those pixels. The buffers are handed over as
    //    read back: OpenGL's row order, RGBA normals (a 16-byte pixel stride).
    HybridInput in;
    in.triangles = triangles;
    in.lights = r.lights;
    if (!cameraFromGlMatrices(view, projection, o.width, o.height, in.camera, in.depth.nearPlane,
                              in.depth.farPlane)) {
        r.error = "the OpenGL matrices are not a lookAt view and a symmetric perspective";
        return r;
    }
    in.depth.encoding = DepthEncoding::kGlWindow;
    in.depth.pixels = {.data = surface.depth.data(), .bottomRowFirst = true};
    in.normals = {
        .data = surface.normals.data(), .pixelStride = 4 * sizeof(float), .bottomRowFirst = true};
    std::vector<std::uint8_t> masks(r.lights.size() * pixels);
    const HybridOutput out{.masks = masks.data(), .bottomRowFirst = true};
    ShadowSystem shadows;
    // Twice, as in an engine's frame loop: the first frame grows the grids and scratch, the
    // second is the steady state the statistics describe.
    RenderResult hybrid = shadows.renderShadowMasks(in, jobs, out, &r.hybridStats);
    if (hybrid.ok()) hybrid = shadows.renderShadowMasks(in, jobs, out, &r.hybridStats);
    if (!hybrid.ok()) {
        r.error = "renderShadowMasks: " + hybrid.message;
        return r;
    }
    r.hybridMessage = hybrid.message;

    // 3. The engine's shading pass with the masks, tone-mapped like Gnomon's first frame.
    float top = shadows.options().ambient;
    for (const Light& l : r.lights)
        top += std::max(l.color.r, std::max(l.color.g, l.color.b));
    std::vector<std::uint8_t> rgba;
    r.error = gl->shade(projection * view, eye, r.lights, masks.data(), shadows.options().ambient,
                        1.0f / top, rgba);
    if (!r.error.empty()) return r;
    if (!o.hybridPng.empty())
        if (r.error = engine::writePng(o.hybridPng, rgba.data(), o.width, o.height);
            !r.error.empty())
            return r;

    // 4. The full Gnomon frame of the same view, for comparison.
    std::vector<std::uint8_t> fullColor(4 * pixels), fullMasks(r.lights.size() * pixels);
    std::vector<float> fullDepth(pixels);
    FrameInput frame;
    frame.triangles = triangles;
    frame.camera = {.eye = eye,
                    .target = target,
                    .up = up,
                    .fovYDegrees = fovY,
                    .width = o.width,
                    .height = o.height};
    frame.lights = r.lights;
    const FrameOutput full{
        .color = fullColor.data(), .depth = fullDepth.data(), .masks = fullMasks.data()};
    ShadowSystem reference;
    RenderResult f = reference.renderFrame(frame, jobs, full, &r.fullStats);
    if (f.ok()) f = reference.renderFrame(frame, jobs, full, &r.fullStats);  // steady state too
    if (!f.ok()) {
        r.error = "renderFrame: " + f.message;
        return r;
    }
    if (!o.gnomonPng.empty())
        if (r.error = engine::writePng(o.gnomonPng, fullColor.data(), o.width, o.height);
            !r.error.empty())
            return r;
    r.engineNormals =
        compareMasks(fullMasks.data(), topFirst(masks, o.width, o.height, r.lights.size()).data(),
                     fullDepth.data(), o.width, o.height, r.lights.size());

    // 5. The same without the normals: Gnomon derives them from the depth neighbourhood.
    in.normals = {};
    if (const RenderResult d = shadows.renderShadowMasks(in, jobs, out); !d.ok()) {
        r.error = "renderShadowMasks without normals: " + d.message;
        return r;
    }
    r.derivedNormals =
        compareMasks(fullMasks.data(), topFirst(masks, o.width, o.height, r.lights.size()).data(),
                     fullDepth.data(), o.width, o.height, r.lights.size());
    return r;
}

}  // namespace gnomon::example
