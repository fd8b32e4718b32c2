// Shading of one tile: the SIMD kernel of this CPU (shade/shade_kernel.inl), after the eye and
// shadow passes of the tile, or after the soft-shadow filters (frame/soft_frame.cpp).

#include "trace/tile_tracer.h"

namespace gnomon::detail {

void shadeTile(const TileFrame& frame, const TileRect& rect, TileScratch& s) {
    frame.kernels->shade(frame, rect, s);
}

}  // namespace gnomon::detail
