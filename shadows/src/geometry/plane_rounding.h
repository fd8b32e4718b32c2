#pragma once
// A triangle's plane for the shadow kernels' "beyond the occluder" test, set up so that what
// rounding leaves of it is bounded by the actual operands rather than by the triangle's size
// (docs/robustness.md: a 2048-unit occluder whose plane passed 2^-10 from a point light let
// light through up to 2^-9 beyond it, with every float product exact).
//
// The normal is the cross product of the world-space edges evaluated in double and rounded
// once to float, so each component is within half an ulp of its own exact value (a float
// cross product errs by ulps of |e1| |e2|, which for a thin triangle is far more than its
// |normal|). The exact plane is {x : (x - v0) . N = 0}; the kernels test with the float n.
// For a point x of the triangle, x - v0 = b1 e1 + b2 e2 with b1, b2 >= 0, b1 + b2 <= 1, so
// |x - v0|_i <= |e1_i| + |e2_i| (with room for crossings just outside an edge), and
//   |(x - v0) . (n - N)| <= sum_i (|e1_i| + |e2_i|) |n_i - N_i| = tilt.
// That is the only error the float plane adds to the exact one within the triangle; beyond
// it the crossing's distance along the ray is scaled by 1 + x . (n - N) / (v0 . N), whose sign
// rounding cannot change unless the light lies within ~eps |x| of the plane (an "end" tie of
// the reference: OriginView::crossingCondition).

#include <cmath>

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include "simd/simd_width.h"

namespace gnomon::detail {

/// A bound of the relative rounding of a few double operations (2^-53 each) on float inputs,
/// rounded up generously: every double-side error below is at most this times the sum of the
/// magnitudes of the terms involved.
inline constexpr double kDoubleRounding = 0x1p-50;

/// The smallest float >= x, N lanes at a time (x >= 0 in every lane of a vector; the one-lane
/// instance, floatAtLeast, takes any x).
template <int N>
typename Simd<N>::F floatAtLeastLanes(typename Simd<N>::D x) {
    using S = Simd<N>;
    using F = typename S::F;
    F f = S::toFloat(x);
    if constexpr (N == 1) {
        if (double(f) < x) f = std::nextafter(f, INFINITY);
    } else {
        // For f >= 0 the next float up is the next bit pattern.
        using I = typename S::I;
        f = S::mask(S::toDouble(f) < x) ? F(I(f) + 1) : f;
    }
    return f;
}
inline float floatAtLeast(double x) {
    return floatAtLeastLanes<1>(x);
}

/// The plane of N triangles, one per lane (simd/simd_width.h), with roundedPlane's operations
/// in every lane: the one-lane instance is roundedPlane.
template <int N>
struct RoundedPlaneLanes {
    typename Simd<N>::F
        normal[3];  ///< (v1 - v0) x (v2 - v0), evaluated in double, rounded to float
    /// sum_i (|e1_i| + |e2_i|) |normal_i - N_i|, N the exact normal: the float plane's distance
    /// from the exact one anywhere on the triangle, in units of the normal (see above).
    typename Simd<N>::D tilt;
};

/// `v` is [vertex][component].
template <int N>
RoundedPlaneLanes<N> roundedPlaneLanes(const typename Simd<N>::F (&v)[3][3]) {
    // Differences of floats are exact in double unless their exponents differ by more than 29
    // bits, and then off by 2^-53 of themselves; products and the difference of two round by
    // 2^-53 each: the double cross product is within 4 x 2^-53 (<= kDoubleRounding) of
    // m_i = |e1_j e2_k| + |e1_k e2_j|. Rounding it to float adds half an ulp of the component
    // (2^-24 relative, or 2^-150 when subnormal).
    using S = Simd<N>;
    using D = typename S::D;
    D e1[3], e2[3];
    for (int k = 0; k < 3; ++k) {
        const D a = S::toDouble(v[0][k]);
        e1[k] = S::toDouble(v[1][k]) - a;
        e2[k] = S::toDouble(v[2][k]) - a;
    }
    const D n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                    e1[0] * e2[1] - e1[1] * e2[0]};
    RoundedPlaneLanes<N> p;
    D f1[3], f2[3];
    for (int k = 0; k < 3; ++k) {
        p.normal[k] = S::toFloat(n[k]);
        f1[k] = S::abs(e1[k]);
        f2[k] = S::abs(e2[k]);
    }
    const D m[3] = {f1[1] * f2[2] + f1[2] * f2[1], f1[2] * f2[0] + f1[0] * f2[2],
                    f1[0] * f2[1] + f1[1] * f2[0]};
    p.tilt = S::toDouble(S::splat(0.0f));
    for (int k = 0; k < 3; ++k) {
        // 2^-23 rather than 2^-24 of the float component: |N'_k| <= |n_k| (1 + 2^-23).
        const D error =
            (0x1p-23 * S::abs(S::toDouble(p.normal[k])) + kDoubleRounding * m[k]) + 0x1p-149;
        p.tilt += (f1[k] + f2[k]) * error;
    }
    p.tilt *= 1.0 + kDoubleRounding;  // the sums' own rounding
    return p;
}

struct RoundedPlane {
    glm::vec3 normal{0.0f};  ///< (v1 - v0) x (v2 - v0), evaluated in double, rounded to float
    double tilt = 0.0;       ///< RoundedPlaneLanes::tilt
};

inline RoundedPlane roundedPlane(const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2) {
    const float v[3][3] = {{v0.x, v0.y, v0.z}, {v1.x, v1.y, v1.z}, {v2.x, v2.y, v2.z}};
    const RoundedPlaneLanes<1> p = roundedPlaneLanes<1>(v);
    return {glm::vec3(p.normal[0], p.normal[1], p.normal[2]), p.tilt};
}

}  // namespace gnomon::detail
