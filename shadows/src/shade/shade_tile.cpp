// Diffuse shading of one tile: interpolated vertex colour times (ambient + sum over lit lights
// of colour * max(0, N.L)), then tone mapping with the previous frame's range and sRGB encoding
// (paper 5.1). Barycentrics come from the 3D hit, so interpolation is perspective-correct.

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>

#include "trace/tile_tracer.h"

namespace gnomon::detail {
namespace {
// Background: a dark blue-grey, opaque, so the PNG reads as a picture in any viewer.
constexpr std::uint8_t kBackground[4] = {26, 30, 40, 255};
}  // namespace

void shadeTile(const TileFrame& frame, const TileRect& rect, TileScratch& s) {
    const std::uint32_t stride = s.stride;
    const std::size_t tilePixels = std::size_t(stride) * frame.eyeGrid->tileSize();
    const std::uint32_t w = rect.x1 - rect.x0, h = rect.y1 - rect.y0;
    const TriangleInput& in = *frame.triangles;
    const float ambient = frame.options->ambient;
    const float lo = frame.range.min;
    const float scale = 1.0f / std::max(frame.range.max - frame.range.min, 1e-12f);
    std::uint8_t* color = frame.output->color;
    // Locals, not the scratch fields: stores through `s` may alias the output bytes, which
    // keeps the compiler from holding the range in registers.
    float minIntensity = s.minIntensity, maxIntensity = s.maxIntensity;

    for (std::uint32_t y = 0; y < h; ++y) {
        for (std::uint32_t x = 0; x < w; ++x) {
            const std::uint32_t p = y * stride + x;
            const std::uint32_t id = s.tri[p];
            std::uint8_t* o =
                color ? color + 4 * (std::size_t(rect.y0 + y) * frame.view->width + rect.x0 + x)
                      : nullptr;
            if (id == kNoTriangle) {
                if (o) std::copy_n(kBackground, 4, o);
                continue;
            }
            const glm::vec2 b = s.bary[p];
            const float b0 = 1.0f - b.x - b.y;
            const std::size_t v = 3 * std::size_t(id);
            const glm::vec3 albedo =
                in.colors ? b0 * in.colors[v] + b.x * in.colors[v + 1] + b.y * in.colors[v + 2]
                          : glm::vec3(1.0f);
            glm::vec3 n = s.normal[p];
            if (in.normals) {
                const glm::vec3 sn =
                    b0 * in.normals[v] + b.x * in.normals[v + 1] + b.y * in.normals[v + 2];
                const float len = glm::length(sn);
                // The shading normal is flipped to the side the eye sees, like the geometric one.
                if (len > 0.0f) n = glm::dot(sn, n) < 0.0f ? -sn / len : sn / len;
            }
            glm::vec3 irradiance(ambient);
            for (std::size_t l = 0; l < frame.lights.size(); ++l) {
                const std::uint8_t lit = s.lit[l * tilePixels + p];
                if (lit == 0) continue;
                const Light& light = frame.lights[l];
                const glm::vec3 toLight = light.type == LightType::kDirectional
                                              ? -glm::normalize(light.direction)
                                              : glm::normalize(light.position - s.point[p]);
                // Hard shadows are 0 or 255; a soft light's value is its visible fraction,
                // which scales its intensity (1 exactly for 255, so hard shading is unchanged).
                const float visible = lit == 255 ? 1.0f : float(lit) / 255.0f;
                irradiance +=
                    frame.lights[l].color * (visible * std::max(0.0f, glm::dot(n, toLight)));
            }
            const glm::vec3 c = albedo * irradiance;
            minIntensity = std::min(minIntensity, std::min(c.r, std::min(c.g, c.b)));
            maxIntensity = std::max(maxIntensity, std::max(c.r, std::max(c.g, c.b)));
            if (o) {
                const std::uint8_t rgba[4] = {frame.srgb->encode((c.r - lo) * scale),
                                              frame.srgb->encode((c.g - lo) * scale),
                                              frame.srgb->encode((c.b - lo) * scale), 255};
                std::memcpy(o, rgba, 4);  // one store instead of four
            }
        }
    }
    s.minIntensity = minIntensity;
    s.maxIntensity = maxIntensity;
}

}  // namespace gnomon::detail
