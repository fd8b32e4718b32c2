#pragma once
// Reading the written file back, so the checks cover the bytes on disk, not only our memory.

#include <cstdint>
#include <string>
#include <vector>

#include "render_mesh.h"

namespace gnomon::courtyard {

struct Readback {
    std::string error;               ///< empty on success: one line naming the file and the problem
    std::vector<RenderMesh> meshes;  ///< positions and indices only (normals, colours empty)
    std::size_t nodes = 0;
    std::size_t cameras = 0;
    std::size_t skins = 0;
    std::size_t animations = 0;
    std::vector<std::vector<std::uint8_t>> images;  ///< decoded back to RGBA8 (by stb_image)
};

/// Loads `path` with tinygltf and decodes every mesh's POSITION and indices, and every image.
Readback readGlb(const std::string& path);

}  // namespace gnomon::courtyard
