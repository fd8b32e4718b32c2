// Eye rays of one tile in object order, as a tiled Z-buffer would (paper 5.1): for each listed
// triangle the eye kernel (trace/eye_raster_kernel.inl) tests every pixel centre of its rectangle
// inside the tile and keeps the nearest hit. Only a strictly nearer hit replaces the current
// one, so equal distances resolve to the triangle listed first: the lower id, or in a
// depth-ordered grid the one whose depth bound has the lower key (then the lower id).
// Alpha-masked triangles take the same kernel with a mask lookup at every nearer hit. The
// resolve of the hits is a kernel of its own (trace/eye_resolve_kernel.inl).
//
// Occlusion culling, in depth-ordered grids (the deep overdraw of grid/eye_grid.cpp): a
// triangle whose depth bound (grid/eye_rect_bounds.h: at most every depth the kernel computes
// for it) lies beyond the tile's farthest hit cannot be strictly nearer anywhere, so it is
// skipped, and once a bound's key floor lies beyond it so is the rest of the list. Exact: the
// hits are those of rasterising every listed triangle. The farthest hit is refreshed every
// kFarthestInterval rasterised triangles by a scan of the tile that the first pixel without a
// hit ends. gnomon-render 1920x1200, interleaved rounds, against no culling: Sponza eye -2.5
// ms of 14.5 at 2 threads (frame -2.2, with +0.53 of build for the order) and -5.1 of 27.6 at
// 1 thread. In id order the same culling saved 1.5 ms on Sponza and nothing on the courtyard
// (sky in most tiles), whose scans cost +0.14 ms: grids in id order do not cull. Refreshing
// every 8 or 16 triangles measured alike, every 4 +0.3 ms on Sponza; a scan with one chain of
// dependent maxima instead of four cost more than the culling saved.
//
// Tiles a triangle's rectangle reaches but the triangle misses: listed by its rectangle, a large
// triangle is rasterised row by row over tiles it does not touch, where every lane fails an
// edge. On Sponza such pairs were 15% of those rasterised and 42% of their vector rows. One
// edge excluding the tile's part of the rectangle (grid/eye_rect_bounds.h, exact) skips them:
// eye -2.6 ms at 2 threads (frame -2.7). Asked of every triangle reaching beyond the tile, the
// test cost the courtyard +0.19 ms of eye rays; of rectangles wider plus taller than a tile
// only, nothing measurable.

#include <algorithm>
#include <cmath>
#include <span>

#include <glm/geometric.hpp>

#include "geometry/alpha_sample.h"
#include "grid/eye_rect_bounds.h"
#include "trace/tile_tracer.h"

namespace gnomon::detail {
namespace {

constexpr std::uint32_t kFarthestInterval = 16;
// gnomon-render 1920x1200, 2 threads, interleaved rounds, against no prefetch: eye -0.20 to
// -0.22 ms on the courtyard at 4 entries ahead (-0.15 to -0.18 at 1 or 2, -0.19 at 8), -0.44 ms
// on Sponza; at 1 thread within the noise. The vertices too: eye -0.22 and -0.29 ms more on the
// courtyard (two runs), -0.17 on Sponza. The colours and normals too: shade -0.40 ms on the
// courtyard at 2 threads, -0.61 at 1, Sponza -0.21. The texture coordinates of the alpha test:
// no change.
constexpr std::size_t kSetupAhead = 4;

}  // namespace

void traceEyeTile(const TileFrame& frame, const TileRect& rect, TileScratch& s) {
    const EyeGrid& grid = *frame.eyeGrid;
    const std::uint32_t stride = s.stride;
    const std::uint32_t w = rect.x1 - rect.x0, h = rect.y1 - rect.y0;
    for (std::uint32_t y = 0; y < h; ++y) {
        std::fill_n(s.t.data() + y * stride, w, INFINITY);
        std::fill_n(s.t.data() + y * stride + w, stride - w, 0.0f);  // read by the scan only
        std::fill_n(s.tri.data() + y * stride, w, kNoTriangle);
    }
    const TriangleInput& in = *frame.triangles;
    // The tile's pixels, inclusive, as the triangles' rectangles are.
    const std::int32_t x0 = std::int32_t(rect.x0), y0 = std::int32_t(rect.y0);
    const std::int32_t x1 = std::int32_t(rect.x1) - 1, y1 = std::int32_t(rect.y1) - 1;
    const std::int32_t tileSize = std::int32_t(grid.tileSize());
    // At least the tile's farthest hit (depths only fall as triangles land); it stays infinite
    // in a grid in id order.
    const bool ordered = grid.depthOrdered();
    float farthest = INFINITY;
    std::uint32_t sinceFarthest = 0;
    const std::span<const std::uint32_t> list = grid.tileTriangles(rect.tile);
    for (std::size_t k = 0; k < list.size(); ++k) {
        const std::uint32_t id = list[k];
        // The setups are indexed by triangle id, so a tile's are scattered over the array, and
        // at 2 threads half were written by the other core: fetched kSetupAhead entries ahead,
        // both lines of the 80 bytes, with the first line of the vertices the resolve reads and
        // of the colours and normals the shade kernel reads (the tile's few hundred lines stay
        // cached until then).
        if (k + kSetupAhead < list.size()) {
            const std::uint32_t ahead = list[k + kSetupAhead];
            const char* setup = reinterpret_cast<const char*>(&grid.triangle(ahead));
            __builtin_prefetch(setup);
            __builtin_prefetch(setup + sizeof(EyeTriangle) - 1);
            const std::size_t corners = 3 * std::size_t(ahead);
            __builtin_prefetch(in.positions + corners);
            if (in.colors) __builtin_prefetch(in.colors + corners);
            if (in.normals) __builtin_prefetch(in.normals + corners);
        }
        if (ordered) {
            const float bound = grid.depthBound(id);
            // Every later entry's bound is at least this one's key floor (grid/distance_order.h).
            if (distanceFloor(bound) > farthest) break;
            if (bound > farthest) continue;
        }
        const EyeTriangle& et = grid.triangle(id);
        // A triangle whose rectangle reaches beyond the tile may miss it: skipped when one of
        // its edges excludes the tile's part of the rectangle. Asked only of rectangles wider
        // plus taller than a tile, which can reach tiles far from the triangle.
        if (et.x1 - et.x0 + et.y1 - et.y0 >= tileSize &&
            eyeEdgeExcludes(et, std::max(et.x0, x0), std::max(et.y0, y0), std::min(et.x1, x1),
                            std::min(et.y1, y1)))
            continue;
        if (hasAlpha(in, id))
            frame.kernels->eyeRasterAlpha(in, et, id, rect, stride, s.t.data(), s.tri.data(),
                                          s.alphaTests);
        else
            frame.kernels->eyeRaster(et, id, rect, stride, s.t.data(), s.tri.data());
        if (ordered && ++sinceFarthest == kFarthestInterval) {
            farthest = frame.kernels->eyeFarthest(s.t.data(), stride, h);
            sinceFarthest = 0;
        }
    }

    frame.kernels->eyeResolve(frame, rect, s);  // trace/eye_resolve_kernel.inl
}

}  // namespace gnomon::detail
