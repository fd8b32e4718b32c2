#include "grid/light_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "geometry/hit_offset.h"
#include "geometry/min_num.h"
#include "geometry/plane_rounding.h"
#include "geometry/point_triangle_distance.h"
#include "geometry/triangle_setup.h"
#include "grid/grid_kernels.h"
#include "grid/spot_cone.h"

namespace gnomon::detail {
namespace {

constexpr std::size_t kSetupGrain = 512;
// Face coordinates (u, v, depth) of a light-relative vector. For the cube the components are
// selected, not computed, so a direction on a face edge has |u| == depth exactly.
glm::vec3 toFace(const LightFace& f, bool cube, std::uint32_t faceIndex, const glm::vec3& q) {
    if (cube) {
        const std::uint32_t k = faceIndex / 2;
        const float d = (faceIndex & 1) ? -q[k] : q[k];
        return {q[(k + 1) % 3], q[(k + 2) % 3], d};
    }
    return {glm::dot(f.u, q), glm::dot(f.v, q), glm::dot(f.w, q)};
}

}  // namespace

bool LightGrid::build(const TriangleInput& input, const Light& light, std::uint32_t resolution,
                      TaskScheduler& scheduler, std::uint64_t maxReferences,
                      const GridKernels* kernels) {
    const GridKernels setupKernels = kernels ? *kernels : gridKernelsFor(KernelIsa::kScalar);
    requested_ = std::clamp<std::uint32_t>(resolution, 1, 4096);
    position_ = light.position;
    const bool cube = light.type == LightType::kPoint;
    if (cube) {
        faceCount_ = 6;
        extent_ = 1.0f;
        for (std::uint32_t f = 0; f < 6; ++f) {
            const std::uint32_t k = f / 2;
            glm::vec3 w(0.0f), u(0.0f), v(0.0f);
            w[k] = (f & 1) ? -1.0f : 1.0f;
            u[(k + 1) % 3] = 1.0f;
            v[(k + 2) % 3] = 1.0f;
            faces_[f] = {u, v, w};
        }
    } else {
        faceCount_ = 1;
        cone_ = spotCone(light);
        extent_ = cone_.tanHalfAngle;
        const glm::vec3 w = cone_.axis;
        const glm::vec3 helper = std::fabs(w.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
        const glm::vec3 u = glm::normalize(glm::cross(helper, w));
        faces_[0] = {u, glm::cross(w, u), w};
    }

    const std::size_t n = input.count;
    setup_.resize(n);
    minDistance_.resize(n);
    rects_.resize(n * kMaxFaces);
    refCount_.resize(n);
    // Over the budget, the grid is rebuilt at half the resolution: references of triangles
    // larger than a cell fall with the square of it, and a coarser grid is still exact.
    for (resolution_ = requested_;; resolution_ /= 2) {
        setupTriangles(input, cube, scheduler, setupKernels);
        if (binTriangles(maxReferences, scheduler)) break;
        if (resolution_ == 1) return false;
    }

    return true;
}

void LightGrid::setupTriangles(const TriangleInput& input, bool cube, TaskScheduler& scheduler,
                               const GridKernels& kernels) {
    LightRectJob job;
    job.input = &input;
    job.light = position_;
    job.cube = cube;
    job.face = faces_[0];
    job.extent = extent_;
    job.resolution = resolution_;
    job.rects = rects_.data();
    job.refCount = refCount_.data();
    scheduler.parallelFor(
        input.count, kSetupGrain, [&](std::size_t b, std::size_t e, std::uint32_t) {
            // Which triangles are kept and their cell rectangles: the SIMD step
            // (grid/light_rect_kernel.inl). Then the setup of the kept ones, which the any-hit
            // test reads.
            kernels.lightRects(job, b, e);
            for (std::size_t i = b; i < e; ++i) {
                if (refCount_[i] == 0) continue;
                const glm::vec3* v = input.positions + 3 * i;
                const glm::vec3 rel[3] = {v[0] - position_, v[1] - position_, v[2] - position_};
                const EdgeSetup s = edgeSetup(rel[0], rel[1], rel[2]);
                const float sign = s.det > 0.0f ? 1.0f : -1.0f;
                const float scale = maxNum(maxAbs(rel[0]), maxNum(maxAbs(rel[1]), maxAbs(rel[2])));
                // The plane of the "t < 1" test, oriented on its own (the edges keep the sign
                // of s.det, as they always did). The kernel calls a ray q blocked when
                // fl(q . n) > t.det. With A = v0 - light and N the exact normal, the exact test
                // is q . N > A . N, and
                //   q . n - A . n = (q - A) . N + (q - A) . (n - N).
                // Near the plane (the only place rounding can decide) the crossing x = t q lies
                // on the triangle, where |(x - A) . (n - N)| <= plane.tilt
                // (geometry/plane_rounding.h); farther along the ray the rest is a relative
                // change of (q - x) . N, which keeps its sign (an end tie otherwise). A and the
                // dot product with the float n are evaluated in double: det is within
                // kDoubleRounding x magnitude of A . n, and the sums and the rounding to float
                // are rounded upwards. So t.det >= |A . n| + |(x - A) . (n - N)|: a ray the
                // exact plane test calls lit by more than the shading point's own rounding
                // (fl(q . n) against q . n, covered by its offset: geometry/hit_offset.h) is
                // lit, and one beyond the plane by more than (t.det - |A . N|) / |N| plus that
                // rounding is blocked. Every term scales with the operands' actual products, so
                // a plane passing near the light no longer widens the band with the occluder's
                // size (it did, by kTestRounding x the largest coordinate: docs/robustness.md).
                const RoundedPlane plane = roundedPlane(v[0], v[1], v[2]);
                const glm::dvec3 a = glm::dvec3(v[0]) - glm::dvec3(position_);
                const glm::dvec3 n(plane.normal);
                const double det = (a.x * n.x + a.y * n.y) + a.z * n.z;
                const double magnitude =
                    (std::fabs(a.x * n.x) + std::fabs(a.y * n.y)) + std::fabs(a.z * n.z);
                const float planeDet =
                    floatAtLeast((std::fabs(det) + kDoubleRounding * magnitude + plane.tilt) *
                                 (1.0 + kDoubleRounding));
                if (!std::isfinite(planeDet)) {  // a plane beyond float: the triangle is left out
                    refCount_[i] = 0;
                    continue;
                }
                LightTriangle& t = setup_[i];
                for (int k = 0; k < 3; ++k)
                    t.edge[k] = sign * s.n[k];
                t.normal = det < 0.0 ? -plane.normal : plane.normal;
                t.det = planeDet;
                // Shrunk by a bound on its own rounding (relative to the coordinates' size, since
                // the closest point is computed from them), so the stored value stays a lower
                // bound.
                const float d = originTriangleDistance(rel[0], rel[1], rel[2]);
                t.minDistance = std::fmax(0.0f, d - 1e-5f * (d + scale));
                minDistance_[i] = t.minDistance;
            }
        });
}

bool LightGrid::binTriangles(std::uint64_t maxReferences, TaskScheduler& scheduler) {
    const std::uint32_t res = resolution_, perFace = cellsPerFace(), faces = faceCount_;
    cellMin_.resize(std::size_t(faces) * perFace);
    const float* dist = minDistance_.data();
    return bins_.build(
        refCount_, faces * perFace, maxReferences, scheduler,
        [&](std::size_t i, auto&& sink) {
            const FaceRect* rects = rects_.data() + i * kMaxFaces;
            for (std::uint32_t f = 0; f < faces; ++f) {
                const FaceRect& r = rects[f];
                if (r.x0 > r.x1) continue;
                for (std::uint32_t y = r.y0; y <= r.y1; ++y)
                    sink(f * perFace + y * res + r.x0, r.x1 - r.x0 + 1u);
            }
        },
        // The per-cell lower bound of paper 5.2, as each band of lists is finished.
        // The distances are never NaN (setupTriangles: fmax with 0), so a plain minimum is
        // minNum's, and a list is walked between its two offsets without building a span.
        [&](const BinSort::BandLists& lists) {
            const std::uint32_t* items = lists.items;
            std::uint32_t at = lists.start[lists.first];
            for (std::uint32_t c = lists.first; c < lists.end; ++c) {
                const std::uint32_t end = c + 1 < lists.end ? lists.start[c + 1] : lists.stop;
                float m = std::numeric_limits<float>::infinity();
                for (; at < end; ++at) {
                    const float d = dist[items[at]];
                    m = d < m ? d : m;
                }
                cellMin_[c] = m;
            }
        });
}

bool LightGrid::locate(const glm::vec3& q, std::uint32_t& face, std::uint32_t& cell) const {
    glm::vec3 fc;
    if (faceCount_ == 6) {
        const float ax = std::fabs(q.x), ay = std::fabs(q.y), az = std::fabs(q.z);
        const std::uint32_t k = (ax >= ay && ax >= az) ? 0 : (ay >= az ? 1 : 2);
        if (!(q[k] != 0.0f)) return false;
        face = 2 * k + (q[k] < 0.0f ? 1 : 0);
        fc = toFace(faces_[face], true, face, q);
    } else {
        face = 0;
        if (!cone_.contains(q)) return false;
        fc = toFace(faces_[0], false, 0, q);
    }
    cell = lightCellCoord(fc.y / fc.z, extent_, resolution_) * resolution_ +
           lightCellCoord(fc.x / fc.z, extent_, resolution_);
    return true;
}

glm::vec3 LightGrid::cellDirection(std::uint32_t face, float fx, float fy) const {
    const LightFace& f = faces_[face];
    const float x = (fx / float(resolution_) * 2.0f - 1.0f) * extent_;
    const float y = (fy / float(resolution_) * 2.0f - 1.0f) * extent_;
    return f.w + x * f.u + y * f.v;
}

std::size_t LightGrid::memoryBytes() const {
    return setup_.capacity() * sizeof(LightTriangle) + rects_.capacity() * sizeof(FaceRect) +
           refCount_.capacity() * sizeof(std::uint32_t) +
           (minDistance_.capacity() + cellMin_.capacity()) * sizeof(float) + bins_.memoryBytes();
}

}  // namespace gnomon::detail
