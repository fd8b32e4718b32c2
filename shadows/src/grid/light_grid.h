#pragma once
// A hard-shadow perspective grid for one light (paper 5.2): a cube of six faces for an omni
// point light, one face over the cone's square footprint for a spot light, no depth splits, so
// every shadow ray lies in exactly one cell. Closed meshes insert only the triangles whose back
// faces the light (front-face culling); two-sided meshes insert both sides. Each cell stores a
// lower bound of the distance from the light at which a triangle listed in it can block one of
// its rays, and lists its triangles nearest first when they are large against the cells
// (grid/distance_order.h).

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/box.h"
#include "gnomon/light.h"
#include "gnomon/task_scheduler.h"
#include "gnomon/triangle_input.h"
#include "grid/bin_sort.h"
#include "grid/distance_order.h"
#include "grid/face_rows.h"
#include "grid/light_face_rect.h"
#include "grid/spot_cone.h"

namespace gnomon::detail {

struct GridKernels;  // grid/grid_kernels.h

/// No triangle (LightGrid::cellNearestTriangle).
inline constexpr std::uint32_t kNoNearestTriangle = ~0u;

/// A face's frame: face coordinates of a light-relative vector q are (u.q, v.q, w.q); the face
/// covers directions with |u.q / w.q| <= extent and |v.q / w.q| <= extent.
struct LightFace {
    glm::vec3 u, v, w;
};

/// Light-relative setup of an inserted triangle: for a ray q (from the light to the shading
/// point, unnormalised) edge i gives q . edge[i]; the ray's line hits the triangle iff all three
/// are >= 0 and q . normal > 0, at t = det / (q . normal). The edges are pre-multiplied by the
/// sign of det (geometry/triangle_setup.h explains the separate plane), the plane by its own
/// (geometry/plane_rounding.h: the normal is rounded once from double).
struct LightTriangle {
    glm::vec3 edge[3];
    glm::vec3 normal;
    /// |a . normal| with a relative to the light, plus a bound on the rounding of the plane
    /// from the actual operands (grid/light_setup_kernel.inl): a crossing within it of the
    /// shading point is ignored.
    ///
    /// The plane of the "t < 1" test is oriented on its own (the edges keep the sign of the
    /// float det). The kernel calls a ray q blocked when fl(q . n) > det. With A = v0 - light
    /// and N the exact normal, the exact test is q . N > A . N, and
    ///   q . n - A . n = (q - A) . N + (q - A) . (n - N).
    /// Near the plane (the only place rounding can decide) the crossing x = t q lies on the
    /// triangle, where |(x - A) . (n - N)| <= plane.tilt (geometry/plane_rounding.h); farther
    /// along the ray the rest is a relative change of (q - x) . N, which keeps its sign (an end
    /// tie otherwise). A and the dot product with the float n are evaluated in double: det is
    /// within kDoubleRounding x magnitude of A . n, and the sums and the rounding to float are
    /// rounded upwards. So det >= |A . n| + |(x - A) . (n - N)|: a ray the exact plane test
    /// calls lit by more than the shading point's own rounding (fl(q . n) against q . n, covered
    /// by its offset: geometry/hit_offset.h) is lit, and one beyond the plane by more than
    /// (det - |A . N|) / |N| plus that rounding is blocked. Every term scales with the operands'
    /// actual products, so a plane passing near the light does not widen the band with the
    /// occluder's size (it did, by kTestRounding x the largest coordinate: docs/robustness.md).
    float det;
    /// distanceFloor of the lower bound of the distance from the light to the triangle: the
    /// key its cells list it by, ascending, when the grid is distanceOrdered().
    float listDistance;
};

class LightGrid {
public:
    static constexpr std::uint32_t kMaxFaces = 6;

    /// Rebuilds the grid. `resolution` is the cells per face edge, in [1, 4096]; while the
    /// references would exceed `maxReferences` it is halved (resolution() tells what was
    /// built). Returns false, leaving a grid that must not be queried, when even one cell per
    /// face holds too many. `kernels` picks the ISA of the setup step (null: the scalar one).
    /// With `adapt`, the grid is built at the resolution its last build's triangles suggest,
    /// from half of `resolution` to twice it (plannedResolution()). With `blockers` (the
    /// frame's blockerBounds, grid/receiver_bounds.h), triangles whose box misses it are left
    /// out: no ray the grid is asked about can meet them.
    bool build(const TriangleInput& triangles, const Light& light, std::uint32_t resolution,
               TaskScheduler& scheduler, std::uint64_t maxReferences = BinSort::kMaxReferences,
               const GridKernels* kernels = nullptr, bool adapt = false,
               const Box* blockers = nullptr);

    std::uint32_t faceCount() const { return faceCount_; }
    std::uint32_t resolution() const { return resolution_; }
    /// The resolution asked for (clamped to [1, 4096]).
    std::uint32_t requestedResolution() const { return requested_; }
    /// The resolution the build started at: the requested one, or the adapted one; above
    /// resolution() when the references were over budget.
    std::uint32_t plannedResolution() const { return planned_; }
    const glm::vec3& position() const { return position_; }
    const LightFace& face(std::uint32_t f) const { return faces_[f]; }
    float extent() const { return extent_; }

    /// The face and cell (row-major within the face) of the ray from the light along q. Returns
    /// false when q is zero or, for a spot light, outside the cone. A direction on an edge or
    /// corner of the cube belongs to exactly one face: ties go to x, then y, then z.
    bool locate(const glm::vec3& q, std::uint32_t& face, std::uint32_t& cell) const;
    /// World-space direction through continuous cell coordinates (fx, fy) in [0, resolution] of
    /// a face (inverse of locate, for tests and debug views).
    glm::vec3 cellDirection(std::uint32_t face, float fx, float fy) const;

    std::span<const std::uint32_t> cellTriangles(std::uint32_t face, std::uint32_t cell) const {
        return bins_.cell(face * cellsPerFace() + cell);
    }
    /// At most |q| for every ray q of the cell that a triangle listed in it blocks.
    float cellMinDistance(std::uint32_t face, std::uint32_t cell) const {
        return cellMin_[face * cellsPerFace() + cell];
    }
    /// The triangle whose bound cellMinDistance is (kNoNearestTriangle when the grid keeps
    /// none), and the same bound over the cell's other triangles: a ray from a point of the
    /// nearest one is not tested against it, so that bound decides whether it is lit early.
    std::uint32_t cellNearestTriangle(std::uint32_t face, std::uint32_t cell) const {
        return keepsNearest_ ? cellNearest_[face * cellsPerFace() + cell] : kNoNearestTriangle;
    }
    /// Whether the cells keep their nearest triangles (LightGrid::boundCells says when).
    bool keepsNearest() const { return keepsNearest_; }
    float cellOtherMinDistance(std::uint32_t face, std::uint32_t cell) const {
        return cellNearestTriangle(face, cell) == kNoNearestTriangle
                   ? cellMinDistance(face, cell)
                   : cellOtherMin_[face * cellsPerFace() + cell];
    }
    /// Setup of a source triangle; valid only for triangles listed in some cell.
    const LightTriangle& triangle(std::uint32_t id) const { return setup_[id]; }

    // The same data by global cell index (face * cellsPerFace() + cell), for the SIMD shadow
    // kernel (trace/shadow_local_kernel.inl), which gathers the minima per lane.
    std::span<const std::uint32_t> cellTrianglesAt(std::uint32_t globalCell) const {
        return bins_.cell(globalCell);
    }
    const float* cellMinima() const { return cellMin_.data(); }
    /// The lower bound of the distance from the light per source triangle (the cell minima's
    /// operands); valid only for triangles listed in some cell.
    const float* triangleMinDistances() const { return minDistance_.data(); }
    /// Only when keepsNearest(); a cell's other bound only where it keeps a nearest.
    const std::uint32_t* cellNearestTriangles() const { return cellNearest_.data(); }
    const float* cellOtherMinima() const { return cellOtherMin_.data(); }
    /// Whether each cell lists its triangles by ascending listDistance (then id), else by id
    /// (grid/distance_order.h says when).
    bool distanceOrdered() const { return order_.ordered(); }
    const SpotCone& cone() const { return cone_; }  ///< spot lights only

    std::uint32_t cellsPerFace() const { return resolution_ * resolution_; }
    std::uint64_t references() const { return bins_.references(); }
    /// Triangles listed in some cell: the casters that can block a ray the grid is asked about.
    std::uint64_t insertedTriangles() const { return order_.inserted(); }
    std::size_t memoryBytes() const;

private:
    // Setup, face rectangles and reference counts of every triangle at resolution_.
    void setupTriangles(const TriangleInput& triangles, bool cube, const Box* blockers,
                        TaskScheduler& scheduler, const GridKernels& kernels);
    bool binTriangles(std::uint64_t maxReferences, TaskScheduler& scheduler,
                      const GridKernels& kernels);
    // The distance bounds of a band's finished lists.
    void boundCells(const BinSort::BandLists& lists, const GridKernels& kernels);

    // The resolution to build at, given the asked one, the budget and the last build (see the
    // .cpp).
    std::uint32_t chooseResolution(std::uint32_t requested, std::uint64_t maxReferences) const;
    // The finest an adapted grid is built at: twice the asked resolution, less where its
    // references would outgrow the budget's kFinerBudgetShare.
    std::uint32_t finestResolution(std::uint32_t requested, std::uint64_t maxReferences) const;
    // Capacity for a build at `finest` cells per face edge, estimated from the last build.
    void reserveFor(std::uint32_t finest, std::size_t triangleCount);

    std::uint32_t faceCount_ = 0, resolution_ = 0, requested_ = 0, planned_ = 0;
    // The last build's resolution and rectangle cells per inserted triangle (0: none yet).
    std::uint32_t lastResolution_ = 0;
    double lastCellsPerTriangle_ = 0.0;
    float extent_ = 1.0f;  // tan of the half-angle a face covers
    SpotCone cone_;        // spot lights only
    glm::vec3 position_{0.0f};
    LightFace faces_[kMaxFaces]{};
    std::vector<LightTriangle> setup_;  // indexed by source triangle id
    std::vector<FaceRect> rects_;       // kMaxFaces per source triangle
    std::vector<FaceRows> faceRows_;    // per source triangle: its one narrowed face
    // Per source triangle, the faces whose rectangle is not empty (bit f for face f): the bin
    // sort reads only those of the six rectangles (binTriangles says why).
    std::vector<std::uint8_t> faceMask_;
    std::vector<std::uint32_t> refCount_;
    // Lower bounds of the distance from the light, per triangle: the per-cell minimum reads
    // them once per reference, in cell order, where the 56-byte setups missed the cache.
    std::vector<float> minDistance_;
    DistanceOrder order_;
    // Per cell: the least distance bound of its triangles, the triangle it is of, and the
    // least of the others' (boundCells explains them).
    std::vector<float> cellMin_, cellOtherMin_;
    std::vector<std::uint32_t> cellNearest_;
    std::vector<float> cellEdges_;  // boundCells: res + 1 low cell edges, then res + 1 high ones
    bool mostlyTwoSided_ = false;   // build(): under half the input triangles are closed
    bool keepsNearest_ = false;
    BinSort bins_;
};

}  // namespace gnomon::detail
