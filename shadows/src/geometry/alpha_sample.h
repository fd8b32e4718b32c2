#pragma once
// The alpha test of CONTRACT.md: the nearest texel with wrap-around addressing, opaque where
// its alpha is at least the cutoff. One definition for eye rays and shadow rays.

#include <cmath>
#include <cstdint>

#include <glm/vec2.hpp>

#include "gnomon/triangle_input.h"

namespace gnomon::detail {

inline std::uint32_t wrapTexel(float coordinate, std::uint32_t size) {
    // In double: floor(u * size) of a float u is exact there, and the wrap needs no overflow
    // care for the |u| up to 1e30 a tiled or broken UV set may hold.
    const double x = std::floor(double(coordinate) * double(size));
    const double r = x - double(size) * std::floor(x / double(size));
    const std::uint32_t i = std::uint32_t(r);
    return i < size ? i : 0;  // r == size can only come from rounding of a huge x
}

/// True when the surface is solid at texture coordinate uv. Non-finite coordinates (a broken
/// UV set) count as solid: a hole must be positively there.
inline bool alphaSolid(const AlphaMask& mask, const glm::vec2& uv) {
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return true;
    const std::uint32_t x = wrapTexel(uv.x, mask.width), y = wrapTexel(uv.y, mask.height);
    return float(mask.alpha[std::size_t(y) * mask.width + x]) >= mask.cutoff * 255.0f;
}

/// The alpha test of triangle `id` at barycentric weights (w0, w1, w2) (any common scale),
/// for a triangle known to have a mask.
inline bool alphaSolidAt(const TriangleInput& in, std::uint32_t id, float w0, float w1, float w2) {
    const float s = w0 + w1 + w2;
    if (!(s != 0.0f)) return true;
    const glm::vec2* uv = in.uvs + 3 * std::size_t(id);
    const float inv = 1.0f / s;  // one division, not one per weight (trace/alpha_lanes.inl)
    const glm::vec2 t((w0 * uv[0].x + w1 * uv[1].x + w2 * uv[2].x) * inv,
                      (w0 * uv[0].y + w1 * uv[1].y + w2 * uv[2].y) * inv);
    return alphaSolid(in.alphaMasks[in.alphaMask[id]], t);
}

inline bool hasAlpha(const TriangleInput& in, std::uint32_t id) {
    return in.alphaMask && in.alphaMask[id] != kOpaque;
}

}  // namespace gnomon::detail
