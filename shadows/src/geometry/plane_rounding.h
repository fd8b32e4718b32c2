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

namespace gnomon::detail {

/// A bound of the relative rounding of a few double operations (2^-53 each) on float inputs,
/// rounded up generously: every double-side error below is at most this times the sum of the
/// magnitudes of the terms involved.
inline constexpr double kDoubleRounding = 0x1p-50;

/// The smallest float >= x (x finite and within float range).
inline float floatAtLeast(double x) {
    float f = float(x);
    if (double(f) < x) f = std::nextafter(f, INFINITY);
    return f;
}

struct RoundedPlane {
    glm::vec3 normal{0.0f};    ///< (v1 - v0) x (v2 - v0), evaluated in double, rounded to float
    glm::dvec3 edgeSpan{0.0};  ///< |e1_i| + |e2_i|: bounds |x - v0|_i over the triangle
    /// sum_i edgeSpan_i |normal_i - N_i|, N the exact normal: the float plane's distance from
    /// the exact one anywhere on the triangle, in units of the normal (see above).
    double tilt = 0.0;
};

inline RoundedPlane roundedPlane(const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2) {
    // Differences of floats are exact in double unless their exponents differ by more than 29
    // bits, and then off by 2^-53 of themselves; products and the difference of two round by
    // 2^-53 each: the double cross product is within 4 x 2^-53 (<= kDoubleRounding) of
    // m_i = |e1_j e2_k| + |e1_k e2_j|. Rounding it to float adds half an ulp of the component
    // (2^-24 relative, or 2^-150 when subnormal).
    const glm::dvec3 a(v0), e1 = glm::dvec3(v1) - a, e2 = glm::dvec3(v2) - a;
    const glm::dvec3 n(e1.y * e2.z - e1.z * e2.y, e1.z * e2.x - e1.x * e2.z,
                       e1.x * e2.y - e1.y * e2.x);
    RoundedPlane p;
    p.normal = glm::vec3(n);
    const glm::dvec3 f1 = glm::abs(e1), f2 = glm::abs(e2);
    const glm::dvec3 m(f1.y * f2.z + f1.z * f2.y, f1.z * f2.x + f1.x * f2.z,
                       f1.x * f2.y + f1.y * f2.x);
    p.edgeSpan = f1 + f2;
    for (int i = 0; i < 3; ++i) {
        // 2^-23 rather than 2^-24 of the float component: |N'_i| <= |n_i| (1 + 2^-23).
        const double error =
            0x1p-23 * std::fabs(double(p.normal[i])) + kDoubleRounding * m[i] + 0x1p-149;
        p.tilt += p.edgeSpan[i] * error;
    }
    p.tilt *= 1.0 + kDoubleRounding;  // the sums' own rounding
    return p;
}

}  // namespace gnomon::detail
