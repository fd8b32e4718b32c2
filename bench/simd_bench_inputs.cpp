#include "simd_bench_inputs.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "geometry/triangle_setup.h"
#include "grid/eye_view.h"

namespace gnomon::bench {

namespace {

using detail::EdgeSetup;
using detail::edgeSetup;

float logUniform(std::mt19937& rng, float lo, float hi) {
    std::uniform_real_distribution<float> u(std::log(lo), std::log(hi));
    return std::exp(u(rng));
}

// Three vertices around a centre: random angles at least 40 degrees apart keep the triangles
// from being slivers, so the projected size is close to `radius`.
void triangleAngles(std::mt19937& rng, float angles[3]) {
    std::uniform_real_distribution<float> u(0.0f, 6.2831853f);
    const float start = u(rng);
    std::uniform_real_distribution<float> step(0.7f, 2.8f);
    angles[0] = start;
    angles[1] = start + step(rng);
    angles[2] = angles[1] + std::min(step(rng), 6.2831853f - 0.7f - (angles[1] - start));
}

}  // namespace

EyeTileInput makeEyeTile(std::uint32_t seed, std::uint32_t triangleCount) {
    std::mt19937 rng(seed);
    // A 1024 x 1024 view with a 60 degree field of view; the tile is (5, 3) in 64-pixel tiles.
    detail::EyeView view;
    view.width = view.height = 1024;
    view.halfWidth = view.halfHeight = 512.0f;
    view.pixelSize = 2.0f * std::tan(30.0f * 3.14159265358979f / 180.0f) / 1024.0f;
    EyeTileInput in;
    in.rect = {3 * 16 + 5, 5 * 64, 3 * 64, 6 * 64, 4 * 64};
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::uniform_real_distribution<float> depth(2.0f, 50.0f);
    while (in.triangles.size() < triangleCount) {
        const float radius = 0.5f * logUniform(rng, 2.0f, 64.0f);
        // Centre anywhere the triangle still overlaps the tile, so many straddle its border.
        const float cx = float(in.rect.x0) - radius + unit(rng) * (64.0f + 2.0f * radius);
        const float cy = float(in.rect.y0) - radius + unit(rng) * (64.0f + 2.0f * radius);
        const float z = depth(rng);
        float angles[3];
        triangleAngles(rng, angles);
        glm::vec3 v[3];
        float minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY;
        // Every other triangle has its vertices on pixel centres, so its edges run through
        // pixel centres where the edge functions are rounding noise around 0: there a kernel
        // that reorders or fuses an operation decides differently from the reference.
        const bool snapped = in.triangles.size() % 2 == 1;
        for (int i = 0; i < 3; ++i) {
            float sx = cx + radius * std::cos(angles[i]);
            float sy = cy + radius * std::sin(angles[i]);
            if (snapped) {
                sx = std::floor(sx) + 0.5f;
                sy = std::floor(sy) + 0.5f;
            }
            // Slanted planes: each vertex at its own depth within +-20%.
            v[i] = (z * (0.8f + 0.4f * unit(rng))) * view.direction(sx, sy);
            minX = std::fmin(minX, sx);
            maxX = std::fmax(maxX, sx);
            minY = std::fmin(minY, sy);
            maxY = std::fmax(maxY, sy);
        }
        const EdgeSetup s = edgeSetup(v[0], v[1], v[2]);
        if (!(s.det != 0.0f)) continue;
        const float sign = s.det > 0.0f ? 1.0f : -1.0f;
        detail::EyeTriangle et{};
        // As EyeGrid: centres x + 0.5 in [minX, maxX], one pixel of margin.
        et.x0 = std::max(0, int(std::floor(minX - 0.5f)) - 1);
        et.y0 = std::max(0, int(std::floor(minY - 0.5f)) - 1);
        et.x1 = std::min(1023, int(std::floor(maxX - 0.5f)) + 1);
        et.y1 = std::min(1023, int(std::floor(maxY - 0.5f)) + 1);
        for (int i = 0; i < 4; ++i) {
            const glm::vec3 e = sign * (i < 3 ? s.n[i] : s.normal);
            et.cx[i] = view.pixelSize * glm::dot(e, view.right);
            et.cy[i] = -view.pixelSize * glm::dot(e, view.up);
            et.c0[i] =
                glm::dot(e, view.forward) - view.halfWidth * et.cx[i] - view.halfHeight * et.cy[i];
        }
        et.det = std::fabs(s.det);
        et.normal = glm::normalize(sign * s.normal);
        in.triangles.push_back(et);
    }
    return in;
}

namespace {

constexpr float kCellU = 0.2f, kCellV = -0.1f;  // cell corner in face coordinates (u/w, v/w)
constexpr float kCellWidth = 2.0f / 256.0f;     // a 256 x 256 face over [-1, 1]

// A triangle overlapping the cell's square, `lo`..`hi` from the light along the face axis.
detail::LightTriangle shadowTriangle(std::mt19937& rng, float lo, float hi, glm::vec3 v[3]) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (;;) {
        const float radius = logUniform(rng, 0.25f * kCellWidth, 4.0f * kCellWidth);
        const float cu = kCellU - radius + unit(rng) * (kCellWidth + 2.0f * radius);
        const float cv = kCellV - radius + unit(rng) * (kCellWidth + 2.0f * radius);
        const float d = lo + unit(rng) * (hi - lo);
        float angles[3];
        triangleAngles(rng, angles);
        for (int i = 0; i < 3; ++i) {
            const float di = d * (0.95f + 0.1f * unit(rng));
            v[i] = di * glm::vec3(cu + radius * std::cos(angles[i]),
                                  cv + radius * std::sin(angles[i]), 1.0f);
        }
        const EdgeSetup s = edgeSetup(v[0], v[1], v[2]);
        if (!(s.det != 0.0f)) continue;
        const float sign = s.det > 0.0f ? 1.0f : -1.0f;
        detail::LightTriangle t{};
        for (int k = 0; k < 3; ++k)
            t.edge[k] = sign * s.n[k];
        t.normal = sign * s.normal;
        // LightGrid adds a bound on the test's rounding; its size does not matter here.
        t.det = std::fabs(s.det) * (1.0f + 1e-6f);
        t.listDistance = 0.0f;
        return t;
    }
}

}  // namespace

ShadowInput makeShadowInput(std::uint32_t seed, std::uint32_t packetCount) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    ShadowInput in;
    // Pool ids [0, kFront) lie between the light and every receiver (occluders), the rest
    // from the receivers' depth outwards (the receivers' own surfaces and what is behind).
    constexpr std::uint32_t kFront = 2048, kPool = 8192;
    std::vector<glm::vec3> vertices(3 * kPool);
    for (std::uint32_t i = 0; i < kPool; ++i)
        in.setup.push_back(i < kFront ? shadowTriangle(rng, 1.0f, 9.0f, &vertices[3 * i])
                                      : shadowTriangle(rng, 10.0f, 60.0f, &vertices[3 * i]));
    std::uniform_int_distribution<std::uint32_t> countDist(0, 200);
    std::uniform_int_distribution<std::uint32_t> frontId(0, kFront - 1), backId(kFront, kPool - 1);
    for (std::uint32_t p = 0; p < packetCount; ++p) {
        RayPacket packet;
        // Lit regions list no occluder at all; shadowed ones a few, in list order anywhere.
        const float frontShare = unit(rng) < 0.45f ? 0.0f : 0.1f * unit(rng);
        const std::uint32_t count = countDist(rng);
        std::vector<std::uint32_t> list;
        while (list.size() < count) {
            const std::uint32_t id = unit(rng) < frontShare ? frontId(rng) : backId(rng);
            if (std::find(list.begin(), list.end(), id) == list.end()) list.push_back(id);
        }
        std::sort(list.begin(), list.end());
        packet.first = std::uint32_t(in.ids.size());
        packet.count = count;
        in.ids.insert(in.ids.end(), list.begin(), list.end());
        for (int r = 0; r < 16; ++r) {
            glm::vec3 dir(kCellU + unit(rng) * kCellWidth, kCellV + unit(rng) * kCellWidth, 1.0f);
            // One ray in four aims at a point on an edge of a listed triangle, where the edge
            // test is rounding noise around 0 (as on a mesh's shared edges), so the check sees
            // any kernel whose rounding differs from the reference's.
            if (count && unit(rng) < 0.25f) {
                const std::uint32_t id =
                    list[std::uniform_int_distribution<std::uint32_t>(0, count - 1)(rng)];
                const int k = int(unit(rng) * 2.999f);
                const float s = unit(rng);
                dir = (1.0f - s) * vertices[3 * id + k] + s * vertices[3 * id + (k + 1) % 3];
            }
            const glm::vec3 q = (10.0f + 10.0f * unit(rng)) * glm::normalize(dir);
            packet.qx[r] = q.x;
            packet.qy[r] = q.y;
            packet.qz[r] = q.z;
            // The triangle the ray starts on is listed in its cell; when the list is empty any
            // id will do.
            packet.exclude[r] =
                count ? list[std::uniform_int_distribution<std::uint32_t>(0, count - 1)(rng)] : 0u;
        }
        in.packets.push_back(packet);
    }
    return in;
}

}  // namespace gnomon::bench
