// The soft-shadow query of every visible point of a tile for one area light: the N points of
// the pixel's stratified sample set (trace/area_sampling.h) that lie in front of the surface
// are traced in packets from the light to the surface point, moved off its surface by its
// error bound (geometry/hit_offset.h) along the normal: every ray of a packet ends at that one
// point, so the hard path's move along each ray (geometry/hit_offset.h) does not apply, and the
// turn of a ray by the offset only moves its sample within the light, which is random anyway.
// Samples behind the surface count as not visible. The visible fraction is
// (unblocked samples) / N, unweighted by angle (CONTRACT.md).

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "geometry/hit_offset.h"
#include "geometry/triangle_setup.h"
#include "trace/area_sampling.h"
#include "trace/shadow_query_kind.h"
#include "trace/soft_tile.h"
#include "trace/soft_traversal.h"

namespace gnomon::detail {

void traceSoftTile(const TileFrame& frame, const TileRect& rect, TileScratch& s, std::size_t l) {
    constexpr std::uint8_t kBackground = 128;
    const SoftTileInputs& soft = *frame.soft;
    const SoftLightInputs& inputs = soft.lights[frame.plans[l].grid];
    const SoftGrid& grid = *inputs.grid;
    const AreaLight& light = grid.light();
    const Light& source = frame.lights[l];
    const float range2 = source.range > 0.0f ? source.range * source.range : INFINITY;
    const std::uint32_t n = soft.samples;
    const Strata strata = lightStrata(light, n);
    const float extent = light.halfExtent();
    const float size = 2.0f * extent;  // the light's width, for the penumbra estimate
    const TriangleInput& in = *frame.triangles;

    const std::uint32_t stride = s.stride;
    const std::size_t tilePixels = std::size_t(stride) * frame.eyeGrid->tileSize();
    const std::uint32_t width = frame.view->width;
    const std::size_t imagePixels = std::size_t(width) * frame.view->height;
    std::uint8_t* lit = s.lit.data() + l * tilePixels;
    std::uint8_t* mask = frame.output->masks ? frame.output->masks + l * imagePixels : nullptr;
    SoftPacket packet;
    const QueryRecorder rec(frame, rect, stride, l);  // query kind
    // The distinct triangles that blocked the previous pixel's rays, tested first for the next
    // one's (an occluder cache): in an umbra they block every ray before its walk begins.
    constexpr std::uint32_t kCached = 4;
    std::uint32_t cached[kCached], cachedCount = 0;
    std::uint32_t found[kCached], foundCount = 0;

    for (std::uint32_t y = 0; y < rect.y1 - rect.y0; ++y) {
        for (std::uint32_t x = 0; x < rect.x1 - rect.x0; ++x) {
            const std::uint32_t p = y * stride + x;
            const std::size_t o = std::size_t(rect.y0 + y) * width + rect.x0 + x;
            if (s.tri[p] == kNoTriangle) {
                lit[p] = kBackground;
                if (mask) mask[o] = kBackground;
                if (inputs.raw) inputs.raw[o] = 0.0f;
                if (inputs.penumbra) inputs.penumbra[o] = -1.0f;
                rec.kind(p, ShadowQueryKind::kBackground);  // query kind
                continue;
            }
            ++s.shadowQueries;
            const glm::vec3 point = s.point(p), normal = s.normal(p);
            const glm::vec3 q0 = point - light.centre;  // light centre to surface
            std::uint32_t visible = 0;
            // Penumbra width by similar triangles from the blockers found (as PCSS estimates
            // it): light size * (receiver to blocker) / (blocker to light), averaged.
            float penumbra = 0.0f;
            std::uint32_t blocked = 0;
            // The whole light behind the surface's plane (max over the light of
            // (sample - point) . normal <= 0), or beyond the light's range: nothing to trace.
            if (!(light.support(normal) - glm::dot(normal, q0) > 0.0f)) {
                ++s.shadowBackFacing;
                rec.kind(p, ShadowQueryKind::kFacesAway);  // query kind
            } else if (!(glm::dot(q0, q0) <= range2)) {
                rec.kind(p, ShadowQueryKind::kOutside);  // query kind
            } else {
                rec.kind(p, ShadowQueryKind::kSoftTraced);  // query kind
                const float d = hitOffset(s.pointError[p], maxAbs(point), maxAbs(q0) + extent);
                packet.o = (point + d * normal) - light.centre;
                packet.oL = grid.toFrame(packet.o);
                const AreaSampler sampler(light, strata,
                                          pixelScramble(rect.x0 + x, rect.y0 + y, soft.seed), q0);
                packet.count = 0;
                foundCount = 0;
                auto flush = [&] {
                    traceSoftPacket(grid, in, s.tri[p], packet, s.soft, inputs.regular,
                                    inputs.regularFace, {cached, cachedCount});
                    for (std::uint32_t k = 0; k < packet.count; ++k) {
                        if (!packet.occluded[k]) {
                            ++visible;
                            continue;
                        }
                        const std::uint32_t id = packet.blocker[k];
                        if (foundCount < kCached &&
                            std::find(found, found + foundCount, id) == found + foundCount)
                            found[foundCount++] = id;
                        const float t = std::clamp(packet.blockedAt[k], 0.0f, 1.0f);
                        penumbra += size * (1.0f - t) / std::fmax(t, 1e-3f);
                        ++blocked;
                    }
                    packet.count = 0;
                };
                for (std::uint32_t i = 0; i < n; ++i) {
                    const glm::vec3 sample = sampler.sample(i);
                    // A sample behind the surface is hidden by the surface itself.
                    if (!(glm::dot(sample - q0, normal) > 0.0f)) continue;
                    packet.add(sample, grid.toFrame(sample));
                    if (packet.count == SoftPacket::kWidth) flush();
                }
                if (packet.count > 0) flush();
                std::copy_n(found, foundCount, cached);
                cachedCount = foundCount;
            }
            // round(255 visible / n), halves up, in integers.
            const std::uint8_t value = std::uint8_t((510u * visible + n) / (2u * n));
            lit[p] = value;
            if (mask) mask[o] = value;
            if (inputs.raw) inputs.raw[o] = float(visible) / float(n);
            if (inputs.penumbra) inputs.penumbra[o] = blocked ? penumbra / float(blocked) : -1.0f;
        }
    }
}

}  // namespace gnomon::detail
