// One shadow query per visible hit and light (paper 5.2): a surface facing away from the
// light is shadowed without a ray; a point nearer the light than every triangle of its cell is
// lit without a test; otherwise one any-hit ray against the cell's triangles. The ray starts
// at the hit moved off its surface by its error bound (geometry/hit_offset.h). Each light
// kind and cost has its own pixel loop, so nothing branches per pixel on them; traced lights
// are SIMD kernels (trace/shadow_local_kernel.inl, trace/shadow_sun_kernel.inl).

#include <glm/geometric.hpp>

#include "grid/spot_cone.h"
#include "trace/shadow_query_kind.h"
#include "trace/soft_tile.h"
#include "trace/tile_tracer.h"

namespace gnomon::detail {
namespace {

constexpr std::uint8_t kLit = 255, kShadowed = 0, kBackground = 128;

// Visits every pixel of the tile, writing what `query` answers for surface pixels.
template <class Query>
void forEachPixel(const TileFrame& frame, const TileRect& rect, TileScratch& s, std::size_t l,
                  Query&& query) {
    const std::uint32_t stride = s.stride;
    const std::size_t tilePixels = std::size_t(stride) * frame.eyeGrid->tileSize();
    const std::uint32_t w = rect.x1 - rect.x0, h = rect.y1 - rect.y0;
    const std::size_t imagePixels = std::size_t(frame.view->width) * frame.view->height;
    std::uint8_t* lit = s.lit.data() + l * tilePixels;
    std::uint8_t* mask = frame.output->masks ? frame.output->masks + l * imagePixels : nullptr;
    const QueryRecorder rec(frame, rect, stride, l);  // query kind
    for (std::uint32_t y = 0; y < h; ++y) {
        for (std::uint32_t x = 0; x < w; ++x) {
            const std::uint32_t p = y * stride + x;
            std::uint8_t value = kBackground;
            if (s.tri[p] != kNoTriangle) {
                ++s.shadowQueries;
                value = query(p, rec);
            } else {
                rec.kind(p, ShadowQueryKind::kBackground);  // query kind
            }
            lit[p] = value;
            if (mask) mask[std::size_t(rect.y0 + y) * frame.view->width + rect.x0 + x] = value;
        }
    }
}

// Point and spot lights: the facing, range and cone tests every cost shares. Returns true
// when they decide (value set).
struct LocalLight {
    glm::vec3 position;
    float range2;  // squared range, or +inf
    SpotCone cone;
    bool spot;

    LocalLight(const Light& l)
        : position(l.position),
          range2(l.range > 0.0f ? l.range * l.range : INFINITY),
          cone(spotCone(l)),
          spot(l.type == LightType::kSpot) {}

    bool decided(const TileScratch& s, std::uint32_t p, const glm::vec3& q,
                 std::uint8_t& value) const {
        if (!(glm::dot(s.normal(p), q) < 0.0f)) {
            value = kShadowed;  // faces away (or edge-on)
            return true;
        }
        if (!(glm::dot(q, q) <= range2) || (spot && !cone.contains(q))) {
            value = kShadowed;
            return true;
        }
        return false;
    }
};

void unshadowedLocal(const TileFrame& frame, const TileRect& rect, TileScratch& s, std::size_t l) {
    const LocalLight light(frame.lights[l]);
    forEachPixel(frame, rect, s, l, [&](std::uint32_t p, const QueryRecorder& rec) {
        std::uint8_t value;
        const glm::vec3 q = s.point(p) - light.position;
        if (light.decided(s, p, q, value)) {
            s.shadowBackFacing += glm::dot(s.normal(p), q) >= 0.0f;
            rec.decided(p, glm::dot(s.normal(p), q) >= 0.0f);  // query kind
            return value;
        }
        rec.kind(p, ShadowQueryKind::kUnshadowed);  // query kind
        return kLit;
    });
}

void unshadowedSun(const TileFrame& frame, const TileRect& rect, TileScratch& s, std::size_t l) {
    const glm::vec3 w = frame.lights[l].direction;
    forEachPixel(frame, rect, s, l, [&](std::uint32_t p, const QueryRecorder& rec) {
        if (!(glm::dot(s.normal(p), w) < 0.0f)) {
            ++s.shadowBackFacing;
            rec.kind(p, ShadowQueryKind::kFacesAway);  // query kind
            return kShadowed;
        }
        rec.kind(p, ShadowQueryKind::kUnshadowed);  // query kind
        return kLit;
    });
}

}  // namespace

void traceShadowTile(const TileFrame& frame, const TileRect& rect, TileScratch& s) {
    for (std::size_t l = 0; l < frame.lights.size(); ++l) {
        const LightPlan& plan = frame.plans[l];
        if (plan.soft) {
            traceSoftTile(frame, rect, s, l);  // area lights in soft mode (trace/soft_tile.h)
            continue;
        }
        const bool sun = frame.lights[l].type == LightType::kDirectional;
        switch (plan.cost) {
            case LightCost::kCulled:
                forEachPixel(frame, rect, s, l, [](std::uint32_t p, const QueryRecorder& rec) {
                    rec.kind(p, ShadowQueryKind::kCulled);  // query kind
                    return kShadowed;
                });
                break;
            case LightCost::kUnshadowed:
                if (sun)
                    unshadowedSun(frame, rect, s, l);
                else
                    unshadowedLocal(frame, rect, s, l);
                break;
            case LightCost::kTraced:
                if (sun)
                    frame.kernels->sunShadows(frame, rect, s, l, frame.sunGrids[plan.grid]);
                else
                    frame.kernels->localShadows(frame, rect, s, l, frame.lightGrids[plan.grid]);
                break;
        }
    }
}

}  // namespace gnomon::detail
