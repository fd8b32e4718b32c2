#include "asset_scenes.h"

#include <algorithm>
#include <vector>

#include <glm/geometric.hpp>

#include "gnomon/engine/job_system.h"
#include "gnomon/engine/scene_loader.h"
#include "gnomon/engine/world_triangles.h"

namespace gnomon::testing {

namespace {

struct Loaded {
    TestScene scene;
    engine::Scene source;
    engine::Bounds bounds;
};

std::optional<Loaded> load(const std::filesystem::path& path, std::string& why) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        why = path.string() + " is missing";
        return std::nullopt;
    }
    engine::LoadResult r = engine::loadScene(path);
    if (!r.ok) {
        why = "cannot load " + r.error;
        return std::nullopt;
    }
    Loaded out;
    out.source = std::move(r.scene);
    std::vector<glm::mat4> world;
    out.source.computeWorldMatrices(world);
    engine::JobSystem jobs(1);
    engine::WorldTriangles flat;
    flat.flatten(out.source, world, jobs);
    const TriangleInput in = flat.view();
    out.scene.name = path.filename().string();
    out.scene.positions.assign(in.positions, in.positions + 3 * in.count);
    if (in.flags != nullptr)
        out.scene.flags.assign(in.flags, in.flags + in.count);
    else
        out.scene.flags.assign(in.count, 0);
    for (const glm::vec3& p : out.scene.positions)
        out.bounds.extend(p);
    if (in.count == 0) {
        why = path.string() + " has no triangles";
        return std::nullopt;
    }
    return out;
}

// The first glTF camera: it looks down its node's local -Z with +Y up.
std::optional<Camera> gltfCamera(const engine::Scene& scene) {
    if (scene.cameras.empty()) return std::nullopt;
    const engine::SceneCamera& c = scene.cameras.front();
    if (c.node < 0 || std::size_t(c.node) >= scene.nodes.size()) return std::nullopt;
    std::vector<glm::mat4> world;
    scene.computeWorldMatrices(world);
    const glm::mat4& m = world[std::size_t(c.node)];
    const glm::vec3 eye(m[3]);
    const glm::vec3 forward(m * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f));
    const glm::vec3 up(m * glm::vec4(0.0f, 1.0f, 0.0f, 0.0f));
    return view(eye, eye + glm::normalize(forward), c.fovYDegrees, glm::normalize(up));
}

}  // namespace

std::filesystem::path sourcePath(const std::string& relative) {
    return std::filesystem::path(GNOMON_SOURCE_DIR) / relative;
}

std::optional<TestScene> courtyardScene(std::string& why) {
    std::optional<Loaded> l = load(sourcePath("assets/courtyard.glb"), why);
    if (!l) return std::nullopt;
    TestScene s = std::move(l->scene);
    s.name = "courtyard";
    const glm::vec3 c = l->bounds.center(), e = l->bounds.extent();
    if (std::optional<Camera> cam = gltfCamera(l->source)) s.views.push_back(*cam);
    // And one from high up, looking down across the yard.
    s.views.push_back(view(c + glm::vec3(0.35f * e.x, 0.9f * e.y, 0.45f * e.z),
                           c - glm::vec3(0.0f, 0.4f * e.y, 0.0f), 60.0f));
    s.lights = {pointLight({c.x + 0.05f * e.x, l->bounds.min.y + 0.9f * e.y, c.z + 0.04f * e.z}),
                spotLight(c + glm::vec3(-0.3f * e.x, 0.45f * e.y, 0.3f * e.z),
                          glm::vec3(0.3f * e.x, -0.45f * e.y - 0.5f * e.y, -0.3f * e.z), 70.0f),
                sunLight({0.45f, -1.0f, 0.3f})};
    return s;
}

std::optional<TestScene> bunnyScene(std::string& why) {
    std::optional<Loaded> l = load(sourcePath("tests/data/stanford_bunny/bunny.glb"), why);
    if (!l) return std::nullopt;
    TestScene s = std::move(l->scene);
    s.name = "stanford_bunny";
    const engine::Bounds& b = l->bounds;
    const glm::vec3 c = b.center(), e = b.extent();
    const float r = 2.0f * std::max(e.x, e.z);
    // The ground touches the lowest vertices: contact ties are part of the test.
    s.add(grid({c.x - r, b.min.y, c.z - r}, {0, 0, 2 * r}, {2 * r, 0, 0}, 3, 3), false);
    s.views = {view({-0.0168f, 0.12f, 0.4f}, {-0.0168f, 0.11f, -0.0015f}, 35.0f),
               view(c + glm::vec3(-1.6f * e.x, 0.8f * e.y, -1.6f * e.z), c, 40.0f)};
    s.lights = {pointLight({0.3f, 0.5f, 0.5f}),
                spotLight(c + glm::vec3(-2.0f * e.x, 2.5f * e.y, 1.0f * e.z),
                          glm::vec3(2.0f * e.x, -2.5f * e.y, -1.0f * e.z), 40.0f),
                sunLight({-0.3f, -1.0f, -0.5f})};
    return s;
}

}  // namespace gnomon::testing
