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

/// One Sutherland-Hodgman step: the part of the convex polygon in[0, count) where depth (the z
/// component) >= bound (keepAbove) or <= bound, into out (room for count + 1 vertices); returns
/// its vertex count. A vertex made on the plane gets exactly the bound as its depth.
inline std::uint32_t clipToDepthPlane(const glm::vec3* in, std::uint32_t count, float bound,
                                      bool keepAbove, glm::vec3* out) {
    std::uint32_t n = 0;
    for (std::uint32_t i = 0; i < count; ++i) {
        const glm::vec3& p = in[i];
        const glm::vec3& q = in[i + 1 < count ? i + 1 : 0];
        const bool pIn = keepAbove ? p.z >= bound : p.z <= bound;
        const bool qIn = keepAbove ? q.z >= bound : q.z <= bound;
        if (pIn) out[n++] = p;
        if (pIn != qIn) {
            const float s = (bound - p.z) / (q.z - p.z);
            glm::vec3 x = p + s * (q - p);
            x.z = bound;
            out[n++] = x;
        }
    }
    return n;
}

/// Sutherland-Hodgman against depth (the z component) >= near.
inline ClippedPolygon clipToNear(const glm::vec3 (&tri)[3], float near) {
    ClippedPolygon out;
    out.count = clipToDepthPlane(tri, 3, near, true, out.v);
    return out;
}

}  // namespace gnomon::detail
