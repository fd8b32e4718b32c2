// Eye rays of one tile in object order, as a tiled Z-buffer would (paper 5.1): for each listed
// triangle, every pixel centre of its rectangle inside the tile is tested with three edge
// functions and the nearest hit kept. Lists are in ascending triangle id and only a strictly
// nearer hit replaces the current one, so equal distances resolve to the lower id.

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "trace/tile_tracer.h"

namespace gnomon::detail {

void traceEyeTile(const TileFrame& frame, const TileRect& rect, TileScratch& s) {
    const EyeGrid& grid = *frame.eyeGrid;
    const std::uint32_t stride = grid.tileSize();
    const std::uint32_t w = rect.x1 - rect.x0, h = rect.y1 - rect.y0;
    for (std::uint32_t y = 0; y < h; ++y) {
        std::fill_n(s.t.data() + y * stride, w, INFINITY);
        std::fill_n(s.tri.data() + y * stride, w, kNoTriangle);
    }

    for (const std::uint32_t id : grid.tileTriangles(rect.tile)) {
        const EyeTriangle& et = grid.triangle(id);
        const int x0 = std::max(et.x0, int(rect.x0)), x1 = std::min(et.x1, int(rect.x1) - 1);
        const int y0 = std::max(et.y0, int(rect.y0)), y1 = std::min(et.y1, int(rect.y1) - 1);
        for (int y = y0; y <= y1; ++y) {
            const float py = float(y) + 0.5f;
            // Same operation order for every triangle: (c0 + py * cy) + px * cx, so a shared
            // edge evaluates to exactly opposite values in its two triangles.
            const float r0 = et.c0[0] + py * et.cy[0];
            const float r1 = et.c0[1] + py * et.cy[1];
            const float r2 = et.c0[2] + py * et.cy[2];
            const float r3 = et.c0[3] + py * et.cy[3];
            float* tRow = s.t.data() + (std::uint32_t(y) - rect.y0) * stride - rect.x0;
            std::uint32_t* idRow = s.tri.data() + (std::uint32_t(y) - rect.y0) * stride - rect.x0;
            // Branch-free body so the compiler vectorises it across pixels of the row.
            for (int x = x0; x <= x1; ++x) {
                const float px = float(x) + 0.5f;
                const float e0 = r0 + px * et.cx[0];
                const float e1 = r1 + px * et.cx[1];
                const float e2 = r2 + px * et.cx[2];
                const float plane = r3 + px * et.cx[3];
                const float t = et.det / plane;
                const bool hit =
                    (e0 >= 0.0f) & (e1 >= 0.0f) & (e2 >= 0.0f) & (plane > 0.0f) & (t < tRow[x]);
                tRow[x] = hit ? t : tRow[x];
                idRow[x] = hit ? id : idRow[x];
            }
        }
    }

    // Resolve: barycentrics, world point and eye-facing normal of every hit, and the depth and
    // id outputs. The point comes from barycentrics, which keeps it on its triangle's plane far
    // better than eye + t * d would.
    const TriangleInput& in = *frame.triangles;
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
            float e[3];
            for (int i = 0; i < 3; ++i)
                e[i] = (et.c0[i] + py * et.cy[i]) + px * et.cx[i];
            const float inv = 1.0f / (e[0] + e[1] + e[2]);
            const glm::vec2 b(e[1] * inv, e[2] * inv);
            const glm::vec3* v = in.positions + 3 * std::size_t(id);
            s.bary[p] = b;
            s.point[p] = (1.0f - b.x - b.y) * v[0] + b.x * v[1] + b.y * v[2];
            const glm::vec3 n = glm::normalize(glm::cross(v[1] - v[0], v[2] - v[0]));
            s.normal[p] = et.backFacing ? -n : n;
            if (out.depth) out.depth[o] = s.t[p] * glm::length(view.direction(px, py));
            if (out.triangleIds) out.triangleIds[o] = id;
        }
    }
}

}  // namespace gnomon::detail
