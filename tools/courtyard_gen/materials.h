#pragma once
// The courtyard's materials (RenderMesh::material) and the one texture they use.

#include <cstdint>

#include "courtyard_scene.h"

namespace gnomon::courtyard {

inline constexpr int kMaterialSolid = 0;   ///< vertex colours, opaque, single-sided
inline constexpr int kMaterialLeaves = 1;  ///< alphaMode MASK (cutoff 0.5) on the leaf
                                           ///< texture, double-sided
inline constexpr int kMaterialCloth = 2;   ///< vertex colours, opaque, double-sided

/// Sets scene.materials (in the order above) and scene.images (the leaf texture).
void addMaterials(CourtyardScene& scene, std::uint64_t seed);

}  // namespace gnomon::courtyard
