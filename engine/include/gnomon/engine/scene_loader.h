#pragma once
// Loading a scene file: glTF 2.0 (.gltf, .glb) via tinygltf, Wavefront .obj via tinyobjloader.

#include <filesystem>
#include <string>
#include <vector>

#include "gnomon/engine/scene.h"

namespace gnomon::engine {

struct LoadOptions {
    /// Applies to every mesh; kAuto honours a glTF mesh's extras {"gnomon_closed": bool}.
    ClosureOverride closure = ClosureOverride::kAuto;
};

struct LoadResult {
    bool ok = false;
    /// One line naming the file and the reason, e.g. "scene.glb: accessor 3: index 912 out of
    /// range (mesh has 400 vertices)". Empty when ok.
    std::string error;
    /// Non-fatal notes, e.g. "skipped 2 primitives with mode LINES" — counted, never silent.
    std::vector<std::string> warnings;
    Scene scene;
};

/// Loads by extension (case-insensitive). Never throws; never crashes on malformed input.
LoadResult loadScene(const std::filesystem::path& path, const LoadOptions& options = {});
LoadResult loadGltf(const std::filesystem::path& path, const LoadOptions& options = {});
LoadResult loadObj(const std::filesystem::path& path, const LoadOptions& options = {});

}  // namespace gnomon::engine
