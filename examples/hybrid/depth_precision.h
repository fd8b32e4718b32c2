#pragma once
// How close the rasterizer's stored depth is to the exact depth of the surface it says it
// drew: per surface pixel, the window-space depth of the visible triangle's plane on the pixel
// centre's ray (in double, from the same float matrices), against the stored float, in ulps of
// the stored value. This is the producer error Gnomon's reconstruction bound allows for
// (shadows/src/geometry/depth_unproject.h).

#include <cstdint>

#include <glm/mat4x4.hpp>

#include "gl_raster.h"
#include "gnomon/triangle_input.h"

namespace gnomon::example {

struct DepthPrecision {
    std::uint64_t samples = 0;
    double maxUlps = 0.0;
    std::uint64_t withinHalfUlp = 0;  ///< correctly rounded
    std::uint64_t withinOneUlp = 0;
    std::uint64_t beyondFourUlps = 0;  ///< beyond the 4.5 ulps the reconstruction allows
};

DepthPrecision measureDepthPrecision(const SurfaceBuffers& surface, const TriangleInput& triangles,
                                     const glm::mat4& view, const glm::mat4& projection,
                                     std::uint32_t width, std::uint32_t height);

}  // namespace gnomon::example
