#pragma once
// The courtyard itself: which solids, where, in what colour.

#include <cstdint>

#include "courtyard_scene.h"

namespace gnomon::courtyard {

/// The seed the committed assets/courtyard.glb was made with.
inline constexpr std::uint64_t kDefaultSeed = 2008;

/// An enclosed courtyard about 40 x 40 m (metres, +Y up, ground top at y = 0, centred on the
/// origin): walls with a gate to the south, an arcade of columns and arches along the north
/// wall, a stepped dais against the east wall, a fountain in the middle, trees with leaf-card
/// crowns, planters, a well, banners, a hanging sign, a weather vane, props, and a skinned
/// figure walking round the fountain. Every mesh is a closed solid except the leaf cards
/// (alpha-tested) and the banner cloth (double-sided), which are open. `seed` only jitters prop
/// placement, tree shapes and the colour variation; the triangle counts do not depend on it.
CourtyardScene buildCourtyard(std::uint64_t seed);

}  // namespace gnomon::courtyard
