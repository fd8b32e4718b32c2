#pragma once
// Whether a mesh may use the closed-mesh optimisations (back-face culling of eye rays,
// front-face culling of shadow casters, paper 5.2).

#include <cstddef>
#include <cstdint>

#include <glm/vec3.hpp>

namespace gnomon {

/// True when every edge of the indexed triangle mesh is shared by exactly two triangles that
/// traverse it in opposite directions (an oriented 2-manifold without boundary). Vertices are
/// welded by exact position first, so meshes split for normals or UVs still count as closed.
/// Degenerate triangles (two equal welded corners) make the mesh not closed.
/// `indices` holds 3 * triangleCount entries, each < vertexCount.
bool isEdgeManifold(const glm::vec3* positions, std::size_t vertexCount,
                    const std::uint32_t* indices, std::size_t triangleCount);

}  // namespace gnomon
