#pragma once
// The float mesh that goes into the file: positions, flat normals, vertex colours, indices.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "solid.h"

namespace gnomon::courtyard {

struct RenderMesh {
    std::string name;
    std::vector<glm::vec3> positions;    ///< object space, metres
    std::vector<glm::vec3> normals;      ///< unit, flat per face
    std::vector<glm::vec3> colors;       ///< linear RGB
    std::vector<std::uint32_t> indices;  ///< 3 per triangle, counter-clockwise seen from outside
    std::size_t triangleCount() const { return indices.size() / 3; }
};

/// Flat-shades `solid`: adjacent triangles in one plane (normals within ~0.1 degree) form a
/// face that shares its vertices; a vertex is split once per face that touches it, each copy
/// with the same float position. The colour is `baseColor` times a brightness factor within
/// 1 +- `variation`, a hash of the rounded position and `seed`, so the copies of one corner
/// agree.
RenderMesh makeRenderMesh(const std::string& name, const Solid& solid, const glm::vec3& baseColor,
                          double variation, std::uint64_t seed);

}  // namespace gnomon::courtyard
