#pragma once
// What a ShadowSystem keeps for hybrid frames (ShadowSystem::renderShadowMasks) beside the
// light plans, light grids and tile scratch it shares with full frames.

#include <vector>

#include "frame/hybrid_surface.h"
#include "grid/eye_grid.h"
#include "grid/eye_view.h"
#include "grid/receiver_bounds.h"

namespace gnomon::detail {

struct HybridState {
    EyeView view;
    EyeGrid tiles;  ///< built with no triangles: only its tiling, which the tile pass reads
    HybridPixels pixels;
    Box receivers;                     ///< of the reconstructed points (frame/hybrid_surface.h)
    std::vector<HybridTally> tallies;  ///< one per worker
};

}  // namespace gnomon::detail
