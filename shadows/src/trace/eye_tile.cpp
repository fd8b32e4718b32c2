// Eye rays of one tile in object order, as a tiled Z-buffer would (paper 5.1): for each listed
// triangle the eye kernel (trace/eye_raster.h) tests every pixel centre of its rectangle
// inside the tile and keeps the nearest hit. Lists are in ascending triangle id and only a
// strictly nearer hit replaces the current one, so equal distances resolve to the lower id.
// Alpha-masked triangles take a scalar path that looks up the mask at every nearer hit.

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "geometry/alpha_sample.h"
#include "geometry/hit_offset.h"
#include "trace/tile_tracer.h"

namespace gnomon::detail {
namespace {

// The eye kernel's arithmetic (trace/eye_raster_kernel.inl), one pixel at a time, with the
// alpha test on every hit that would replace the current one.
void rasterizeAlphaTriangle(const TriangleInput& in, const EyeTriangle& et, std::uint32_t id,
                            const TileRect& rect, std::uint32_t stride, float* t,
                            std::uint32_t* tri, std::uint64_t& lookups) {
    const int x0 = std::max(et.x0, int(rect.x0)), x1 = std::min(et.x1, int(rect.x1) - 1);
    const int y0 = std::max(et.y0, int(rect.y0)), y1 = std::min(et.y1, int(rect.y1) - 1);
    for (int y = y0; y <= y1; ++y) {
        const float py = float(y) + 0.5f;
        const float r0 = et.c0[0] + py * et.cy[0];
        const float r1 = et.c0[1] + py * et.cy[1];
        const float r2 = et.c0[2] + py * et.cy[2];
        const float r3 = et.c0[3] + py * et.cy[3];
        for (int x = x0; x <= x1; ++x) {
            const float px = float(x) + 0.5f;
            const float e0 = r0 + px * et.cx[0];
            const float e1 = r1 + px * et.cx[1];
            const float e2 = r2 + px * et.cx[2];
            const float plane = r3 + px * et.cx[3];
            const float tt = et.det / plane;
            const std::size_t p = std::size_t(y - int(rect.y0)) * stride + (x - int(rect.x0));
            if (!(e0 >= 0.0f && e1 >= 0.0f && e2 >= 0.0f && plane > 0.0f && tt < t[p])) continue;
            ++lookups;
            if (!alphaSolidAt(in, id, e0, e1, e2)) continue;
            t[p] = tt;
            tri[p] = id;
        }
    }
}

}  // namespace

void traceEyeTile(const TileFrame& frame, const TileRect& rect, TileScratch& s) {
    const EyeGrid& grid = *frame.eyeGrid;
    const std::uint32_t stride = s.stride;
    const std::uint32_t w = rect.x1 - rect.x0, h = rect.y1 - rect.y0;
    for (std::uint32_t y = 0; y < h; ++y) {
        std::fill_n(s.t.data() + y * stride, w, INFINITY);
        std::fill_n(s.tri.data() + y * stride, w, kNoTriangle);
    }
    const TriangleInput& in = *frame.triangles;
    for (const std::uint32_t id : grid.tileTriangles(rect.tile)) {
        if (hasAlpha(in, id))
            rasterizeAlphaTriangle(in, grid.triangle(id), id, rect, stride, s.t.data(),
                                   s.tri.data(), s.alphaTests);
        else
            frame.eyeRaster(grid.triangle(id), id, rect, stride, s.t.data(), s.tri.data());
    }

    // Resolve: barycentrics, world point and eye-facing normal of every hit, and the depth and
    // id outputs. The point comes from barycentrics, which keeps it on its triangle's plane far
    // better than eye + t * d would.
    const EyeView& view = *frame.view;
    const FrameOutput& out = *frame.output;
    for (std::uint32_t y = 0; y < h; ++y) {
        for (std::uint32_t x = 0; x < w; ++x) {
            const std::uint32_t p = y * stride + x;
            const std::size_t o = std::size_t(rect.y0 + y) * view.width + rect.x0 + x;
            const std::uint32_t id = s.tri[p];
            if (id == kNoTriangle) {
                if (out.depth) out.depth[o] = INFINITY;
                if (out.triangleIds) out.triangleIds[o] = kNoTriangle;
                continue;
            }
            const EyeTriangle& et = grid.triangle(id);
            const float px = float(rect.x0 + x) + 0.5f, py = float(rect.y0 + y) + 0.5f;
            // Barycentrics over the plane function, the accurate denominator
            // (geometry/triangle_setup.h).
            float e[4];
            for (int i = 0; i < 4; ++i)
                e[i] = (et.c0[i] + py * et.cy[i]) + px * et.cx[i];
            const float inv = 1.0f / e[3];
            const glm::vec2 b(e[1] * inv, e[2] * inv);
            const glm::vec3* v = in.positions + 3 * std::size_t(id);
            s.bary[p] = b;
            s.point[p] = (1.0f - b.x - b.y) * v[0] + b.x * v[1] + b.y * v[2];
            s.normal[p] = et.normal;
            s.pointError[p] = interpolationError(et.normal, b, v[0], v[1], v[2]);
            if (out.depth) out.depth[o] = s.t[p] * glm::length(view.direction(px, py));
            if (out.triangleIds) out.triangleIds[o] = id;
        }
    }
}

}  // namespace gnomon::detail
