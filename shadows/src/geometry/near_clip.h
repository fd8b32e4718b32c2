#pragma once
// Clipping a triangle to the half-space depth >= near before projecting it (paper 4: the
// perspective singularity at depth 0 is avoided by clipping geometry to a near plane).

#include <cstdint>

#include <glm/vec3.hpp>

namespace gnomon::detail {

/// A convex polygon of at most four vertices in (x, y, depth) coordinates.
struct ClippedPolygon {
    glm::vec3 v[4];
    std::uint32_t count = 0;
};

/// Sutherland-Hodgman against depth (the z component) >= near.
inline ClippedPolygon clipToNear(const glm::vec3 (&tri)[3], float near) {
    ClippedPolygon out;
    for (int i = 0; i < 3; ++i) {
        const glm::vec3& p = tri[i];
        const glm::vec3& q = tri[(i + 1) % 3];
        const bool pIn = p.z >= near, qIn = q.z >= near;
        if (pIn) out.v[out.count++] = p;
        if (pIn != qIn) {
            const float s = (near - p.z) / (q.z - p.z);
            glm::vec3 x = p + s * (q - p);
            x.z = near;
            out.v[out.count++] = x;
        }
    }
    return out;
}

}  // namespace gnomon::detail
