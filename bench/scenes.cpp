#include "scenes.h"

#include <algorithm>
#include <map>
#include <optional>

#include <glm/geometric.hpp>

#include "decimate.h"
#include "gnomon/engine/job_system.h"
#include "gnomon/engine/scene_loader.h"
#include "gnomon/engine/world_triangles.h"
#include "report_format.h"
#include "scene_defaults.h"

namespace gnomon::bench {
namespace {

struct SceneRecipe {
    const char* key;
    const char* label;
    const char* sharedFile;  ///< under ../shared/scenes, or nullptr for the courtyard asset
    std::size_t decimateTo;  ///< 0: keep every triangle
};

// The bunny rows are the paper's Table 1 triangle-scaling series (Bunny-69k ... Bunny-1k).
constexpr SceneRecipe kRecipes[] = {
    {"courtyard", "Courtyard", nullptr, 0},
    {"sponza", "Dabrovic Sponza", "dabrovic_sponza/dabrovic_sponza.glb", 0},
    {"bunny-69k", "Bunny-69k", "stanford_bunny/bunny.glb", 0},
    {"bunny-16k", "Bunny-16k", "stanford_bunny/bunny.glb", 16000},
    {"bunny-4k", "Bunny-4k", "stanford_bunny/bunny.glb", 4000},
    {"bunny-1k", "Bunny-1k", "stanford_bunny/bunny.glb", 1000},
};

const SceneRecipe* findRecipe(const std::string& key) {
    for (const SceneRecipe& r : kRecipes)
        if (key == r.key) return &r;
    return nullptr;
}

gnomon::Camera makeCamera(glm::vec3 eye, glm::vec3 target, float fov) {
    gnomon::Camera c;
    c.eye = eye;
    c.target = target;
    c.up = glm::vec3(0.0f, 1.0f, 0.0f);
    c.fovYDegrees = fov;
    return c;
}

gnomon::Light pointLight(glm::vec3 position) {
    gnomon::Light l;
    l.type = gnomon::LightType::kPoint;
    l.position = position;
    return l;
}

// A receiver for the free-standing bunny: one quad (two triangles, open, so two-sided) at the
// lowest vertex, four times the model's footprint, so its shadow falls on something in view.
void addGround(engine::Scene& scene, const engine::Bounds& b) {
    const glm::vec3 c = b.center(), e = b.extent();
    const float r = 2.0f * std::max(e.x, e.z);
    engine::Mesh ground;
    ground.name = "bench ground";
    ground.positions = {{c.x - r, b.min.y, c.z - r},
                        {c.x - r, b.min.y, c.z + r},
                        {c.x + r, b.min.y, c.z + r},
                        {c.x + r, b.min.y, c.z - r}};
    ground.indices = {0, 1, 2, 0, 2, 3};  // counter-clockwise seen from above
    ground.closed = false;
    scene.meshes.push_back(std::move(ground));
    engine::Node node;
    node.name = "bench ground";
    node.mesh = int(scene.meshes.size()) - 1;
    scene.nodes.push_back(node);
    scene.roots.push_back(int(scene.nodes.size()) - 1);
}

void flattenInto(const engine::Scene& scene, BenchScene& out) {
    std::vector<glm::mat4> world;
    scene.computeWorldMatrices(world);
    engine::JobSystem jobs(1);
    engine::WorldTriangles flat;
    flat.flatten(scene, world, jobs);
    const gnomon::TriangleInput in = flat.view();
    out.positions.assign(in.positions, in.positions + 3 * in.count);
    if (in.normals) out.normals.assign(in.normals, in.normals + 3 * in.count);
    if (in.colors) out.colors.assign(in.colors, in.colors + 3 * in.count);
    if (in.flags)
        out.flags.assign(in.flags, in.flags + in.count);
    else
        out.flags.assign(in.count, 0);
    if (in.alphaMask) {
        out.uvs.assign(in.uvs, in.uvs + 3 * in.count);
        out.alphaMask.assign(in.alphaMask, in.alphaMask + in.count);
        for (const gnomon::AlphaMask& m : in.alphaMasks) {
            out.alpha.texels.emplace_back(m.alpha, m.alpha + std::size_t(m.width) * m.height);
            out.alpha.masks.push_back(m);
        }
        for (std::size_t i = 0; i < out.alpha.masks.size(); ++i)
            out.alpha.masks[i].alpha = out.alpha.texels[i].data();
    }
    engine::Bounds bounds;
    for (const glm::vec3& p : out.positions)
        bounds.extend(p);
    out.boundsMin = bounds.min;
    out.boundsMax = bounds.max;
}

}  // namespace

const std::vector<std::string>& knownSceneKeys() {
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> k;
        for (const SceneRecipe& r : kRecipes)
            k.push_back(r.key);
        return k;
    }();
    return keys;
}

std::size_t BenchScene::closedTriangleCount() const {
    return std::size_t(std::count_if(flags.begin(), flags.end(), [](std::uint8_t f) {
        return (f & gnomon::kTriangleClosed) != 0;
    }));
}

std::size_t BenchScene::alphaTestedTriangleCount() const {
    std::size_t n = 0;
    for (std::size_t t = 0; t < alphaMask.size(); ++t)
        n += alphaTested(t);
    return n;
}

float BenchScene::diagonal() const {
    return glm::length(boundsMax - boundsMin);
}

gnomon::TriangleInput BenchScene::input() const {
    gnomon::TriangleInput in;
    in.positions = positions.data();
    in.normals = normals.empty() ? nullptr : normals.data();
    in.colors = colors.empty() ? nullptr : colors.data();
    in.flags = flags.data();
    in.count = flags.size();
    if (!alphaMask.empty()) {
        in.uvs = uvs.data();
        in.alphaMask = alphaMask.data();
        in.alphaMasks = alpha.masks;
    }
    return in;
}

SceneSet loadBenchScenes(const std::vector<std::string>& keys,
                         const std::filesystem::path& repoRoot, std::uint32_t width,
                         std::uint32_t height) {
    SceneSet set;
    const std::filesystem::path shared = repoRoot / ".." / "shared" / "scenes";
    std::map<std::string, engine::LoadResult> loaded;  // each file once, for the bunny series

    for (const std::string& key : keys) {
        const SceneRecipe* recipe = findRecipe(key);
        if (!recipe) {
            std::string known;
            for (const std::string& k : knownSceneKeys())
                known += (known.empty() ? "" : ", ") + k;
            set.error = "--scenes: unknown scene '" + key + "' (known: " + known + ")";
            return set;
        }
        std::filesystem::path path = recipe->sharedFile ? shared / recipe->sharedFile
                                                        : repoRoot / "assets" / "courtyard.glb";
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) {
            set.skipped.push_back(std::string(recipe->label) + ": skipped, " +
                                  path.lexically_normal().string() + " is absent");
            continue;
        }
        auto it = loaded.find(path.string());
        if (it == loaded.end()) it = loaded.emplace(path.string(), engine::loadScene(path)).first;
        const engine::LoadResult& result = it->second;
        if (!result.ok) {
            set.error = result.error;
            return set;
        }

        BenchScene out;
        out.key = recipe->key;
        out.label = recipe->label;
        out.source = path.lexically_normal().string();
        for (const std::string& w : result.warnings)
            out.notes.push_back("loader: " + w);
        engine::Scene scene = result.scene;  // a copy: the bunny series decimates it
        const engine::Bounds bounds = scene.worldBounds();

        if (key == "courtyard") {
            // gnomon-render's defaults: the asset's glTF camera and the light above the yard.
            if (demo::sceneCamera(scene, out.camera)) {
                out.cameraSource = "the asset's glTF camera; gnomon-render's default light";
            } else {
                out.camera = demo::boundsCamera(bounds, 60.0f, width, height);
                out.cameraSource = "a view of the bounds; gnomon-render's default light";
            }
            out.light = demo::defaultLight(bounds);
        } else if (key == "sponza") {
            // /work/shared/scenes/INDEX.md, suggested view and light.
            out.camera = makeCamera({14.0f, 2.0f, 0.0f}, {-14.0f, 4.0f, 0.0f}, 60.0f);
            out.light = pointLight({2.0f, 14.0f, 1.5f});
            out.cameraSource = "shared/scenes/INDEX.md suggested view and light";
        } else {
            if (recipe->decimateTo > 0) {
                std::size_t before = 0, after = 0;
                for (engine::Mesh& mesh : scene.meshes) {
                    before += mesh.triangleCount();
                    const std::size_t target = std::max<std::size_t>(
                        1, recipe->decimateTo * mesh.triangleCount() /
                               std::max<std::size_t>(1, result.scene.instancedTriangleCount()));
                    const DecimateResult d = decimateMesh(mesh, target);
                    after += d.triangles;
                    if (d.sloppy)
                        out.notes.push_back("mesh '" + mesh.name +
                                            "': meshopt_simplify stopped short of the target, "
                                            "finished with meshopt_simplifySloppy");
                }
                out.notes.push_back("decimated with meshoptimizer from " + thousands(before) +
                                    " to " + thousands(after) + " triangles (target " +
                                    thousands(recipe->decimateTo) + ")");
            }
            addGround(scene, bounds);
            out.notes.push_back("plus a 2-triangle ground quad under the model");
            out.camera = makeCamera({-0.0168f, 0.12f, 0.4f}, {-0.0168f, 0.11f, -0.0015f}, 35.0f);
            out.light = pointLight({0.3f, 0.5f, 0.5f});
            out.cameraSource = "shared/scenes/INDEX.md suggested view and light";
        }
        out.camera.width = width;
        out.camera.height = height;
        flattenInto(scene, out);
        if (out.triangleCount() == 0) {
            set.skipped.push_back(out.label + ": skipped, " + out.source + " has no triangles");
            continue;
        }
        set.scenes.push_back(std::move(out));
    }
    return set;
}

}  // namespace gnomon::bench
