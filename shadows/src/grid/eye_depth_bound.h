#pragma once
// A lower bound of the depths the eye kernel can compute for a triangle over a rectangle of
// pixels, for occlusion culling in the tile pass (trace/eye_tile.cpp): a triangle whose bound
// lies beyond every hit a tile holds cannot replace any of them, so it need not be rasterised.
//
// The bound is of the kernel's own arithmetic, not of the geometry, so skipping is exact for
// any triangle, grazing or not. The kernel computes plane = fl(fl(c0 + fl(py cy)) + fl(px cx))
// at pixel centres px, py (exact: integers plus one half) and t = fl(det / plane) where
// plane > 0 (trace/eye_raster_kernel.inl). Each of those operations rounds monotonically, so
// the computed plane is monotone in px for a fixed py and in py for a fixed px: over a
// rectangle its largest value is at a corner, computed here by the same expression
// (eyePlaneAt). Division rounds monotonically too: with det > 0, plane <= upper gives
// fl(det / plane) >= fl(det / upper). The margin added to the corner, 1e-6 of the terms'
// magnitude M = |c0| + max|py| |cy| + max|px| |cx| (~17 ulps of M), is not needed by that
// argument: it keeps the bound valid if the expression were ever contracted into fused
// multiply-adds, each within an ulp of M of the rounded one. It loosens the bound by a
// relative 1e-6 where no term cancels.

#include <cmath>
#include <cstdint>

#include "grid/eye_grid.h"

namespace gnomon::detail {

/// The plane function at a pixel centre, as the kernel computes it (row term first).
inline float eyePlaneAt(const EyeTriangle& et, float px, float py) {
    return (et.c0[3] + py * et.cy[3]) + px * et.cx[3];
}

/// At most every t the kernel computes for `et` at a pixel centre of [x0, x1] x [y0, y1]
/// (non-negative pixel coordinates) where its plane function is positive; infinity when it is
/// positive nowhere there.
inline float eyeDepthBound(const EyeTriangle& et, std::int32_t x0, std::int32_t y0, std::int32_t x1,
                           std::int32_t y1) {
    const float pxs[2] = {float(x0) + 0.5f, float(x1) + 0.5f};
    const float pys[2] = {float(y0) + 0.5f, float(y1) + 0.5f};
    float corner = -INFINITY;
    for (const float py : pys)
        for (const float px : pxs) {
            const float plane = eyePlaneAt(et, px, py);
            corner = plane > corner ? plane : corner;
        }
    const float magnitude =
        (std::fabs(et.c0[3]) + pys[1] * std::fabs(et.cy[3])) + pxs[1] * std::fabs(et.cx[3]);
    if (!(magnitude <= 3.4e38f)) return 0.0f;  // overflowing coefficients: no bound
    const float upper = corner + 1e-6f * magnitude;
    return upper > 0.0f ? et.det / upper : INFINITY;
}

}  // namespace gnomon::detail
