#pragma once
// What the eye kernel can compute for a triangle over a rectangle of pixels, so that the tile
// pass can skip work exactly (trace/eye_tile.cpp): a lower bound of its depths (a triangle
// whose bound lies beyond every hit a tile holds cannot replace any of them), and whether one
// of its edge tests fails at every pixel (a large triangle is listed over its rectangle, whose
// tiles it need not reach).
//
// Both are of the kernel's own arithmetic, not of the geometry, so skipping is exact for any
// triangle, grazing or not. The kernel computes each linear function (edges 0-2, plane 3) as
// fl(fl(c0 + fl(py cy)) + fl(px cx)) at pixel centres px, py (exact: integers plus one half),
// and t = fl(det / plane) where plane > 0 (trace/eye_raster_kernel.inl). Each of those
// operations rounds monotonically, so a computed function is monotone in px for a fixed py
// and in py for a fixed px: over a rectangle its largest value is at a corner, computed here
// by the same expression (eyeLinearAt), at the corner the signs of cx and cy pick for an edge.
// Division rounds monotonically too: with det > 0, plane <= upper gives fl(det / plane) >= fl(det /
// upper). The margin added to the corner, 1e-6 of the terms' magnitude M = |c0| + max|py| |cy| +
// max|px| |cx| (~17 ulps of M), is not needed by that argument: it keeps the bound valid if the
// expression were ever contracted into fused multiply-adds, each within an ulp of M of the rounded
// one. It loosens the bound by a relative 1e-6 where no term cancels.

#include <cmath>
#include <cstdint>

#include "grid/eye_grid.h"

namespace gnomon::detail {

/// Linear function k (edges 0-2, plane 3) at a pixel centre, as the kernel computes it (row
/// term first).
inline float eyeLinearAt(const EyeTriangle& et, int k, float px, float py) {
    return (et.c0[k] + py * et.cy[k]) + px * et.cx[k];
}
inline float eyePlaneAt(const EyeTriangle& et, float px, float py) {
    return eyeLinearAt(et, 3, px, py);
}

/// True when one edge function is negative at every pixel centre of [x0, x1] x [y0, y1] as the
/// kernel computes it, so that no pixel there can take the triangle.
inline bool eyeEdgeExcludes(const EyeTriangle& et, std::int32_t x0, std::int32_t y0,
                            std::int32_t x1, std::int32_t y1) {
    for (int k = 0; k < 3; ++k) {
        const float px = float(et.cx[k] > 0.0f ? x1 : x0) + 0.5f;
        const float py = float(et.cy[k] > 0.0f ? y1 : y0) + 0.5f;
        if (eyeLinearAt(et, k, px, py) < 0.0f) return true;  // NaN: not excluded
    }
    return false;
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
