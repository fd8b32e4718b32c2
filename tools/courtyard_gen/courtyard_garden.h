#pragma once
// The living part of the courtyard: trees in raised beds, planters with bushes along the arcade,
// a well, and more crates and barrels by the dais.

#include <cstdint>

#include "scene_builder.h"

namespace gnomon::courtyard {

/// Trees (closed trunks and branches, alpha-tested leaf cards) standing in raised beds of grass
/// behind a stone curb, placed clear of the walkthrough's camera path.
void addTrees(SceneBuilder& b, int root, std::uint64_t seed);

/// Four planters in front of the arcade, each a hollow tub holding soil and a leaf-card bush.
void addPlanters(SceneBuilder& b, int root, std::uint64_t seed);

/// A well by the south wall: stone ring, water, two posts, a windlass, a pitched roof and a
/// bucket on a rope.
void addWell(SceneBuilder& b, int root);

/// Crates and barrels south of the dais.
void addDaisStores(SceneBuilder& b, int root, std::uint64_t seed);

}  // namespace gnomon::courtyard
