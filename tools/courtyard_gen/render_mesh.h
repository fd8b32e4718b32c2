#pragma once
// The float mesh that goes into the file: positions, flat normals, vertex colours, indices,
// and for some meshes texture coordinates (leaf cards) or skinning influences (the walker).

#include <cstdint>
#include <string>
#include <vector>

#include <glm/ext/vector_uint4_sized.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "solid.h"

namespace gnomon::courtyard {

struct RenderMesh {
    std::string name;
    std::vector<glm::vec3> positions;    ///< object space, metres
    std::vector<glm::vec3> normals;      ///< unit, flat per face
    std::vector<glm::vec3> colors;       ///< linear RGB
    std::vector<std::uint32_t> indices;  ///< 3 per triangle, counter-clockwise seen from outside
    std::vector<glm::vec2> uvs;          ///< empty, or one per position (TEXCOORD_0)
    std::vector<glm::u8vec4> joints;     ///< empty, or one per position (JOINTS_0)
    std::vector<glm::vec4> weights;      ///< empty, or one per position (WEIGHTS_0)
    int material = 0;                    ///< index into CourtyardScene::materials
    /// A solid, checked closed and outward-facing before and after writing; false for an open
    /// surface (leaf cards, cloth), checked only for sound triangles.
    bool closed = true;
    std::size_t triangleCount() const { return indices.size() / 3; }
};

/// Appends `part` to `mesh` (its indices shifted past mesh's vertices). Both must carry the same
/// optional attributes.
void appendMesh(RenderMesh& mesh, const RenderMesh& part);

/// Flat-shades `solid`: adjacent triangles in one plane (normals within ~0.1 degree) form a
/// face that shares its vertices; a vertex is split once per face that touches it, each copy
/// with the same float position. The colour is `baseColor` times a brightness factor within
/// 1 +- `variation`, a hash of the rounded position and `seed`, so the copies of one corner
/// agree.
RenderMesh makeRenderMesh(const std::string& name, const Solid& solid, const glm::vec3& baseColor,
                          double variation, std::uint64_t seed);

}  // namespace gnomon::courtyard
