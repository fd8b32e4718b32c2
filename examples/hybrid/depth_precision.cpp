#include "depth_precision.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace gnomon::example {

DepthPrecision measureDepthPrecision(const SurfaceBuffers& surface, const TriangleInput& in,
                                     const glm::mat4& view, const glm::mat4& projection,
                                     std::uint32_t width, std::uint32_t height) {
    DepthPrecision d;
    const glm::dmat4 p(projection);
    const glm::dmat4 toWorld = glm::inverse(glm::dmat4(view));
    const glm::dvec3 eye(toWorld[3]);
    for (std::uint32_t y = 0; y < height; ++y) {
        for (std::uint32_t x = 0; x < width; ++x) {
            const std::size_t i = std::size_t(y) * width + x;
            const std::uint32_t id = surface.ids[i];
            if (id == kNoTriangle || id >= in.count) continue;
            // OpenGL's rows: y counts up from the bottom, as the normalised device coordinate.
            const double nx = 2.0 * (x + 0.5) / width - 1.0, ny = 2.0 * (y + 0.5) / height - 1.0;
            const glm::dvec3 dir =
                glm::dmat3(toWorld) * glm::dvec3(nx / p[0][0], ny / p[1][1], -1.0);
            const glm::dvec3 v0(in.positions[3 * std::size_t(id)]);
            const glm::dvec3 v1(in.positions[3 * std::size_t(id) + 1]);
            const glm::dvec3 v2(in.positions[3 * std::size_t(id) + 2]);
            const glm::dvec3 n = glm::cross(v1 - v0, v2 - v0);
            const double s = glm::dot(n, v0 - eye) / glm::dot(n, dir);  // view depth: dir.z = -1
            if (!(s > 0.0) || !std::isfinite(s)) continue;
            const double exact = 0.5 * (-p[2][2] + p[3][2] / s) + 0.5;
            const float z = surface.depth[i];
            const double ulp = double(std::nextafter(z, 2.0f) - z);
            const double ulps = std::fabs(double(z) - exact) / ulp;
            ++d.samples;
            d.maxUlps = std::fmax(d.maxUlps, ulps);
            d.withinHalfUlp += ulps <= 0.5;
            d.withinOneUlp += ulps <= 1.0;
            d.beyondFourUlps += ulps > 4.5;
        }
    }
    return d;
}

}  // namespace gnomon::example
