#pragma once
// Clipping a triangle to the eye's view frustum (near plane and the four side planes), in
// camera coordinates (right, up, forward). Used for the receiver bounds only: a pixel's hit
// lies on the part of its triangle inside the frustum of pixel centres.

#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace gnomon::detail {

/// A convex polygon: a triangle clipped by five planes has at most eight vertices.
struct FrustumPolygon {
    glm::vec3 v[8];
    std::uint32_t count = 0;
};

/// Sutherland-Hodgman against the planes dot(plane.xyz, p) >= 0 and depth >= near.
/// `tanX`, `tanY` are the half-extents of the image plane at depth 1.
inline FrustumPolygon clipToFrustum(const glm::vec3 (&tri)[3], float tanX, float tanY, float near) {
    FrustumPolygon a, b;
    for (int i = 0; i < 3; ++i)
        a.v[i] = tri[i];
    a.count = 3;
    // x <= tanX z, -x <= tanX z, y <= tanY z, -y <= tanY z, z >= near.
    const glm::vec4 planes[5] = {{-1.0f, 0.0f, tanX, 0.0f},
                                 {1.0f, 0.0f, tanX, 0.0f},
                                 {0.0f, -1.0f, tanY, 0.0f},
                                 {0.0f, 1.0f, tanY, 0.0f},
                                 {0.0f, 0.0f, 1.0f, -near}};
    FrustumPolygon* in = &a;
    FrustumPolygon* out = &b;
    for (const glm::vec4& pl : planes) {
        out->count = 0;
        for (std::uint32_t i = 0; i < in->count; ++i) {
            const glm::vec3& p = in->v[i];
            const glm::vec3& q = in->v[(i + 1) % in->count];
            const float dp = pl.x * p.x + pl.y * p.y + pl.z * p.z + pl.w;
            const float dq = pl.x * q.x + pl.y * q.y + pl.z * q.z + pl.w;
            if (dp >= 0.0f) out->v[out->count++] = p;
            if ((dp >= 0.0f) != (dq >= 0.0f) && out->count < 8)
                out->v[out->count++] = p + (dp / (dp - dq)) * (q - p);
        }
        FrustumPolygon* t = in;
        in = out;
        out = t;
        if (in->count == 0) break;
    }
    return *in;
}

}  // namespace gnomon::detail
