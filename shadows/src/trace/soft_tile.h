#pragma once
// Soft shadows of one tile and one area light (paper 5.3), called from traceShadowTile for the
// lights the frame planned as soft (LightPlan::soft).

#include <cstddef>
#include <cstdint>

#include "grid/regular_grid_count.h"
#include "grid/soft_grid.h"
#include "trace/tile_tracer.h"

namespace gnomon::detail {

/// One soft light of the frame, by LightPlan::grid.
struct SoftLightInputs {
    const SoftGrid* grid = nullptr;
    /// Table 5 measurement, or null: regular grids over the casters with as many cells as the
    /// faces that hold triangles, and as one face (the paper's 200 x 200 x 4 against 54^3).
    const RegularGridCount* regular = nullptr;
    const RegularGridCount* regularFace = nullptr;
    /// width * height visible fractions (unrounded) for the denoise and temporal passes, or
    /// null when neither runs.
    float* raw = nullptr;
    /// width * height estimates of the penumbra's width at each surface point, world units
    /// (-1: no ray was blocked), for the denoise; or null.
    float* penumbra = nullptr;
};

/// What every tile reads about the frame's soft lights.
struct SoftTileInputs {
    const SoftLightInputs* lights = nullptr;  ///< indexed by LightPlan::grid of a soft light
    std::uint32_t samples = 8;                ///< rays per pixel
    std::uint32_t seed = 0;                   ///< scramble seed of this frame
};

/// Writes the visible fraction of light `l` at every pixel of the tile into the tile's lit
/// buffer and the mask (0..255 rounded to nearest, 128 background), and into the raw buffer.
void traceSoftTile(const TileFrame& frame, const TileRect& rect, TileScratch& scratch,
                   std::size_t l);

}  // namespace gnomon::detail
