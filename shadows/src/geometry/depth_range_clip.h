#pragma once
// Clipping a convex polygon, already clipped to the near plane, to a range of depths: the part
// of a triangle inside one depth slice of a 3D perspective grid (grid/soft_face_cells.h).

#include <cmath>
#include <cstdint>

#include <glm/vec3.hpp>

#include "geometry/near_clip.h"

namespace gnomon::detail {

/// A convex polygon of at most six vertices (a near-clipped triangle cut by two parallel
/// planes), in (x, y, depth) coordinates.
struct SlabPolygon {
    glm::vec3 v[6];
    std::uint32_t count = 0;
};

/// The part of `in` where lo <= depth (the z component) <= hi; either bound may be infinite.
inline SlabPolygon clipToDepthRange(const ClippedPolygon& in, float lo, float hi) {
    SlabPolygon out;
    glm::vec3 above[5];
    const glm::vec3* from = in.v;
    std::uint32_t n = in.count;
    if (lo > -INFINITY) {
        n = clipToDepthPlane(from, n, lo, true, above);
        from = above;
    }
    if (hi < INFINITY) {
        out.count = clipToDepthPlane(from, n, hi, false, out.v);
    } else {
        for (std::uint32_t i = 0; i < n; ++i)
            out.v[i] = from[i];
        out.count = n;
    }
    return out;
}

}  // namespace gnomon::detail
