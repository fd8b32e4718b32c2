#pragma once
// Reading the written file back, so the checks cover the bytes on disk, not only our memory.

#include <string>
#include <vector>

#include "render_mesh.h"

namespace gnomon::courtyard {

struct Readback {
    std::string error;               ///< empty on success: one line naming the file and the problem
    std::vector<RenderMesh> meshes;  ///< positions and indices only (normals, colours empty)
    std::size_t nodes = 0;
    std::size_t cameras = 0;
};

/// Loads `path` with tinygltf and decodes every mesh's POSITION and indices.
Readback readGlb(const std::string& path);

}  // namespace gnomon::courtyard
