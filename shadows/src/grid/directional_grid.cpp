#include "grid/directional_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "geometry/alpha_sample.h"
#include "geometry/hit_offset.h"
#include "geometry/plane_rounding.h"
#include "geometry/triangle_setup.h"
#include "grid/grid_kernels.h"
#include "grid/light_face_rect.h"
#include "grid/prefetch_for_write.h"

namespace gnomon::detail {
namespace {

constexpr std::size_t kSetupGrain = 512;
// The per-triangle depth bound is shrunk by this much relative to the coordinates' size: its
// dot products round by a few ulps of that size (the stored value must stay a lower bound).
constexpr float kDepthRounding = 1e-6f;
// A rectangle flagged in its y1 has its rows narrowed to the triangle (grid/row_cells.inl),
// computed by the kernel as the bin sort asks, so only rectangles large enough to pay for the
// two calls per triangle are. gnomon-render 1920x1200, 2 threads, a sun along (0.3, -1, 0.2),
// against whole rectangles: from 64 cells, frame -0.19 ms on the courtyard (references of the
// sun's grid 558k -> 428k) and -1.1 ms on Sponza (1.37M -> 0.93M); from 16 cells, +0.42 and
// -0.87 ms; from 4, +1.3 ms on the courtyard.
constexpr std::uint32_t kNarrowedRows = 0x80000000u;
constexpr std::uint32_t kNarrowedRowsArea = 64;
// The rows' margin in cells, relative to the grid's resolution and the coordinates' reach in
// cells (as for the light grids, grid/face_rows.h): it covers the rounding of the cell mapping
// (x - lo) * scale, of the rows' interpolation and of the shadow kernel's edge functions, each a
// few ulps of those magnitudes.
constexpr float kRowsMargin = 8e-5f;

// The range of three coordinates grown by kBoundsGrowth relative to `extent` and their sizes.
void grownRange(const float (&c)[3], float extent, float& lo, float& hi) {
    const float growth =
        kBoundsGrowth * (extent + std::fabs(c[0]) + std::fabs(c[1]) + std::fabs(c[2]));
    lo = std::fmin(c[0], std::fmin(c[1], c[2])) - growth;
    hi = std::fmax(c[0], std::fmax(c[1], c[2])) + growth;
}

bool lexLess(float au, float av, float bu, float bv) {
    return au != bu ? au < bu : av < bv;
}

std::uint32_t cellCoord(float x, float lo, float scale, std::uint32_t res) {
    const float c = (x - lo) * scale;
    if (!(c > 0.0f)) return 0;
    if (c >= float(res)) return res - 1;
    return std::uint32_t(c);
}

}  // namespace

float DirectionalGrid::projectU(const glm::vec3& p) const {
    return glm::dot(u_, p);
}
float DirectionalGrid::projectV(const glm::vec3& p) const {
    return glm::dot(v_, p);
}

std::uint32_t DirectionalGrid::locate(float pu, float pv) const {
    return cellCoord(pv, minV_, scaleV_, resolution_) * resolution_ +
           cellCoord(pu, minU_, scaleU_, resolution_);
}

bool DirectionalGrid::build(const TriangleInput& input, const Light& light, const Box& receivers,
                            std::uint32_t resolution, TaskScheduler& scheduler,
                            std::uint64_t maxReferences, const GridKernels* kernels) {
    const GridKernels rowKernels = kernels ? *kernels : gridKernelsFor(KernelIsa::kScalar);
    requested_ = std::clamp<std::uint32_t>(resolution, 1, 4096);
    w_ = glm::normalize(light.direction);
    const glm::vec3 helper = std::fabs(w_.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    u_ = glm::normalize(glm::cross(helper, w_));
    v_ = glm::cross(w_, u_);

    // The receivers' extent on the light plane and their farthest depth along the light.
    empty_ = receivers.empty();
    float maxU = -INFINITY, maxV = -INFINITY, maxDepth = -INFINITY;
    minU_ = minV_ = INFINITY;
    glm::vec3 centre(0.0f);
    testScale_ = 0.0f;
    if (!empty_) {
        centre = 0.5f * (receivers.min + receivers.max);
        testScale_ = maxAbs(receivers.max - receivers.min);
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 p((c & 1) ? receivers.max.x : receivers.min.x,
                              (c & 2) ? receivers.max.y : receivers.min.y,
                              (c & 4) ? receivers.max.z : receivers.min.z);
            minU_ = std::fmin(minU_, projectU(p));
            maxU = std::fmax(maxU, projectU(p));
            minV_ = std::fmin(minV_, projectV(p));
            maxV = std::fmax(maxV, projectV(p));
            maxDepth = std::fmax(maxDepth, glm::dot(w_, p));
        }
    }
    // A box of zero width on the plane (a receiver seen edge-on) still needs cells.
    const float tiny = 1e-6f * (1.0f + std::fmax(std::fabs(minU_), std::fabs(minV_)));

    const std::size_t n = input.count;
    setup_.resize(n);
    minDepth_.resize(n);
    refCount_.resize(n);
    rect_.resize(4 * n);
    // Over the budget, the grid is rebuilt at half the resolution (as LightGrid::build).
    for (resolution_ = requested_;; resolution_ /= 2) {
        if (!empty_) {
            scaleU_ = float(resolution_) / std::fmax(maxU - minU_, tiny);
            scaleV_ = float(resolution_) / std::fmax(maxV - minV_, tiny);
        }
        if (setupAndBin(input, centre, maxU, maxV, maxDepth, maxReferences, scheduler, rowKernels))
            break;
        if (resolution_ == 1) return false;
    }

    return true;
}

bool DirectionalGrid::setupAndBin(const TriangleInput& input, const glm::vec3& centre, float maxU,
                                  float maxV, float maxDepth, std::uint64_t maxReferences,
                                  TaskScheduler& scheduler, const GridKernels& kernels) {
    const std::size_t n = input.count;
    const std::uint32_t res = resolution_;
    const float extentU = maxU - minU_, extentV = maxV - minV_;
    scheduler.parallelFor(n, kSetupGrain, [&](std::size_t b, std::size_t e, std::uint32_t) {
        for (std::size_t i = b; i < e; ++i) {
            // The outputs kSetupWriteAhead triangles on (grid/prefetch_for_write.h).
            if (i + kSetupWriteAhead < e) {
                const std::size_t a = i + kSetupWriteAhead;
                prefetchForWrite(setup_.data() + a, sizeof(SunTriangle));
                prefetchForWrite(rect_.data() + 4 * a, 4 * sizeof(std::uint32_t));
                prefetchForWrite(refCount_.data() + a, sizeof(std::uint32_t));
                prefetchForWrite(minDepth_.data() + a, sizeof(float));
            }
            refCount_[i] = 0;
            if (empty_) continue;
            const glm::vec3* v = input.positions + 3 * i;
            if (isUnusableTriangle(v[0], v[1], v[2])) continue;
            const RoundedPlane plane = roundedPlane(v[0], v[1], v[2]);
            const glm::vec3 normal = plane.normal;
            const float nw = glm::dot(normal, w_);
            // nw < 0: the light sees the front face. Closed meshes keep only back faces.
            const bool alpha = hasAlpha(input, std::uint32_t(i));
            const bool closed = input.flags && (input.flags[i] & kTriangleClosed) && !alpha;
            if (!(nw != 0.0f) || !std::isfinite(nw) || (closed && nw < 0.0f)) continue;
            float pu[3], pv[3], depth = INFINITY, scale = 0.0f;
            for (int k = 0; k < 3; ++k) {
                pu[k] = projectU(v[k]);
                pv[k] = projectV(v[k]);
                depth = std::fmin(depth, glm::dot(w_, v[k]));
                scale = std::fmax(scale, maxAbs(v[k]));
            }
            // Entirely downstream of every receiver: it can shadow nothing visible.
            if (depth > maxDepth) continue;
            // Grown as the cube's rectangles are (grid/light_face_rect.h): the kernel's edge
            // tests accept points a few ulps outside the triangle (a long edge's products
            // round away the ulp that separates them from a vertex), and where a cell boundary
            // passes between such a point and the vertex its cell must list the triangle too
            // (tests/shadows/directional_grid_test.cpp, DirectionalGridRounding).
            float loU, hiU, loV, hiV;
            grownRange(pu, extentU, loU, hiU);
            grownRange(pv, extentV, loV, hiV);
            if (hiU < minU_ || hiV < minV_ || loU > maxU || loV > maxV) continue;
            const float area =
                (pu[1] - pu[0]) * (pv[2] - pv[0]) - (pv[1] - pv[0]) * (pu[2] - pu[0]);
            if (!(area != 0.0f)) continue;  // edge-on: only rays in its plane could touch it

            SunTriangle& t = setup_[i];
            for (int k = 0; k < 3; ++k) {
                // Edge k runs from vertex k + 1 to k + 2 (opposite vertex k).
                const int p = (k + 1) % 3, q = (k + 2) % 3;
                const bool pBase = lexLess(pu[p], pv[p], pu[q], pv[q]);
                const int base = pBase ? p : q, tip = pBase ? q : p;
                // Inside is where cross(q - p, x - p) has the sign of the area; measured from
                // the swapped end the cross product changes sign.
                const float orient = ((area > 0.0f) == pBase) ? 1.0f : -1.0f;
                t.bu[k] = pu[base];
                t.bv[k] = pv[base];
                t.du[k] = orient * (pu[tip] - pu[base]);
                t.dv[k] = orient * (pv[tip] - pv[base]);
            }
            t.normal = nw > 0.0f ? normal : -normal;
            t.v0 = v[0];
            // The kernel's up = fl(n . fl(P - v0)) errs by at most gamma(4) sum_i |n_i| |P_i -
            // v0_i| from the exact n . (P - v0), and |P_i - v0_i| <= |P_i - c_i| + |v0_i - c_i|
            // for the receivers' centre c: the first part is the query's share, in the shading
            // point's offset (kQueryRounding x the receivers' extent); the second is this
            // triangle's, taken per component so that it scales with the actual products (an
            // occluder in a plane of constant y adds only its |n_y| |v0_y - c_y|, however wide
            // it is). The float plane through v0 with normal n is within plane.tilt of the
            // exact one on the triangle (geometry/plane_rounding.h), which is where a crossing
            // near P lies; farther upstream the rest scales the crossing's distance and keeps
            // its sign unless the light is within rounding of edge-on. The sum is evaluated in
            // double and rounded up, so slack bounds everything but the query's share.
            double share = 0.0;
            for (int k = 0; k < 3; ++k)
                share +=
                    std::fabs(double(normal[k])) * std::fabs(double(v[0][k]) - double(centre[k]));
            t.slack = floatAtLeast((double(gamma(4)) * share + plane.tilt) * (1.0 + 0x1p-20));
            minDepth_[i] = depth - kDepthRounding * scale;
            t.listDepth = distanceFloor(minDepth_[i]);

            std::uint32_t* r = rect_.data() + 4 * i;
            r[0] = cellCoord(loU, minU_, scaleU_, res);
            r[1] = cellCoord(loV, minV_, scaleV_, res);
            r[2] = cellCoord(hiU, minU_, scaleU_, res);
            r[3] = cellCoord(hiV, minV_, scaleV_, res);
            const std::uint32_t width = r[2] - r[0] + 1, height = r[3] - r[1] + 1;
            refCount_[i] = width * height;
            if (width > 1 && height > 1 && width * height >= kNarrowedRowsArea)
                r[3] |= kNarrowedRows;
        }
    });

    // A flagged rectangle's rows where the triangle reaches, its vertices in cells as locate()
    // maps points; false where they reach beyond 2^24 cells (then the rows are whole).
    auto narrowRows = [&](std::size_t i, const std::uint32_t* r, std::uint32_t y1, auto&& sink) {
        const glm::vec3* v = input.positions + 3 * i;
        RowTriangle t;
        float reachU = 0.0f, reachV = 0.0f;
        for (int k = 0; k < 3; ++k) {
            const float pu = projectU(v[k]), pv = projectV(v[k]);
            t.x[k] = (pu - minU_) * scaleU_;
            t.y[k] = (pv - minV_) * scaleV_;
            reachU = std::max(reachU, std::fabs(pu));
            reachV = std::max(reachV, std::fabs(pv));
        }
        const float reach =
            std::max((reachU + std::fabs(minU_)) * scaleU_, (reachV + std::fabs(minV_)) * scaleV_);
        if (!(reach <= 16777216.0f)) return false;
        t.margin = kRowsMargin * (float(res) + reach);
        sinkNarrowedRows(kernels, t, r[0], r[2], r[1], y1, res, 0, sink);
        return true;
    };
    cellMin_.resize(cellCount());
    order_.build(refCount_, minDepth_.data());
    return bins_.build(
        refCount_, order_.order(), cellCount(), maxReferences, scheduler,
        [&](std::size_t i, auto&& sink) {
            const std::uint32_t* r = rect_.data() + 4 * i;
            const std::uint32_t y1 = r[3] & ~kNarrowedRows;
            if (!(r[3] & kNarrowedRows) || !narrowRows(i, r, y1, sink)) {
                for (std::uint32_t y = r[1]; y <= y1; ++y)
                    sink(y * res + r[0], r[2] - r[0] + 1);
            }
        },
        // Each cell's nearest listed depth, as each band of lists is finished. The depths of
        // inserted triangles are finite (never NaN), so a plain minimum is minNum's.
        [&](const BinSort::BandLists& lists) {
            const bool ordered = order_.ordered();
            for (std::uint32_t c = lists.first; c < lists.end; ++c) {
                const std::span<const std::uint32_t> list = lists.cell(c);
                cellMin_[c] =
                    listMinimum(list.data(), list.data() + list.size(), minDepth_.data(), ordered);
            }
        });
}

std::size_t DirectionalGrid::memoryBytes() const {
    return setup_.capacity() * sizeof(SunTriangle) +
           (refCount_.capacity() + rect_.capacity()) * sizeof(std::uint32_t) +
           (minDepth_.capacity() + cellMin_.capacity()) * sizeof(float) + bins_.memoryBytes() +
           order_.memoryBytes();
}

}  // namespace gnomon::detail
