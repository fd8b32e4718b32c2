#include "trace/soft_traversal.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include <glm/geometric.hpp>

#include "geometry/alpha_sample.h"
#include "simd/simd_width.h"

namespace gnomon::detail {
namespace {

// A ray's part in one face, in grid units: cell coordinates (gx, gy) in [0, res] and the slice
// coordinate gz in [0, slices], at both ends. In these coordinates the part is a line.
struct FaceSpan {
    float gx0, gy0, gz0, gx1, gy1, gz1;
    float zLo, zHi;    // min and max of gz0, gz1
    float dxdz, dydz;  // slopes of the line per slice unit (0 when gz is constant)
};

// Plain comparisons: std::fmax and std::fmin are library calls on baseline x86-64 (NaN
// rules), and these values are never NaN.
inline float maxf(float a, float b) {
    return a > b ? a : b;
}
inline float minf(float a, float b) {
    return a < b ? a : b;
}

// Relative tolerance of the face-region clip: neighbouring faces overlap by this much, so a ray
// along a face boundary is covered by rounding on both sides.
constexpr float kRegionSlack = 1e-5f;

bool faceSpan(const SoftGrid& grid, std::uint32_t f, const glm::vec3& sL, const glm::vec3& oL,
              FaceSpan& span) {
    const SoftFace& face = grid.face(f);
    const glm::vec3 a = SoftGrid::faceCoords(f, sL), b = SoftGrid::faceCoords(f, oL);
    // Keeps t in [t0, t1] where g0 + t (g1 - g0) >= 0 (g0, g1: the values at t = 0 and 1).
    float t0 = 0.0f, t1 = 1.0f;
    auto clip = [&](float g0, float g1) {
        if (g0 >= 0.0f && g1 >= 0.0f) return true;
        if (g0 < 0.0f && g1 < 0.0f) return false;
        const float t = g0 / (g0 - g1);
        if (g0 < 0.0f)
            t0 = maxf(t0, t);
        else
            t1 = minf(t1, t);
        return t0 <= t1;
    };
    // Depth first: every sample is short of the face's nearest caster, so this clip always
    // cuts; the sides are then tested at the clipped ends, where they mostly hold already.
    const float lo = face.wLo * (1.0f - kRegionSlack), hi = face.wHi * (1.0f + kRegionSlack);
    if (!clip(a.z - lo, b.z - lo) || !clip(hi - a.z, hi - b.z)) return false;
    glm::vec3 pa = a + t0 * (b - a), pb = a + t1 * (b - a);
    const float k = 1.0f + kRegionSlack;
    auto inside = [&](const glm::vec3& q) {
        return k * q.z >= std::fabs(q.x) && k * q.z >= std::fabs(q.y);
    };
    if (!inside(pa) || !inside(pb)) {
        t0 = 0.0f;
        t1 = 1.0f;
        if (!clip(k * pa.z - pa.x, k * pb.z - pb.x) || !clip(k * pa.z + pa.x, k * pb.z + pb.x) ||
            !clip(k * pa.z - pa.y, k * pb.z - pb.y) || !clip(k * pa.z + pa.y, k * pb.z + pb.y))
            return false;
        const glm::vec3 qa = pa + t0 * (pb - pa), qb = pa + t1 * (pb - pa);
        pa = qa;
        pb = qb;
    }
    const float res = float(grid.resolution()), sl = float(grid.slices());
    auto map = [&](const glm::vec3& p, float& gx, float& gy, float& gz) {
        const float inv = 1.0f / p.z;  // one division; the footprint's growth covers its ulp
        gx = std::clamp((p.x * inv + 1.0f) * 0.5f * res, 0.0f, res);
        gy = std::clamp((p.y * inv + 1.0f) * 0.5f * res, 0.0f, res);
        gz = std::clamp((face.invLo - inv) * face.zScale, 0.0f, sl);
    };
    map(pa, span.gx0, span.gy0, span.gz0);
    map(pb, span.gx1, span.gy1, span.gz1);
    span.zLo = minf(span.gz0, span.gz1);
    span.zHi = maxf(span.gz0, span.gz1);
    const float dz = span.gz1 - span.gz0;
    const float invDz = dz != 0.0f ? 1.0f / dz : 0.0f;
    span.dxdz = (span.gx1 - span.gx0) * invDz;
    span.dydz = (span.gy1 - span.gy0) * invDz;
    return true;
}

int cellOf(float g, int count) {
    return std::clamp(int(g), 0, count - 1);
}

// Tests one triangle against every ray of the packet still unblocked, four lanes at once.
// Lane for lane the same IEEE operations as one ray at a time (contraction is off), so the
// answer does not depend on the packet a ray is in.
void testTriangle(const SoftGrid& grid, const TriangleInput& in, std::uint32_t id, SoftPacket& p,
                  std::uint32_t& active, SoftScratch& scratch) {
    using V = Simd<4>;
    const SoftTriangle& t = grid.triangle(id);
    scratch.tests += active;
    // The shading-point side is shared by the whole packet.
    const float fo = glm::dot(t.normal, p.o) - t.det;
    if (!(std::fabs(fo) > t.slack)) return;
    const V::F sx = V::load(p.sx), sy = V::load(p.sy), sz = V::load(p.sz);
    const V::F fs = (sx * t.normal.x + sy * t.normal.y + sz * t.normal.z) - t.det;
    // Both ends on one side of the plane: no crossing.
    V::I hit = fo > 0.0f ? (fs < 0.0f) : (fs > 0.0f);
    const V::F dx = V::load(p.dx), dy = V::load(p.dy), dz = V::load(p.dz);
    const V::F mx = V::load(p.mx), my = V::load(p.my), mz = V::load(p.mz);
    V::F e[3];
    for (int i = 0; i < 3; ++i)
        e[i] = (dx * t.m[i].x + dy * t.m[i].y + dz * t.m[i].z) +
               (mx * t.d[i].x + my * t.d[i].y + mz * t.d[i].z);
    const V::I inside = ((e[0] >= 0.0f) & (e[1] >= 0.0f) & (e[2] >= 0.0f)) |
                        ((e[0] <= 0.0f) & (e[1] <= 0.0f) & (e[2] <= 0.0f));
    V::I occluded;
    std::memcpy(&occluded, p.occluded, sizeof occluded);
    hit = hit & inside & ~occluded;
    if (!(hit[0] | hit[1] | hit[2] | hit[3])) return;
    for (std::uint32_t k = 0; k < SoftPacket::kWidth; ++k) {
        if (!hit[k]) continue;
        if (hasAlpha(in, id) && !alphaSolidAt(in, id, e[0][k], e[1][k], e[2][k])) continue;
        p.occluded[k] = -1;
        p.blockedAt[k] = fs[k] / (fs[k] - fo);
        p.blocker[k] = id;
        --active;
    }
}

// Visits the cells (x, y) of a res x res grid that the segment (x0, y0) -> (x1, y1), in cell
// units, passes through, in order (Amanatides and Woo's DDA). Where it passes within `eps` of a
// corner both neighbours are visited too. Stops early when visit returns false.
template <class Visit>
void walkCells(float x0, float y0, float x1, float y1, int res, float eps, Visit&& visit) {
    int ix = cellOf(x0, res), iy = cellOf(y0, res);
    const int ex = cellOf(x1, res), ey = cellOf(y1, res);
    if (!visit(ix, iy) || (ix == ex && iy == ey)) return;  // most parts stay in one cell
    const int sx = ex > ix ? 1 : -1, sy = ey > iy ? 1 : -1;
    const float dx = x1 - x0, dy = y1 - y0;
    // Line parameter at the next boundary of each axis, and per cell.
    float tx = INFINITY, ty = INFINITY, ddx = INFINITY, ddy = INFINITY;
    if (ex != ix) {
        const float inv = 1.0f / dx;
        tx = ((sx > 0 ? float(ix + 1) : float(ix)) - x0) * inv;
        ddx = std::fabs(inv);
    }
    if (ey != iy) {
        const float inv = 1.0f / dy;
        ty = ((sy > 0 ? float(iy + 1) : float(iy)) - y0) * inv;
        ddy = std::fabs(inv);
    }
    // eps cells along the line, as a parameter: eps / max(|dx|, |dy|).
    const float tEps = eps * minf(ddx, ddy);
    // Each step moves an axis that has not reached its end cell, so this ends after at most
    // |ex - ix| + |ey - iy| steps whatever the rounding of tx and ty.
    while (ix != ex || iy != ey) {
        bool stepX = ix != ex, stepY = iy != ey;
        if (stepX && stepY) {
            if (tx < ty - tEps)
                stepY = false;
            else if (ty < tx - tEps)
                stepX = false;
        }
        if (stepX && stepY && (!visit(ix + sx, iy) || !visit(ix, iy + sy))) return;
        if (stepX) {
            ix += sx;
            tx += ddx;
        }
        if (stepY) {
            iy += sy;
            ty += ddy;
        }
        if (!visit(ix, iy)) return;
    }
}

}  // namespace

void SoftPacket::add(const glm::vec3& sample, const glm::vec3& sampleL) {
    const std::uint32_t k = count++;
    s[k] = sample;
    sL[k] = sampleL;
    const glm::vec3 d = o - sample, m = glm::cross(sample, o);
    sx[k] = sample.x;
    sy[k] = sample.y;
    sz[k] = sample.z;
    dx[k] = d.x;
    dy[k] = d.y;
    dz[k] = d.z;
    mx[k] = m.x;
    my[k] = m.y;
    mz[k] = m.z;
    occluded[k] = 0;
}

void traceSoftPacket(const SoftGrid& grid, const TriangleInput& in, std::uint32_t exclude,
                     SoftPacket& p, SoftScratch& scratch, const RegularGridCount* regular,
                     const RegularGridCount* regularFace, std::span<const std::uint32_t> testFirst) {
    const std::uint32_t stamp = scratch.nextStamp();
    std::uint32_t active = p.count;
    for (std::uint32_t k = p.count; k < SoftPacket::kWidth; ++k) {
        // Unused lanes: blocked from the start, so they never count; zeros keep them finite.
        p.sx[k] = p.sy[k] = p.sz[k] = p.dx[k] = p.dy[k] = p.dz[k] = 0.0f;
        p.mx[k] = p.my[k] = p.mz[k] = 0.0f;
        p.occluded[k] = -1;
    }
    scratch.rays += p.count;
    auto visit = [&](std::uint32_t id) {
        if (id == exclude) return;
        SoftScratch::MailSlot& slot = scratch.mailbox[id & (SoftScratch::kMailSlots - 1)];
        if (slot.id == id && slot.stamp == stamp) return;
        slot = {id, stamp};
        testTriangle(grid, in, id, p, active, scratch);
    };
    for (std::uint32_t id : testFirst) {
        if (active == 0) break;
        visit(id);
    }
    if (regular) {
        const glm::vec3 c = grid.light().centre;
        for (std::uint32_t k = 0; k < p.count; ++k) {
            scratch.regularCells += regular->cellsCrossed(c + p.s[k], c + p.o);
            if (regularFace)
                scratch.regularFaceCells += regularFace->cellsCrossed(c + p.s[k], c + p.o);
        }
    }

    const int res = int(grid.resolution()), slices = int(grid.slices());
    // Tolerance of the walk, in cells: above the rounding of the projection (~1e-6 relative to
    // the face's extent of res cells). Slices within it of a ray are visited, and so are both
    // neighbours of a corner the line passes within it of.
    const float grow = 1e-3f + 4e-6f * float(res);
    FaceSpan spans[SoftPacket::kWidth];
    bool has[SoftPacket::kWidth];
    // From the shading point towards the light: its own face first, slices from far to near,
    // the near list last. The first blocker found is then the one nearest the shading point
    // more often than not, which is what the denoise's penumbra estimate wants (and contact
    // occluders are the common case).
    const glm::vec3 a = glm::abs(p.oL);
    const int k0 = (a.x >= a.y && a.x >= a.z) ? 0 : (a.y >= a.z ? 1 : 2);
    const std::uint32_t first = std::uint32_t(2 * k0 + (p.oL[k0] < 0.0f ? 1 : 0));
    for (std::uint32_t step = 0; step < SoftGrid::kFaces; ++step) {
        const std::uint32_t f = step == 0 ? first : (step <= first ? step - 1 : step);
        const SoftFace& face = grid.face(f);
        if (!face.active) continue;
        // Every sample is inside the near cube, so short of the face's nearest caster; depth
        // along the face is linear on the segment, so it reaches that depth only if the shared
        // end o does (at most three faces, often one, pass this for the whole packet).
        if (SoftGrid::faceCoords(f, p.oL).z < face.wLo * (1.0f - 2e-5f)) continue;
        bool any = false;
        for (std::uint32_t k = 0; k < p.count; ++k) {
            has[k] = faceSpan(grid, f, p.sL[k], p.oL, spans[k]);
            if (!has[k]) continue;
            any = true;
            const FaceSpan& sp = spans[k];
            // Cells the whole segment crosses in this face (early exit not counted).
            scratch.cellVisits +=
                1u + std::uint32_t(std::abs(cellOf(sp.gx1, res) - cellOf(sp.gx0, res)) +
                                   std::abs(cellOf(sp.gy1, res) - cellOf(sp.gy0, res)) +
                                   std::abs(cellOf(sp.gz1, slices) - cellOf(sp.gz0, slices)));
        }
        if (!any || active == 0) continue;

        int zLo = slices, zHi = -1;
        for (std::uint32_t k = 0; k < p.count; ++k) {
            if (!has[k] || p.occluded[k]) continue;
            zLo = std::min(zLo, cellOf(spans[k].zLo - grow, slices));
            zHi = std::max(zHi, cellOf(spans[k].zHi + grow, slices));
        }
        for (int z = zHi; z >= zLo && active > 0; --z) {
            for (std::uint32_t k = 0; k < p.count && active > 0; ++k) {
                if (!has[k] || p.occluded[k]) continue;
                const FaceSpan& sp = spans[k];
                const float g0 = sp.zLo, g1 = sp.zHi;
                if (g1 + grow < float(z) || g0 - grow > float(z + 1)) continue;
                // The part of the line inside slice z: its ends by interpolation in gz (the
                // line is straight in these coordinates). A neighbouring slice computes the
                // shared end with the same expression, so consecutive parts meet exactly.
                const float za = std::clamp(float(z), g0, g1),
                            zb = std::clamp(float(z + 1), g0, g1);
                float xa = sp.gx0, xb = sp.gx1, ya = sp.gy0, yb = sp.gy1;
                if (sp.gz1 != sp.gz0) {
                    xa = sp.gx0 + (za - sp.gz0) * sp.dxdz;
                    xb = sp.gx0 + (zb - sp.gz0) * sp.dxdz;
                    ya = sp.gy0 + (za - sp.gz0) * sp.dydz;
                    yb = sp.gy0 + (zb - sp.gz0) * sp.dydz;
                }
                walkCells(xb, yb, xa, ya, res, grow, [&](int x, int y) {
                    ++scratch.steps;
                    const std::uint32_t cell =
                        grid.cellIndex(f, std::uint32_t(x), std::uint32_t(y), std::uint32_t(z));
                    if (!grid.cellOccupied(cell)) return true;  // most cells: nothing to remember
                    const std::span<const std::uint32_t> list = grid.cellTriangles(cell);
                    SoftScratch::MailSlot& slot =
                        scratch.cellbox[cell & (SoftScratch::kCellSlots - 1)];
                    if (slot.id != cell || slot.stamp != stamp) {
                        slot = {cell, stamp};
                        for (std::uint32_t id : list) {
                            visit(id);
                            if (active == 0) break;
                        }
                    }
                    return p.occluded[k] == 0;
                });
            }
        }
    }

    const std::span<const std::uint32_t> nearList = grid.nearTriangles();
    if (!nearList.empty()) {
        scratch.cellVisits += p.count;  // the near region counts as one cell
        if (active > 0) scratch.steps += active;
        for (std::uint32_t id : nearList) {
            if (active == 0) return;
            visit(id);
        }
    }
}

}  // namespace gnomon::detail
