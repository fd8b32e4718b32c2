#pragma once
// Distance from a point to a triangle: the per-cell lower bound of paper 5.2 is the minimum
// of these over the cell's triangles.

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace gnomon::detail {

/// Distance from the origin to triangle (a, b, c) (Ericson, Real-Time Collision Detection 5.1.5).
inline float originTriangleDistance(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    const glm::vec3 ab = b - a, ac = c - a, ap = -a;
    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0f && d2 <= 0.0f) return glm::length(a);
    const glm::vec3 bp = -b;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0f && d4 <= d3) return glm::length(b);
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) return glm::length(a + (d1 / (d1 - d3)) * ab);
    const glm::vec3 cp = -c;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0f && d5 <= d6) return glm::length(c);
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) return glm::length(a + (d2 / (d2 - d6)) * ac);
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f)
        return glm::length(b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b));
    const float denom = 1.0f / (va + vb + vc);
    return glm::length(a + ab * (vb * denom) + ac * (vc * denom));
}

}  // namespace gnomon::detail
