#pragma once
// FrameInput's meshes gathered into the flat per-triangle arrays the grids and the tile pass
// read (TriangleInput), in parallel, into buffers reused across frames. A frame without
// meshes uses the caller's TriangleInput as it is: nothing is copied.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "gnomon/mesh_input.h"
#include "gnomon/task_scheduler.h"
#include "gnomon/triangle_input.h"

namespace gnomon::detail {

class MeshGather {
public:
    /// Gathers `soup` then `meshes`. Returns an error naming the mesh and field on bad input
    /// (an index out of range, a missing buffer), empty on success.
    std::string gather(const TriangleInput& soup, std::span<const MeshInput> meshes,
                       TaskScheduler& scheduler);
    /// The frame's triangles (valid until the next gather; points into the caller's arrays
    /// when there were no meshes).
    const TriangleInput& view() const { return view_; }
    std::size_t memoryBytes() const;

private:
    struct Bad {
        std::size_t mesh = SIZE_MAX, triangle = 0, index = 0;
    };
    TriangleInput view_;
    std::vector<glm::vec3> positions_, normals_, colors_;
    std::vector<glm::vec2> uvs_;
    std::vector<std::uint8_t> flags_;
    std::vector<std::uint16_t> alpha_;
    std::vector<std::size_t> first_;       // per mesh: its first triangle in the frame
    std::vector<glm::mat3> normalMatrix_;  // per mesh
    std::vector<std::uint8_t> mirrored_;   // per mesh
    std::vector<Bad> bad_;                 // per worker: the first bad index it met
};

}  // namespace gnomon::detail
