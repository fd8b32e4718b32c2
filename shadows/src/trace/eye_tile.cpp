// Eye rays of one tile in object order, as a tiled Z-buffer would (paper 5.1): for each listed
// triangle the eye kernel (trace/eye_raster.h) tests every pixel centre of its rectangle
// inside the tile and keeps the nearest hit. Lists are in ascending triangle id and only a
// strictly nearer hit replaces the current one, so equal distances resolve to the lower id.

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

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
    for (const std::uint32_t id : grid.tileTriangles(rect.tile))
        frame.eyeRaster(grid.triangle(id), id, rect, stride, s.t.data(), s.tri.data());

    // Resolve: barycentrics, world point and eye-facing normal of every hit, and the depth and
    // id outputs. The point comes from barycentrics, which keeps it on its triangle's plane far
    // better than eye + t * d would.
    const TriangleInput& in = *frame.triangles;
    const EyeView& view = *frame.view;
    const FrameOutput& out = *frame.output;
    for (std::uint32_t y = 0; y < h; ++y) {
        for (std::uint32_t x = 0; x < w; ++x) {
            const std::uint32_t p = y * stride + x;
            const std::size_t o = std::size_t(rect.y0 + y) * view.width + rect.x0 + x;
            const std::uint32_t id = s.tri[p];
            if (id == kNoTriangle) {
                if (out.depth) out.depth[o] = INFINITY;
                if (out.triangleIds) out.triangleIds[o] = kNoTriangle;
                continue;
            }
            const EyeTriangle& et = grid.triangle(id);
            const float px = float(rect.x0 + x) + 0.5f, py = float(rect.y0 + y) + 0.5f;
            // Barycentrics over the plane function, the accurate denominator
            // (geometry/triangle_setup.h).
            float e[4];
            for (int i = 0; i < 4; ++i)
                e[i] = (et.c0[i] + py * et.cy[i]) + px * et.cx[i];
            const float inv = 1.0f / e[3];
            const glm::vec2 b(e[1] * inv, e[2] * inv);
            const glm::vec3* v = in.positions + 3 * std::size_t(id);
            s.bary[p] = b;
            s.point[p] = (1.0f - b.x - b.y) * v[0] + b.x * v[1] + b.y * v[2];
            s.normal[p] = et.normal;
            if (out.depth) out.depth[o] = s.t[p] * glm::length(view.direction(px, py));
            if (out.triangleIds) out.triangleIds[o] = id;
        }
    }
}

}  // namespace gnomon::detail
