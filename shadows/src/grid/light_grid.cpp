#include "grid/light_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include <glm/geometric.hpp>

#include "geometry/alpha_sample.h"
#include "geometry/hit_offset.h"
#include "geometry/min_num.h"
#include "geometry/near_clip.h"
#include "geometry/plane_rounding.h"
#include "geometry/point_triangle_distance.h"
#include "geometry/triangle_setup.h"
#include "grid/spot_cone.h"

namespace gnomon::detail {
namespace {

constexpr std::size_t kSetupGrain = 512;
constexpr float kRelativeNear = 1e-6f;  // as for the eye grid: bounds only
// Projected bounds grow by this relative amount so that rounding in projecting the vertices can
// never leave out a cell whose direction meets the triangle (locate() maps directions with the
// same monotone formula, so containment in the grown bounds implies the cell is listed).
constexpr float kBoundsGrowth = 1e-5f;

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

std::uint32_t cellCoord(float x, float extent, std::uint32_t res) {
    const float c = (x / extent + 1.0f) * 0.5f * float(res);
    if (!(c > 0.0f)) return 0;
    if (c >= float(res)) return res - 1;
    return std::uint32_t(c);
}

}  // namespace

bool LightGrid::build(const TriangleInput& input, const Light& light, std::uint32_t resolution,
                      TaskScheduler& scheduler, std::uint64_t maxReferences) {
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
        setupTriangles(input, cube, scheduler);
        if (binTriangles(maxReferences, scheduler)) break;
        if (resolution_ == 1) return false;
    }

    const std::uint32_t cells = faceCount_ * cellsPerFace();
    cellMin_.resize(cells);
    scheduler.parallelFor(cells, 4096, [&](std::size_t b, std::size_t e, std::uint32_t) {
        const float* dist = minDistance_.data();
        for (std::size_t c = b; c < e; ++c) {
            float m = std::numeric_limits<float>::infinity();
            for (std::uint32_t id : bins_.cell(std::uint32_t(c)))
                m = minNum(m, dist[id]);
            cellMin_[c] = m;
        }
    });
    return true;
}

void LightGrid::setupTriangles(const TriangleInput& input, bool cube, TaskScheduler& scheduler) {
    const std::uint32_t res = resolution_;
    const float extent = extent_;
    // The cell rectangle of one face from the face coordinates of the three vertices; false when
    // the face is not touched. The first test is exactly clipToNear's (a vertex is kept iff
    // depth >= near), so skipping a face all of whose vertices fail it changes nothing.
    auto faceRect = [&](const glm::vec3(&fc)[3], float near, FaceRect& r) {
        if (!(fc[0].z >= near) && !(fc[1].z >= near) && !(fc[2].z >= near)) return false;
        const ClippedPolygon poly = clipToNear(fc, near);
        float minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY;
        for (std::uint32_t k = 0; k < poly.count; ++k) {
            const float x = poly.v[k].x / poly.v[k].z, y = poly.v[k].y / poly.v[k].z;
            minX = minNum(minX, x);
            maxX = maxNum(maxX, x);
            minY = minNum(minY, y);
            maxY = maxNum(maxY, y);
        }
        minX -= kBoundsGrowth * (extent + std::fabs(minX));
        minY -= kBoundsGrowth * (extent + std::fabs(minY));
        maxX += kBoundsGrowth * (extent + std::fabs(maxX));
        maxY += kBoundsGrowth * (extent + std::fabs(maxY));
        if (maxX < -extent || maxY < -extent || minX > extent || minY > extent) return false;
        r.x0 = std::uint16_t(cellCoord(minX, extent, res));
        r.x1 = std::uint16_t(cellCoord(maxX, extent, res));
        r.y0 = std::uint16_t(cellCoord(minY, extent, res));
        r.y1 = std::uint16_t(cellCoord(maxY, extent, res));
        return true;
    };

    scheduler.parallelFor(
        input.count, kSetupGrain, [&](std::size_t b, std::size_t e, std::uint32_t) {
            for (std::size_t i = b; i < e; ++i) {
                refCount_[i] = 0;
                const glm::vec3* v = input.positions + 3 * i;
                if (isUnusableTriangle(v[0], v[1], v[2])) continue;
                const glm::vec3 rel[3] = {v[0] - position_, v[1] - position_, v[2] - position_};
                const EdgeSetup s = edgeSetup(rel[0], rel[1], rel[2]);
                if (!(s.det != 0.0f) || !std::isfinite(s.det)) continue;
                // det > 0: the light sees the back face. Closed meshes keep only those (paper 5.2).
                const bool closed = input.flags && (input.flags[i] & kTriangleClosed) &&
                                    !hasAlpha(input, std::uint32_t(i));
                if (closed && s.det < 0.0f) continue;
                const float sign = s.det > 0.0f ? 1.0f : -1.0f;

                const float scale = maxNum(maxAbs(rel[0]), maxNum(maxAbs(rel[1]), maxAbs(rel[2])));
                const float near = kRelativeNear * scale;
                std::uint32_t refs = 0;
                FaceRect* rects = rects_.data() + i * kMaxFaces;
                auto count = [&](std::uint32_t f, const glm::vec3(&fc)[3]) {
                    FaceRect& r = rects[f];
                    r = {1, 1, 0, 0};
                    if (faceRect(fc, near, r)) refs += (r.x1 - r.x0 + 1u) * (r.y1 - r.y0 + 1u);
                };
                if (cube) {
                    // Face 2k + 1 looks down -axis k: its coordinates are those of face 2k with the
                    // depth negated (toFace); components are selected at compile time (glm's
                    // run-time operator[] is a switch per access).
                    auto axis = [&]<int K>(std::integral_constant<int, K>) {
                        constexpr int A = (K + 1) % 3, C = (K + 2) % 3;
                        glm::vec3 fc[3];
                        for (int j = 0; j < 3; ++j)
                            fc[j] = {rel[j][A], rel[j][C], rel[j][K]};
                        count(2 * K, fc);
                        for (int j = 0; j < 3; ++j)
                            fc[j].z = -fc[j].z;
                        count(2 * K + 1, fc);
                    };
                    axis(std::integral_constant<int, 0>{});
                    axis(std::integral_constant<int, 1>{});
                    axis(std::integral_constant<int, 2>{});
                } else {
                    const glm::vec3 fc[3] = {toFace(faces_[0], false, 0, rel[0]),
                                             toFace(faces_[0], false, 0, rel[1]),
                                             toFace(faces_[0], false, 0, rel[2])};
                    count(0, fc);
                }
                if (refs == 0) continue;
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
                if (!std::isfinite(planeDet)) continue;
                refCount_[i] = refs;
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
    return bins_.build(refCount_, faces * perFace, maxReferences, scheduler,
                       [&](std::size_t i, auto&& sink) {
                           const FaceRect* rects = rects_.data() + i * kMaxFaces;
                           for (std::uint32_t f = 0; f < faces; ++f) {
                               const FaceRect& r = rects[f];
                               if (r.x0 > r.x1) continue;
                               for (std::uint32_t y = r.y0; y <= r.y1; ++y)
                                   sink(f * perFace + y * res + r.x0, r.x1 - r.x0 + 1u);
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
    cell = cellCoord(fc.y / fc.z, extent_, resolution_) * resolution_ +
           cellCoord(fc.x / fc.z, extent_, resolution_);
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
