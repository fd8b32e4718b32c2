#pragma once
// The leaf-card texture: a twig with leaves, drawn procedurally, whose alpha is the cut-out the
// alpha test (glTF alphaMode MASK) makes of each card.

#include <cstdint>

#include "courtyard_scene.h"

namespace gnomon::courtyard {

/// `size` x `size` RGBA (size >= 32): a twig rising from the bottom centre with leaves on both
/// sides. Alpha is each texel's 4 x 4-sample coverage (0 outside the leaves, 255 inside); a
/// margin of size/32 texels all round stays transparent, so wrap-around sampling at the card's
/// edges (u or v = 1 lands on texel 0) never finds leaf. Colour: greens varying leaf by leaf,
/// lighter along the midrib; transparent texels carry the average leaf green so filtering
/// viewers show no dark fringe.
SceneImage makeLeafTexture(std::uint32_t size, std::uint64_t seed);

}  // namespace gnomon::courtyard
