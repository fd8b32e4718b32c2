#pragma once
// The hard-shadow grid of a directional light (issue 4): the perspective grid of paper 5.2
// with its centre of projection at infinity, i.e. an orthographic grid. Cells tile the plane
// perpendicular to the light over the box of this frame's receivers (grid/receiver_bounds.h),
// so the cells are spent on what the eye sees; a shadow ray is one point of that plane, so it
// lies in exactly one cell. Casters are every triangle whose projection overlaps the grid and
// that reaches upstream of the farthest receiver. Closed meshes insert only the triangles the
// light sees from behind (front-face culling), two-sided meshes both sides. Each cell stores a
// lower bound of the light-space depth (along the light) of its triangles: a point at or above
// it cannot be blocked. Cells list their triangles upstream first when they are large against
// the cells (grid/distance_order.h), so a shadow batch can stop early, as a point light's. A
// triangle's rectangle of 64 cells or more lists, per row, only the cells its projection
// reaches (grid/row_cells.inl).

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "gnomon/light.h"
#include "gnomon/task_scheduler.h"
#include "gnomon/triangle_input.h"
#include "grid/bin_sort.h"
#include "grid/distance_order.h"
#include "grid/receiver_bounds.h"

namespace gnomon::detail {

struct GridKernels;  // grid/grid_kernels.h

/// Setup of an inserted triangle. The ray from P against the light is the point
/// (u.P, v.P) of the light's plane; it crosses the triangle's projection iff the three edge
/// functions e_i = du[i] (pv - bv[i]) - dv[i] (pu - bu[i]) are >= 0. Each edge is evaluated
/// from its lexicographically smaller end with the same delta in both triangles that share
/// it, so a shared edge gives exactly negated values: inclusive tests leave no crack. The
/// crossing is upstream of P (between P and the light) iff normal . (P - v0) > 0, with the
/// normal signed so that normal . direction > 0.
struct SunTriangle {
    float bu[3], bv[3];
    float du[3], dv[3];
    glm::vec3 normal;
    glm::vec3 v0;
    float slack;  ///< rounding bound of normal . (P - v0) but P's share (sun_setup_kernel.inl)
    /// distanceFloor of a lower bound of direction . x over the triangle: the key its cells
    /// list it by, ascending, when the grid is distanceOrdered().
    float listDepth;
};

class DirectionalGrid {
public:
    /// Rebuilds the grid over `receivers` (an empty box gives an empty grid). `resolution` is
    /// the cells per edge, in [1, 4096]; while the references would exceed `maxReferences` it
    /// is halved (resolution() tells what was built). Returns false, leaving a grid that must
    /// not be queried, when even one cell holds too many.
    bool build(const TriangleInput& triangles, const Light& light, const Box& receivers,
               std::uint32_t resolution, TaskScheduler& scheduler,
               std::uint64_t maxReferences = BinSort::kMaxReferences,
               const GridKernels* kernels = nullptr);

    /// Unit travel direction of the light.
    const glm::vec3& direction() const { return w_; }
    std::uint32_t resolution() const { return resolution_; }
    /// The resolution asked for (clamped to [1, 4096]); above resolution() when over budget.
    std::uint32_t requestedResolution() const { return requested_; }
    bool empty() const { return empty_; }

    /// Light-plane coordinates of a world point.
    float projectU(const glm::vec3& p) const;
    float projectV(const glm::vec3& p) const;
    /// The cell (row-major) of light-plane coordinates; points outside the grid (by rounding
    /// only: the grid covers every receiver) go to the border cell.
    std::uint32_t locate(float pu, float pv) const;

    std::span<const std::uint32_t> cellTriangles(std::uint32_t cell) const {
        return bins_.cell(cell);
    }
    float cellMinDepth(std::uint32_t cell) const { return cellMin_[cell]; }

    // The projection and cell data as the SIMD shadow kernel (trace/shadow_sun_kernel.inl)
    // evaluates them: projectU(p) = axisU() . p; locate() maps (x - minU()) * scaleU().
    const glm::vec3& axisU() const { return u_; }
    const glm::vec3& axisV() const { return v_; }
    float minU() const { return minU_; }
    float minV() const { return minV_; }
    float scaleU() const { return scaleU_; }
    float scaleV() const { return scaleV_; }
    const float* cellMinima() const { return cellMin_.data(); }
    /// The depth bound per source triangle (the cell minima's operands); valid only for
    /// triangles listed in some cell.
    const float* triangleMinDepths() const { return minDepth_.data(); }
    /// Whether each cell lists its triangles by ascending listDepth (then id), else by id.
    bool distanceOrdered() const { return order_.ordered(); }
    /// Triangles listed in some cell.
    std::uint64_t insertedTriangles() const { return order_.inserted(); }
    const SunTriangle& triangle(std::uint32_t id) const { return setup_[id]; }

    /// Magnitude of P - receivers' centre for any receiver P: the query side of the tests'
    /// rounding (the testScale of hitOffset).
    float testScale() const { return testScale_; }

    std::uint32_t cellCount() const { return resolution_ * resolution_; }
    std::uint64_t references() const { return bins_.references(); }
    std::size_t memoryBytes() const;

private:
    // Setup, cell rectangles and lists of every triangle at resolution_ (scales set).
    bool setupAndBin(const TriangleInput& triangles, const glm::vec3& centre, float maxU,
                     float maxV, float maxDepth, std::uint64_t maxReferences,
                     TaskScheduler& scheduler, const GridKernels& kernels);

    std::uint32_t resolution_ = 0, requested_ = 0;
    bool empty_ = true;
    glm::vec3 u_{1, 0, 0}, v_{0, 1, 0}, w_{0, 0, 1};
    float minU_ = 0.0f, minV_ = 0.0f, scaleU_ = 1.0f, scaleV_ = 1.0f, testScale_ = 0.0f;
    std::vector<SunTriangle> setup_;
    // Lower bounds of direction . x per inserted triangle, packed: read per reference in cell
    // order for the cell minima, and by the distance order.
    std::vector<float> minDepth_;
    DistanceOrder order_;
    std::vector<std::uint32_t> refCount_;
    std::vector<std::uint32_t> rect_;  // 4 per triangle: x0, y0, x1, y1
    std::vector<float> cellMin_;
    BinSort bins_;
};

}  // namespace gnomon::detail
