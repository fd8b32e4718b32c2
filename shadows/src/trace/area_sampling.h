#pragma once
// Where the soft-shadow rays of a pixel start: N points stratified over the light, each uniform
// in its stratum of equal area, so the visible fraction they estimate is unbiased for the
// light's area measure (CONTRACT.md: unweighted by angle). Rect: a jittered nx x ny grid; disk:
// the same grid through the concentric map (Shirley and Chiu 1997, area-preserving); sphere:
// the grid over the cap seen from the shading point (uniform in area: cos theta and phi
// uniform). The jitter comes from a hash of the pixel coordinates and a seed, so a still frame
// draws the same samples every time (the noise is screen-stable and does not crawl).

#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "geometry/area_light.h"

namespace gnomon::detail {

/// A 32-bit integer hash with good avalanche (Wellons' "lowbias32").
inline std::uint32_t hash32(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

/// The scramble of pixel (x, y) under `seed`.
inline std::uint32_t pixelScramble(std::uint32_t x, std::uint32_t y, std::uint32_t seed) {
    return hash32(x * 0x9e3779b9u ^ hash32(y ^ hash32(seed + 0x632be5abu)));
}

/// Uniform float in [0, 1) from 24 hash bits.
inline float unitFloat(std::uint32_t h) {
    return float(h >> 8) * (1.0f / 16777216.0f);
}

/// nx x ny strata for n samples, nx * ny = n, nx the divisor of n nearest sqrt(n * aspect)
/// (aspect: the light's width over its height, so strata are as square as the light allows).
struct Strata {
    std::uint32_t nx = 1, ny = 1;
};
inline Strata strataFor(std::uint32_t n, float aspect) {
    Strata best{1, n};
    const float want = std::sqrt(float(n) * aspect);
    float bestErr = INFINITY;
    for (std::uint32_t nx = 1; nx <= n; ++nx) {
        if (n % nx != 0) continue;
        const float err = std::fabs(std::log(float(nx) / want));
        if (err < bestErr) {
            bestErr = err;
            best = {nx, n / nx};
        }
    }
    return best;
}

/// Sample `i` of the unit square: uniform in stratum (i mod nx, i / nx).
inline void stratifiedPoint(const Strata& st, std::uint32_t i, std::uint32_t scramble, float& a,
                            float& b) {
    const std::uint32_t h1 = hash32(scramble ^ (2u * i + 1u) * 0x85ebca6bu);
    const std::uint32_t h2 = hash32(h1 ^ 0xc2b2ae35u);
    a = (float(i % st.nx) + unitFloat(h1)) / float(st.nx);
    b = (float(i / st.nx) + unitFloat(h2)) / float(st.ny);
    // Rounding of the division may reach 1 for the last stratum; keep the half-open square.
    a = std::fmin(a, 0x1.fffffep-1f);
    b = std::fmin(b, 0x1.fffffep-1f);
}

/// The unit square onto the unit disk, area-preserving (Shirley and Chiu's concentric map).
inline void concentricDisk(float a, float b, float& x, float& y) {
    constexpr float kQuarterPi = 0.785398163397448f;
    const float sx = 2.0f * a - 1.0f, sy = 2.0f * b - 1.0f;
    if (sx == 0.0f && sy == 0.0f) {
        x = y = 0.0f;
        return;
    }
    float r, phi;
    if (std::fabs(sx) > std::fabs(sy)) {
        r = sx;
        phi = kQuarterPi * (sy / sx);
    } else {
        r = sy;
        phi = 2.0f * kQuarterPi - kQuarterPi * (sx / sy);
    }
    x = r * std::cos(phi);
    y = r * std::sin(phi);
}

/// The samples of one light for one shading point: sample(i) is the i-th point on the light,
/// relative to its centre.
class AreaSampler {
public:
    /// `toPoint`: the shading point relative to the light's centre (the sphere's visible cap
    /// faces it).
    AreaSampler(const AreaLight& light, const Strata& strata, std::uint32_t scramble,
                const glm::vec3& toPoint)
        : light_(light), strata_(strata), scramble_(scramble) {
        if (light.shape != AreaShape::kSphere) return;
        const float d = glm::length(toPoint);
        if (d > light.radius) {
            axis_ = toPoint / d;
            // The cap seen from the point: cos(theta) >= r / d about the axis towards it.
            capCos_ = light.radius / d;
            const glm::vec3 helper =
                std::fabs(axis_.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
            t1_ = glm::normalize(glm::cross(helper, axis_));
            t2_ = glm::cross(axis_, t1_);
        } else {
            capCos_ = -1.0f;  // inside the sphere: every point of it
        }
    }

    glm::vec3 sample(std::uint32_t i) const {
        float a, b;
        stratifiedPoint(strata_, i, scramble_, a, b);
        switch (light_.shape) {
            case AreaShape::kRect:
                return (a - 0.5f) * light_.edgeU + (b - 0.5f) * light_.edgeV;
            case AreaShape::kDisk: {
                float x, y;
                concentricDisk(a, b, x, y);
                return light_.radius * (x * light_.u + y * light_.v);
            }
            case AreaShape::kSphere: {
                constexpr float kTwoPi = 6.28318530717959f;
                const float z = 1.0f - a * (1.0f - capCos_);
                const float s = std::sqrt(std::fmax(0.0f, 1.0f - z * z));
                const float phi = kTwoPi * b;
                return light_.radius *
                       (z * axis_ + s * (std::cos(phi) * t1_ + std::sin(phi) * t2_));
            }
            case AreaShape::kNone:
                break;
        }
        return glm::vec3(0.0f);
    }

private:
    const AreaLight& light_;
    Strata strata_;
    std::uint32_t scramble_;
    glm::vec3 axis_{0, 0, 1}, t1_{1, 0, 0}, t2_{0, 1, 0};
    float capCos_ = -1.0f;
};

/// Strata for a light: along the rect's edges by their lengths, square otherwise.
inline Strata lightStrata(const AreaLight& light, std::uint32_t samples) {
    float aspect = 1.0f;
    if (light.shape == AreaShape::kRect) {
        const float lu = glm::length(light.edgeU), lv = glm::length(light.edgeV);
        if (lu > 0.0f && lv > 0.0f) aspect = lu / lv;
    }
    return strataFor(samples, aspect);
}

}  // namespace gnomon::detail
