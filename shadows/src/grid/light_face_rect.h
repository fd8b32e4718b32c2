#pragma once
// The cell rectangle a light-relative triangle covers on one face of a light grid: clipped to
// the face's near plane (paper 4), projected, grown by a bound on the rounding of the
// projection, and clamped to the face. One definition for the scalar build and the SIMD one
// (grid/light_rect_kernel.inl), which takes it for the lanes whose triangle crosses the near
// plane and must agree with it bit for bit everywhere else.

#include <cmath>
#include <cstdint>

#include <glm/vec3.hpp>

#include "geometry/min_num.h"
#include "geometry/near_clip.h"

namespace gnomon::detail {

/// Per-triangle, per-face inclusive cell rectangle (x0 > x1 when the face is not touched).
struct FaceRect {
    /// Set in y1 on the one face whose rows are narrowed to the triangle (grid/face_rows.h);
    /// coordinates are below 4096.
    static constexpr std::uint16_t kNarrowed = 0x8000;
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

}  // namespace gnomon::detail
