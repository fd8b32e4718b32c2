// Eye rays of one tile in object order, as a tiled Z-buffer would (paper 5.1): for each listed
// triangle the eye kernel (trace/eye_raster_kernel.inl) tests every pixel centre of its rectangle
// inside the tile and keeps the nearest hit. Lists are in ascending triangle id and only a
// strictly nearer hit replaces the current one, so equal distances resolve to the lower id.
// Alpha-masked triangles take the same kernel with a mask lookup at every nearer hit. The
// resolve of the hits is a kernel of its own (trace/eye_resolve_kernel.inl).

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "geometry/alpha_sample.h"
#include "trace/tile_tracer.h"

namespace gnomon::detail {

void traceEyeTile(const TileFrame& frame, const TileRect& rect, TileScratch& s) {
    const EyeGrid& grid = *frame.eyeGrid;
    const std::uint32_t stride = s.stride;
    const std::uint32_t w = rect.x1 - rect.x0, h = rect.y1 - rect.y0;
    for (std::uint32_t y = 0; y < h; ++y) {
        std::fill_n(s.t.data() + y * stride, w, INFINITY);
        std::fill_n(s.tri.data() + y * stride, w, kNoTriangle);
    }
    const TriangleInput& in = *frame.triangles;
    for (const std::uint32_t id : grid.tileTriangles(rect.tile)) {
        if (hasAlpha(in, id))
            frame.kernels->eyeRasterAlpha(in, grid.triangle(id), id, rect, stride, s.t.data(),
                                          s.tri.data(), s.alphaTests);
        else
            frame.kernels->eyeRaster(grid.triangle(id), id, rect, stride, s.t.data(), s.tri.data());
    }

    frame.kernels->eyeResolve(frame, rect, s);  // trace/eye_resolve_kernel.inl
}

}  // namespace gnomon::detail
