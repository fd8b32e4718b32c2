#pragma once
// The cell rectangle a light-relative triangle covers on one face of a light grid: clipped to
// the face's near plane (paper 4), projected, grown by a bound on the rounding of the
// projection, and clamped to the face. One definition for the scalar build and the SIMD one
// (grid/light_rect_kernel.inl), which takes it for the lanes whose triangle crosses the near
// plane and must agree with it bit for bit everywhere else.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/vec3.hpp>

#include "geometry/min_num.h"
#include "geometry/near_clip.h"

namespace gnomon::detail {

/// Per-triangle, per-face inclusive cell rectangle (x0 > x1 when the face is not touched).
struct FaceRect {
    std::uint16_t x0, y0, x1, y1;
};

// Projected bounds grow by this relative amount so that rounding in projecting the vertices can
// never leave out a cell whose direction meets the triangle (locate() maps directions with the
// same monotone formula, so containment in the grown bounds implies the cell is listed).
inline constexpr float kBoundsGrowth = 1e-5f;
// The near plane, relative to the triangle's largest light-relative coordinate: as for the eye
// grid, for bounds only (the part of a triangle nearer than this is not binned).
inline constexpr float kLightRelativeNear = 1e-6f;

inline std::uint32_t lightCellCoord(float x, float extent, std::uint32_t res) {
    const float c = (x / extent + 1.0f) * 0.5f * float(res);
    if (!(c > 0.0f)) return 0;
    if (c >= float(res)) return res - 1;
    return std::uint32_t(c);
}

/// The rectangle of face coordinates fc (u, v, depth) of the three vertices; false when the
/// face is not touched. The first test is exactly clipToNear's (a vertex is kept iff
/// depth >= near), so skipping a face all of whose vertices fail it changes nothing.
inline bool lightFaceRect(const glm::vec3 (&fc)[3], float near, float extent, std::uint32_t res,
                          FaceRect& r) {
    if (!(fc[0].z >= near) && !(fc[1].z >= near) && !(fc[2].z >= near)) return false;
    const ClippedPolygon poly = clipToNear(fc, near);
    float minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY;
    for (std::uint32_t k = 0; k < poly.count; ++k) {
        const float x = poly.v[k].x / poly.v[k].z, y = poly.v[k].y / poly.v[k].z;
        minX = minNum(minX, x);
        maxX = maxNum(maxX, x);
        minY = minNum(minY, y);
        maxY = maxNum(maxY, y);
    }
    minX -= kBoundsGrowth * (extent + std::fabs(minX));
    minY -= kBoundsGrowth * (extent + std::fabs(minY));
    maxX += kBoundsGrowth * (extent + std::fabs(maxX));
    maxY += kBoundsGrowth * (extent + std::fabs(maxY));
    if (maxX < -extent || maxY < -extent || minX > extent || minY > extent) return false;
    r.x0 = std::uint16_t(lightCellCoord(minX, extent, res));
    r.x1 = std::uint16_t(lightCellCoord(maxX, extent, res));
    r.y0 = std::uint16_t(lightCellCoord(minY, extent, res));
    r.y1 = std::uint16_t(lightCellCoord(maxY, extent, res));
    return true;
}

// Rectangles of at least this many cells over two or more rows are listed by rows of the
// projected polygon instead (lightFaceSpans): a large triangle covers about half of its
// rectangle, and the other half was listed for nothing (courtyard walkthrough, four lights:
// most of the 3.4M references came from walls and ground near the lights).
inline constexpr std::uint32_t kSpanCells = 16;

/// Calls row(y, x0, x1) for every cell row y of `r` with the cells [x0, x1] (within r) whose
/// directions may meet the triangle of face coordinates fc: the polygon clipped to `near` and
/// projected, cut by the row's band of v / depth, both grown by rounding allowances as the
/// rectangle's bounds are. Rows the polygon misses are not called. Deterministic: the bin
/// sort calls it twice per triangle and face and must get the same cells.
template <class Row>
void lightFaceSpans(const glm::vec3 (&fc)[3], float near, float extent, std::uint32_t res,
                    const FaceRect& r, Row&& row) {
    const ClippedPolygon poly = clipToNear(fc, near);
    float px[4], py[4], reachX = 0.0f, reachY = 0.0f;
    for (std::uint32_t k = 0; k < poly.count; ++k) {
        px[k] = poly.v[k].x / poly.v[k].z;
        py[k] = poly.v[k].y / poly.v[k].z;
        reachX = maxNum(reachX, std::fabs(px[k]));
        reachY = maxNum(reachY, std::fabs(py[k]));
    }
    // Why the spans hold every cell the rectangle rule would list for a crossing ray: a point
    // of the exact projected polygon lies within the vertices' rounding (an ulp or two of the
    // largest |x| and |y|, `reachX`, `reachY`) of the computed one, and locate() places a
    // direction within a few ulps of extent of its exact cell. So the band of row y, v / depth
    // in [2y / res - 1, 2(y + 1) / res - 1] x extent, grows by the rectangle's allowance at
    // the larger of those magnitudes, and so does the span found in it; a cut of an edge by
    // the band adds a few ulps of reachX, far below that allowance.
    const float band = 2.0f * extent / float(res);
    const float growY = kBoundsGrowth * (2.0f * extent + reachY);
    const float growX = kBoundsGrowth * (2.0f * extent + reachX);
    for (std::uint32_t y = r.y0; y <= r.y1; ++y) {
        const float lo = (float(y) * band - extent) - growY;
        const float hi = (float(y + 1) * band - extent) + growY;
        float minX = INFINITY, maxX = -INFINITY;
        for (std::uint32_t k = 0; k < poly.count; ++k) {
            if (py[k] >= lo && py[k] <= hi) {
                minX = minNum(minX, px[k]);
                maxX = maxNum(maxX, px[k]);
            }
            const std::uint32_t j = k + 1 == poly.count ? 0 : k + 1;
            if (py[k] == py[j]) continue;
            for (const float cut : {lo, hi}) {
                if ((py[k] < cut) == (py[j] < cut)) continue;  // the edge does not cross it
                const float t = (cut - py[k]) / (py[j] - py[k]);
                const float x = std::clamp(px[k] + t * (px[j] - px[k]), std::fmin(px[k], px[j]),
                                           std::fmax(px[k], px[j]));
                minX = minNum(minX, x);
                maxX = maxNum(maxX, x);
            }
        }
        if (!(minX <= maxX)) continue;
        const std::uint32_t x0 =
            std::max<std::uint32_t>(r.x0, lightCellCoord(minX - growX, extent, res));
        const std::uint32_t x1 =
            std::min<std::uint32_t>(r.x1, lightCellCoord(maxX + growX, extent, res));
        if (x0 <= x1) row(y, x0, x1);
    }
}

}  // namespace gnomon::detail
