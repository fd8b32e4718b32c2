#pragma once
// Shared pieces of triangle setup relative to a centre of projection (the eye or a light).

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace gnomon::detail {

/// Edge normals of triangle (a, b, c) given relative to the centre of projection, paired with
/// the vertex opposite each edge: n[0] = b x c, n[1] = c x a, n[2] = a x b, and det = a . n[0].
/// A ray r(t) = t q meets the triangle's plane at t = det / (q . (n0 + n1 + n2)) with
/// barycentrics proportional to q . n[i]. Two triangles sharing an edge compute exactly
/// negated normals for it (the cross product is antisymmetric in IEEE arithmetic, with
/// contraction off), which is what makes the inclusive edge test free of cracks.
struct EdgeSetup {
    glm::vec3 n[3];
    float det;
};

inline EdgeSetup edgeSetup(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    EdgeSetup s;
    s.n[0] = glm::cross(b, c);
    s.n[1] = glm::cross(c, a);
    s.n[2] = glm::cross(a, b);
    s.det = glm::dot(a, s.n[0]);
    return s;
}

inline bool isFinite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// True for triangles that cannot be traced: a non-finite coordinate or zero area.
inline bool isUnusableTriangle(const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2) {
    if (!isFinite(v0) || !isFinite(v1) || !isFinite(v2)) return true;
    const glm::vec3 n = glm::cross(v1 - v0, v2 - v0);
    return !(n.x != 0.0f || n.y != 0.0f || n.z != 0.0f) || !isFinite(n);
}

inline float maxAbs(const glm::vec3& v) {
    return std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z)));
}

}  // namespace gnomon::detail
