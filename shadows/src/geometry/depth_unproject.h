#pragma once
// The world point an engine's depth sample stands for, and a bound on its distance from the
// surface the engine rasterized (hybrid mode, gnomon/hybrid.h). The bound is what
// TileScratch::pointError holds, so the shadow ray's start offset (hit_offset.h) covers it.
// A hybrid pixel has no originating triangle to exclude from its shadow ray: the surface's own
// triangle is in the light's grid like any other, and only the offset keeps it (and its
// neighbours in the same plane) from shadowing the point. That is why the bound must cover the
// whole reconstruction error, not just part of it.
//
// Derivation, first order, u = 2^-24 and gamma(n) as in hit_offset.h. The pixel centre's ray
// is d = forward + a right - b up (EyeView::direction); the point is P = eye + D rho with D the
// decoded depth and rho = d (kGlWindow: D is the distance along `forward`) or d / |d|
// (kRayDistance). Against the exact point P* = eye + D* rho* of the engine's surface:
//   |P - P*|_i <= |D - D*| |rho_i| + D |rho_i - rho*_i| + gamma(2) (|eye_i| + D |rho_i|)
// - |D - D*|, the depth term. The stored value is the engine's depth rounded to float: half an
//   ulp h of the stored value z. The producer's own arithmetic before that rounding (the
//   rasterizer's depth interpolation, Gnomon's t * |d|) is allowed kProducerUlps ulps more.
//   kRayDistance: |D - D*| <= (h + kProducerUlps ulp(z)) (1 + gamma(1)).
//   kGlWindow: D = f n / den with den = f - z (f - n) (the inverse of z = (1/D - 1/n) /
//   (1/f - 1/n)), so dD/dz = D (f - n) / den: an error dz of z moves D by D (f - n) dz / den. The
//   decode itself rounds f - n and z (f - n) (together below 2 u z (f - n), which acts like
//   2 u z more of dz) and den, f n and the division (gamma(3) of D). So
//   |D - D*| <= D ((f - n) (h + kProducerUlps ulp(z) + 2 u z) / den + gamma(4)).
//   Near z = 1 (far from the eye) this is large: standard [0, 1] float depth keeps only the
//   ulps of numbers near 1, so the bound grows with D^2 / n.
// - |rho_i - rho*_i|, the ray: Gnomon's float basis and the engine's float matrices are two
//   roundings of one orthonormal frame (a few ulps each), and d's three-term sum rounds by
//   gamma(3) of m_i = |forward_i| + |a right_i| + |b up_i|: gamma(8) m_i covers both, and
//   kRayDistance's normalisation adds gamma(3): gamma(11) m_i / |d|.
// - gamma(2) (|eye_i| + D |rho_i|): the product D rho_i and the sum with eye_i.
// The distance from P to the surface's plane along its unit normal n is at most
// sum_i |n_i| |P - P*|_i.

#include <bit>
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "geometry/hit_offset.h"
#include "geometry/triangle_setup.h"
#include "gnomon/hybrid.h"
#include "grid/eye_view.h"

namespace gnomon::detail {

/// Ulps of the stored depth allowed for the producer's arithmetic before its final rounding.
/// Gnomon's own depth output (kRayDistance) is t * |d| with t accurate to a few ulps
/// (geometry/triangle_setup.h; measured 1.5 ulps at 1000 units); a rasterizer interpolates
/// window depth over the triangle in float, a few ulps of numbers near 1 (llvmpipe, against
/// each pixel's exact plane depth in examples/hybrid: at most 3.9 ulps over the courtyard at
/// 1920 x 1200, checked by tests/hybrid). Not a bias to tune: a bound on what the producer did.
inline constexpr float kProducerUlps = 4.0f;

enum class DepthKind : std::uint8_t { kSurface, kBackground, kInvalid };

/// One decoded depth sample: the world point and the componentwise bound of its error.
struct DepthPoint {
    glm::vec3 point;
    glm::vec3 error;
    float depth;  ///< the decoded depth D (kGlWindow: along forward; kRayDistance: along the ray)
};

class DepthUnprojector {
public:
    /// False when the encoding's parameters are unusable (kGlWindow: 0 < near < far, finite).
    bool setup(const EyeView& view, const DepthBuffer& depth) {
        view_ = view;
        gl_ = depth.encoding == DepthEncoding::kGlWindow;
        const float n = depth.nearPlane, f = depth.farPlane;
        if (gl_ && !(n > 0.0f && f > n && std::isfinite(f))) return false;
        farPlane_ = f;
        range_ = f - n;
        farNear_ = f * n;
        return !gl_ || (std::isfinite(farNear_) && farNear_ > 0.0f);
    }

    /// Decodes stored value z at pixel centre (px, py): kSurface with `out` set, kBackground
    /// (kGlWindow: z >= 1; kRayDistance: +inf) or kInvalid (NaN, negative, zero distance, or a
    /// point or error bound that overflows).
    DepthKind decode(float z, float px, float py, DepthPoint& out) const {
        if (std::isnan(z) || z < 0.0f || (!gl_ && z == 0.0f)) return DepthKind::kInvalid;
        if (gl_ ? z >= 1.0f : z == INFINITY) return DepthKind::kBackground;
        const float a = (px - view_.halfWidth) * view_.pixelSize;
        const float b = (py - view_.halfHeight) * view_.pixelSize;
        const glm::vec3 d = view_.direction(px, py);
        const glm::vec3 m = glm::abs(view_.forward) + std::fabs(a) * glm::abs(view_.right) +
                            std::fabs(b) * glm::abs(view_.up);
        // The gap to the next float up (z is finite and >= 0 here): one more in the bit pattern.
        const float ulp = std::bit_cast<float>(std::bit_cast<std::uint32_t>(z) + 1u) - z;
        const float stored = 0.5f * ulp + kProducerUlps * ulp;
        float depth, depthError;
        glm::vec3 rho, rayError;
        if (gl_) {
            const float den = farPlane_ - z * range_;
            depth = farNear_ / den;
            depthError = depth * (range_ * (stored + 2.0f * kUnitRoundoff * z) / den + gamma(4));
            rho = d;
            rayError = gamma(8) * m;
        } else {
            depth = z;
            depthError = stored * (1.0f + gamma(1));
            const float inv = 1.0f / glm::length(d);
            rho = d * inv;
            rayError = (gamma(11) * inv) * m;
        }
        out.point = view_.eye + depth * rho;
        out.depth = depth;
        out.error = depthError * glm::abs(rho) + depth * rayError +
                    gamma(2) * (glm::abs(view_.eye) + depth * glm::abs(rho));
        if (!(depth > 0.0f) || !isFinite(out.point) || !isFinite(out.error))
            return DepthKind::kInvalid;
        return DepthKind::kSurface;
    }

    /// Bound of the distance from the decoded point to its surface's plane, given the plane's
    /// unit normal.
    static float planeError(const DepthPoint& p, const glm::vec3& n) {
        return std::fabs(n.x) * p.error.x + std::fabs(n.y) * p.error.y + std::fabs(n.z) * p.error.z;
    }

private:
    EyeView view_;
    bool gl_ = true;
    float farPlane_ = 1.0f, range_ = 1.0f, farNear_ = 1.0f;
};

}  // namespace gnomon::detail
