#pragma once
// The cells of one face of a soft-shadow grid (grid/soft_grid.h) that a triangle reaches into,
// slice by slice and row by row. The bounding box of the whole near-clipped triangle, taken for
// every slice it spans, lists a triangle that runs along the face's depth in every cell its
// projection sweeps over all depths: Sponza's cornices, 11 m long and 1.5 m from the light of
// its soft-shadow benchmark, were listed in 35k cells each, and that light's grid held 8.8M
// references; the rays then tested 304 triangles each (Embree's BVH: 26 times as fast).
//
// Exact by the box's own argument: a ray that crosses the triangle does so at a point of some
// slice z, whose perspective coordinates (the traversal's, grid/soft_traversal.cpp) are within
// rounding of that point's exact projection. The point lies in the part of the triangle between
// slice z's bounding depths, which are widened here by a relative margin far above the rounding
// of the traversal's slice coordinate (a few ulps of the depth); its projection lies in that
// part's projection, a convex polygon whose extent in each row's band (grown by a margin in
// cells above the rounding of the projection and of the interpolation) gives the row's cells.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "geometry/depth_range_clip.h"
#include "geometry/near_clip.h"

namespace gnomon::detail {

/// The perspective depth layout of one face: slice coordinate (invLo - 1 / w) zScale.
struct SoftSliceLayout {
    float invLo, zScale;
    std::uint32_t slices;

    /// Depths bounding slice z, widened by a relative margin; the outer slices are unbounded
    /// outwards (the traversal clamps the slice coordinate into [0, slices]).
    void depthRange(std::uint32_t z, float& lo, float& hi) const {
        constexpr double kMargin = 1e-5;
        auto depthAt = [&](std::uint32_t g) { return 1.0 / (double(invLo) - g / double(zScale)); };
        lo = z == 0 ? -INFINITY : float(depthAt(z) * (1.0 - kMargin));
        hi = z + 1 >= slices ? INFINITY : float(depthAt(z + 1) * (1.0 + kMargin));
    }
};

/// A triangle's cell box on one face: columns [x0, x1], rows [y0, y1], slices [z0, z1].
struct SoftCellBox {
    std::uint32_t x0, y0, x1, y1, z0, z1;
};

/// Calls emit(z, y, first, last) for the cells [first, last] of row y of slice z, within
/// `box`, that `poly` (face coordinates, clipped to the near plane) reaches into, on a face of
/// res x res cells per slice; `growth` is the relative growth of the box's bounds (in face
/// coordinates u / w), which the row margin is a multiple of.
template <class Emit>
void softFaceCells(const ClippedPolygon& poly, const SoftSliceLayout& layout,
                   const SoftCellBox& box, std::uint32_t res, float growth, Emit&& emit) {
    const float half = 0.5f * float(res);
    for (std::uint32_t z = box.z0; z <= box.z1; ++z) {
        float lo, hi;
        layout.depthRange(z, lo, hi);
        const SlabPolygon part = clipToDepthRange(poly, lo, hi);
        if (part.count == 0) continue;
        // The part's vertices in cells (the traversal's coordinate before the floor).
        float x[6], y[6], extent = 0.0f, yMin = INFINITY, yMax = -INFINITY;
        for (std::uint32_t j = 0; j < part.count; ++j) {
            const float u = part.v[j].x / part.v[j].z, v = part.v[j].y / part.v[j].z;
            extent = std::max(extent, std::max(std::fabs(u), std::fabs(v)));
            x[j] = (u + 1.0f) * half;
            y[j] = (v + 1.0f) * half;
            yMin = std::min(yMin, y[j]);
            yMax = std::max(yMax, y[j]);
        }
        // Four times the box's growth, in cells, and a floor for the interpolation's ulps.
        const float margin = 4.0f * growth * (1.0f + extent) * half + 1e-3f;
        const float rowLo = std::floor(yMin - margin), rowHi = std::floor(yMax + margin);
        if (!(rowLo <= float(box.y1)) || !(rowHi >= float(box.y0))) continue;
        const std::uint32_t ya = rowLo > float(box.y0) ? std::uint32_t(rowLo) : box.y0;
        const std::uint32_t yb = rowHi < float(box.y1) ? std::uint32_t(rowHi) : box.y1;
        for (std::uint32_t row = ya; row <= yb; ++row) {
            // The row's band, open beyond the face's first and last rows (the traversal clamps).
            const float b0 = row == 0 ? -INFINITY : float(row) - margin;
            const float b1 = row + 1 >= res ? INFINITY : float(row + 1) + margin;
            float xLo = INFINITY, xHi = -INFINITY;
            for (std::uint32_t j = 0; j < part.count; ++j) {
                const std::uint32_t k = j + 1 < part.count ? j + 1 : 0;
                const float ey0 = std::min(y[j], y[k]), ey1 = std::max(y[j], y[k]);
                const float c0 = std::max(b0, ey0), c1 = std::min(b1, ey1);
                if (c0 > c1) continue;
                if (ey0 == ey1) {  // along the band: both ends
                    xLo = std::min(xLo, std::min(x[j], x[k]));
                    xHi = std::max(xHi, std::max(x[j], x[k]));
                    continue;
                }
                // The edge's x at the band's bounds; its whole x range where the slope
                // overflows (a nearly level edge), which is conservative.
                const float ex0 = std::min(x[j], x[k]), ex1 = std::max(x[j], x[k]);
                const float slope = (x[k] - x[j]) / (y[k] - y[j]);
                const float xa = x[j] + (c0 - y[j]) * slope, xb = x[j] + (c1 - y[j]) * slope;
                if (!std::isfinite(xa) || !std::isfinite(xb)) {
                    xLo = std::min(xLo, ex0);
                    xHi = std::max(xHi, ex1);
                    continue;
                }
                xLo = std::min(xLo, std::max(ex0, std::min(xa, xb)));
                xHi = std::max(xHi, std::min(ex1, std::max(xa, xb)));
            }
            xLo -= margin;
            xHi += margin;
            if (!(xLo < float(box.x1) + 1.0f) || !(xHi >= float(box.x0))) continue;
            const std::uint32_t first = xLo > float(box.x0) ? std::uint32_t(xLo) : box.x0;
            const std::uint32_t last = xHi < float(box.x1) ? std::uint32_t(xHi) : box.x1;
            emit(z, row, first, last);
        }
    }
}

}  // namespace gnomon::detail
