// libFuzzer target: the whole loading path of a scene file. The input becomes a file
// (GNOMON_FUZZ_EXTENSION: .glb, whose loader also takes JSON glTF, or .obj), which is loaded,
// posed, flattened and rendered into a tiny frame. Besides crashes and sanitizer reports, a
// broken invariant aborts: a failed load must give one line naming the file; a loaded scene
// must keep every index inside its mesh; the frame must come back ok or as a clear
// kInvalidArgument (a degenerate camera), with only mask values the CONTRACT allows.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include <glm/geometric.hpp>

#include "gnomon/engine/frame_loop.h"
#include "gnomon/engine/job_system.h"
#include "gnomon/engine/scene_loader.h"

#ifndef GNOMON_FUZZ_EXTENSION
#error "GNOMON_FUZZ_EXTENSION must name the file type (fuzz/CMakeLists.txt)"
#endif

namespace {

namespace fs = std::filesystem;
using namespace gnomon;

// Larger scenes are loaded but not rendered: a frame of millions of triangles per input
// would slow the run to a crawl without exercising anything new.
constexpr std::size_t kMaxRenderedTriangles = 20000;

[[noreturn]] void fail(const std::string& what) {
    std::fprintf(stderr, "fuzz_scene_load: invariant broken: %s\n", what.c_str());
    std::abort();
}

// The file each input is written to for the loader, in a directory of this process's own that
// goes when the run ends (every CI run left one behind in /tmp).
class ScratchFile {
public:
    ScratchFile()
        : dir_(fs::temp_directory_path() / ("gnomon_fuzz_" + std::to_string(::getpid()))),
          file_(dir_ / (std::string("scene") + GNOMON_FUZZ_EXTENSION)) {
        fs::create_directories(dir_);
    }
    ~ScratchFile() {
        std::error_code ignored;
        fs::remove_all(dir_, ignored);
    }
    ScratchFile(const ScratchFile&) = delete;
    ScratchFile& operator=(const ScratchFile&) = delete;
    const fs::path& path() const { return file_; }

private:
    fs::path dir_, file_;
};

const fs::path& scratchFile() {
    static const ScratchFile file;
    return file.path();
}

void checkScene(const engine::Scene& scene) {
    for (const engine::Mesh& m : scene.meshes) {
        if (m.indices.size() % 3 != 0) fail("index count not a multiple of 3");
        for (std::uint32_t i : m.indices)
            if (i >= m.positions.size()) fail("index past the mesh's positions");
        if (!m.normals.empty() && m.normals.size() != m.positions.size())
            fail("normals do not match positions");
        if (!m.colors.empty() && m.colors.size() != m.positions.size())
            fail("colours do not match positions");
    }
    for (const engine::Node& n : scene.nodes) {
        if (n.mesh >= int(scene.meshes.size())) fail("node mesh out of range");
        for (int c : n.children)
            if (c < 0 || c >= int(scene.nodes.size())) fail("node child out of range");
    }
}

void renderTinyFrame(engine::Scene& scene) {
    static engine::JobSystem jobs(1);
    const engine::Bounds bounds = scene.worldBounds();
    if (bounds.empty) return;
    Camera camera;
    const glm::vec3 centre = bounds.center();
    const float radius = glm::length(bounds.extent());
    camera.eye = centre + glm::vec3(0.6f, 0.5f, 0.9f) * (radius + 1.0f);
    camera.target = centre;
    camera.width = 16;
    camera.height = 12;
    Light light;
    light.position = centre + glm::vec3(0.1f, 1.0f, 0.2f) * (radius + 1.0f);
    engine::FrameLoop loop(scene, jobs);
    std::vector<std::uint8_t> masks(16 * 12, 7);
    std::vector<std::uint32_t> ids(16 * 12);
    FrameOutput out;
    out.masks = masks.data();
    out.triangleIds = ids.data();
    engine::FrameTimings timings;
    const RenderResult r =
        loop.runFrame(0.0, camera, std::span<const Light>(&light, 1), out, timings);
    if (!r.ok()) {
        if (r.status != Status::kInvalidArgument || r.message.empty())
            fail("frame failed without a clear reason: " + r.message);
        return;
    }
    for (std::size_t i = 0; i < masks.size(); ++i) {
        if (masks[i] != 0 && masks[i] != 128 && masks[i] != 255) fail("mask value not 0/128/255");
        if ((masks[i] == 128) != (ids[i] == kNoTriangle)) fail("background mask on a surface");
        if (ids[i] != kNoTriangle && ids[i] >= loop.triangleCount()) fail("triangle id too large");
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const fs::path& file = scratchFile();
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    }
    engine::LoadResult r = engine::loadScene(file);
    if (!r.ok) {
        if (r.error.find(file.filename().string()) == std::string::npos)
            fail("error does not name the file: " + r.error);
        if (r.error.find('\n') != std::string::npos) fail("error is not one line: " + r.error);
        return 0;
    }
    checkScene(r.scene);
    if (r.scene.instancedTriangleCount() <= kMaxRenderedTriangles) renderTinyFrame(r.scene);
    return 0;
}
