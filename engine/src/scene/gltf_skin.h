#pragma once
// glTF skins for the loader: a primitive's JOINTS_0 / WEIGHTS_0 (read with the primitive, so they
// follow its vertices into the mesh) and the file's skins with the nodes that use them.

#include <cstddef>
#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <glm/ext/vector_uint4_sized.hpp>
#include <glm/vec4.hpp>

#include "gnomon/engine/scene.h"

namespace gnomon::engine::detail {

/// A primitive's influences as stored (weights not yet renormalised): empty, or one per vertex.
struct PrimitiveSkin {
    std::vector<glm::u16vec4> joints;
    std::vector<glm::vec4> weights;
    bool empty() const { return joints.empty(); }
};

/// Reads and checks JOINTS_0 and WEIGHTS_0 of `primitive` (both or neither; VEC4; joints
/// UNSIGNED_BYTE or UNSIGNED_SHORT; weights FLOAT or normalized UNSIGNED_BYTE / UNSIGNED_SHORT,
/// finite and not negative; `vertexCount` elements each). Throws LoadFailure naming the
/// attribute and its accessor.
PrimitiveSkin readPrimitiveSkin(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                std::size_t vertexCount);

/// Appends a primitive's influences to `mesh`; call it just before the primitive's positions
/// are appended. Keeps Mesh::joints / Mesh::weights all or nothing: the vertices of primitives
/// without influences get weight zero (and follow their node).
void appendPrimitiveSkin(Mesh& mesh, const PrimitiveSkin& skin, std::size_t vertexCount);

/// model.skins -> scene.skins, then Node::skin for every node of `model` that has a skin,
/// checked against its mesh (every joint index < the skin's joint count). Renormalises weights
/// that do not sum to 1. Runs after the meshes and nodes are converted. Throws LoadFailure
/// naming the skin or node; notes (counted) go to `warnings`.
void convertSkins(const tinygltf::Model& model, Scene& scene, std::vector<std::string>& warnings);

}  // namespace gnomon::engine::detail
