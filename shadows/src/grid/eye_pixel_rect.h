#pragma once
// The pixel rectangle a triangle may cover, from its camera-space vertices: clipped to a near
// plane (paper 4), projected, grown by a pixel so that rounding can never leave out a pixel
// centre the edge functions accept. One definition for the SIMD setup
// (grid/eye_setup_kernel.inl), which takes it for triangles crossing the near plane and must
// agree with it bit for bit everywhere else.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/vec3.hpp>

#include "geometry/min_num.h"
#include "geometry/near_clip.h"
#include "grid/eye_view.h"

namespace gnomon::detail {

// Near plane for bounds only, relative to the triangle's size as seen from the eye: the part
// of a triangle nearer than this is not binned (a hit there would be within ~1e-6 of the
// triangle's own extent from the eye). The hit test itself uses the unclipped edges.
inline constexpr float kEyeRelativeNear = 1e-6f;

// Pixel rectangle grown by this many pixels so that rounding in the projection of the vertices
// can never leave out a pixel centre the edge functions accept.
inline constexpr int kEyePixelMargin = 1;

inline int clampPixel(float p, int limit) {
    if (!(p > 0.0f)) return 0;  // also maps NaN to 0
    if (p >= float(limit)) return limit;
    return int(p);
}

struct PixelRect {
    std::int32_t x0, y0, x1, y1;
};

/// The rectangle of camera-space (right, up, forward) vertices `cam` whose largest coordinate is
/// `scale`; false when nothing of the triangle can be on screen.
inline bool eyePixelRect(const glm::vec3 (&cam)[3], float scale, const EyeView& view,
                         PixelRect& out) {
    const ClippedPolygon poly = clipToNear(cam, kEyeRelativeNear * scale);
    if (poly.count == 0) return false;
    float minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY;
    const float inv = 1.0f / view.pixelSize;
    for (std::uint32_t i = 0; i < poly.count; ++i) {
        const float px = view.halfWidth + poly.v[i].x / poly.v[i].z * inv;
        const float py = view.halfHeight - poly.v[i].y / poly.v[i].z * inv;
        minX = minNum(minX, px);
        maxX = maxNum(maxX, px);
        minY = minNum(minY, py);
        maxY = maxNum(maxY, py);
    }
    // Pixel x is covered when its centre x + 0.5 lies in [minX, maxX].
    const int w = int(view.width), h = int(view.height);
    if (maxX < 0.0f || maxY < 0.0f || minX > float(w) || minY > float(h)) return false;
    out.x0 = std::max(0, clampPixel(std::floor(minX - 0.5f), w) - kEyePixelMargin);
    out.y0 = std::max(0, clampPixel(std::floor(minY - 0.5f), h) - kEyePixelMargin);
    out.x1 = std::min(w - 1, clampPixel(std::floor(maxX - 0.5f), w) + kEyePixelMargin);
    out.y1 = std::min(h - 1, clampPixel(std::floor(maxY - 0.5f), h) + kEyePixelMargin);
    return out.x0 <= out.x1 && out.y0 <= out.y1;
}

}  // namespace gnomon::detail
