#include "simd_reference.h"

#include <limits>

#include <glm/geometric.hpp>

namespace gnomon::bench {

void referenceEyeTile(const EyeTileInput& in, float* t, std::uint32_t* tri) {
    const detail::TileRect& r = in.rect;
    for (std::uint32_t y = r.y0; y < r.y1; ++y) {
        for (std::uint32_t x = r.x0; x < r.x1; ++x) {
            float best = std::numeric_limits<float>::infinity();
            std::uint32_t bestId = ~0u;
            const float px = float(x) + 0.5f, py = float(y) + 0.5f;
            for (std::uint32_t id = 0; id < in.triangles.size(); ++id) {
                const detail::EyeTriangle& et = in.triangles[id];
                if (int(x) < et.x0 || int(x) > et.x1 || int(y) < et.y0 || int(y) > et.y1) continue;
                float e[4];
                for (int i = 0; i < 4; ++i)
                    e[i] = (et.c0[i] + py * et.cy[i]) + px * et.cx[i];
                if (!(e[0] >= 0.0f && e[1] >= 0.0f && e[2] >= 0.0f && e[3] > 0.0f)) continue;
                const float d = et.det / e[3];
                if (d < best) {
                    best = d;
                    bestId = id;
                }
            }
            const std::size_t i = std::size_t(y - r.y0) * in.stride + (x - r.x0);
            t[i] = best;
            tri[i] = bestId;
        }
    }
}

std::uint32_t referenceOccluded(const ShadowInput& in, const RayPacket& packet) {
    std::uint32_t blocked = 0;
    for (int r = 0; r < 16; ++r) {
        const glm::vec3 q(packet.qx[r], packet.qy[r], packet.qz[r]);
        for (std::uint32_t k = 0; k < packet.count; ++k) {
            const std::uint32_t id = in.ids[packet.first + k];
            if (id == packet.exclude[r]) continue;
            const detail::LightTriangle& t = in.setup[id];
            if (glm::dot(q, t.edge[0]) >= 0.0f && glm::dot(q, t.edge[1]) >= 0.0f &&
                glm::dot(q, t.edge[2]) >= 0.0f && t.det < glm::dot(q, t.normal)) {
                blocked |= 1u << r;
                break;
            }
        }
    }
    return blocked;
}

}  // namespace gnomon::bench
