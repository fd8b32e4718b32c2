#pragma once
// Shared pieces of triangle setup relative to a centre of projection (the eye or a light).

#include <bit>
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "geometry/min_num.h"

namespace gnomon::detail {

/// Normal of the plane through the centre of projection and the directed edge p -> q, equal
/// to p x q. It is evaluated as base x (other - base) from the lexicographically smaller end:
/// p x q itself cancels catastrophically when p and q are long and nearly parallel (a 1 mm
/// triangle seen from 0.6 m lost 3e-5 of relative accuracy, enough to flip edge decisions
/// against the double-precision reference), while the short edge vector keeps a few ulps. The
/// canonical base makes the two triangles sharing an edge compute exactly negated normals,
/// which is what keeps the inclusive edge test free of cracks (contraction must be off).
inline glm::vec3 edgeNormal(const glm::vec3& p, const glm::vec3& q) {
    const bool pFirst = p.x != q.x ? p.x < q.x : (p.y != q.y ? p.y < q.y : p.z < q.z);
    return pFirst ? glm::cross(p, q - p) : -glm::cross(q, p - q);
}

/// Setup of triangle (a, b, c) given relative to the centre of projection. Edge normals are
/// paired with the vertex opposite each edge: n[0] for b -> c, n[1] for c -> a, n[2] for
/// a -> b. A ray r(t) = t q crosses the triangle iff the q . n[i] share one sign; they are
/// proportional to its barycentrics.
///
/// The plane is kept separately: normal = (b - a) x (c - a) and det = a . normal, so the hit
/// is at t = det / (q . normal). Mathematically normal = n0 + n1 + n2 and det = a . (b x c),
/// but far from the centre those forms cancel catastrophically (relative depth errors of 1e-4
/// at 30 m for 1 m triangles were measured against the double-precision reference); the edge
/// vectors are short, so this form stays accurate to a few ulps.
struct EdgeSetup {
    glm::vec3 n[3];
    glm::vec3 normal;
    float det;
};

inline EdgeSetup edgeSetup(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    EdgeSetup s;
    s.n[0] = edgeNormal(b, c);
    s.n[1] = edgeNormal(c, a);
    s.n[2] = edgeNormal(a, b);
    s.normal = glm::cross(b - a, c - a);
    s.det = glm::dot(a, s.normal);
    return s;
}

/// Same answer as std::isfinite on each component, without its branches: a float is finite
/// iff its exponent bits are not all ones (the build tests every vertex of every triangle, where
/// the three short-circuited calls cost ~100 instructions per triangle).
inline bool isFinite(const glm::vec3& v) {
    constexpr std::uint32_t kExponent = 0x7f800000u;
    const std::uint32_t x = std::bit_cast<std::uint32_t>(v.x) & kExponent;
    const std::uint32_t y = std::bit_cast<std::uint32_t>(v.y) & kExponent;
    const std::uint32_t z = std::bit_cast<std::uint32_t>(v.z) & kExponent;
    return (x != kExponent) & (y != kExponent) & (z != kExponent);
}

/// True for triangles that cannot be traced: a non-finite coordinate or zero area.
inline bool isUnusableTriangle(const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2) {
    if (!(isFinite(v0) && isFinite(v1) && isFinite(v2))) return true;
    const glm::vec3 n = glm::cross(v1 - v0, v2 - v0);
    return !(n.x != 0.0f || n.y != 0.0f || n.z != 0.0f) || !isFinite(n);
}

inline float maxAbs(const glm::vec3& v) {
    return maxNum(std::fabs(v.x), maxNum(std::fabs(v.y), std::fabs(v.z)));
}

}  // namespace gnomon::detail
