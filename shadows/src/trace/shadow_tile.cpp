// One shadow query per visible hit and light (paper 5.2): a surface facing away from the
// light is shadowed without a ray; a point nearer the light than every triangle of its cell is
// lit without a test; otherwise one any-hit ray against the cell's triangles.

#include <glm/geometric.hpp>

#include "grid/spot_cone.h"
#include "trace/tile_tracer.h"

namespace gnomon::detail {
namespace {
constexpr std::uint8_t kLit = 255, kShadowed = 0, kBackground = 128;
}

void traceShadowTile(const TileFrame& frame, const TileRect& rect, TileScratch& s) {
    const std::uint32_t stride = s.stride;
    const std::size_t tilePixels = std::size_t(stride) * frame.eyeGrid->tileSize();
    const std::uint32_t w = rect.x1 - rect.x0, h = rect.y1 - rect.y0;
    const bool hard = frame.options->shadows == ShadowMode::kHard;
    const FrameOutput& out = *frame.output;
    const std::size_t imagePixels = std::size_t(frame.view->width) * frame.view->height;

    for (std::size_t l = 0; l < frame.lights.size(); ++l) {
        const Light& light = frame.lights[l];
        const LightGrid* grid = hard ? &frame.lightGrids[l] : nullptr;
        const SpotCone cone = spotCone(light);
        const bool spot = light.type == LightType::kSpot;
        std::uint8_t* lit = s.lit.data() + l * tilePixels;
        std::uint8_t* mask = out.masks ? out.masks + l * imagePixels : nullptr;
        for (std::uint32_t y = 0; y < h; ++y) {
            for (std::uint32_t x = 0; x < w; ++x) {
                const std::uint32_t p = y * stride + x;
                const std::uint32_t id = s.tri[p];
                std::uint8_t value = kBackground;
                if (id != kNoTriangle) {
                    ++s.shadowQueries;
                    const glm::vec3 q = s.point[p] - light.position;  // light to surface
                    if (!(glm::dot(s.normal[p], q) < 0.0f)) {
                        value = kShadowed;  // faces away (or edge-on)
                        ++s.shadowBackFacing;
                    } else if (!hard) {
                        value = (!spot || cone.contains(q)) ? kLit : kShadowed;
                    } else {
                        std::uint32_t face, cell;
                        if (!grid->locate(q, face, cell)) {
                            value = kShadowed;  // outside the spot cone
                        } else if (const float m = grid->cellMinDistance(face, cell);
                                   glm::dot(q, q) < m * m) {  // |q| < m without the sqrt
                            value = kLit;
                            ++s.shadowEarlyLit;
                        } else {
                            ++s.shadowTraced;
                            value = grid->occluded(q, face, cell, id) ? kShadowed : kLit;
                        }
                    }
                }
                lit[p] = value;
                if (mask) mask[std::size_t(rect.y0 + y) * frame.view->width + rect.x0 + x] = value;
            }
        }
    }
}

}  // namespace gnomon::detail
