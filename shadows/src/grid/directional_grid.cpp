#include "grid/directional_grid.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "geometry/triangle_setup.h"
#include "grid/grid_kernels.h"

namespace gnomon::detail {
namespace {

constexpr std::size_t kSetupGrain = 512;
// The rows' margin in cells, relative to the grid's resolution and the coordinates' reach in
// cells (as for the light grids, grid/face_rows.h): it covers the rounding of the cell mapping
// (x - lo) * scale, of the rows' interpolation and of the shadow kernel's edge functions, each a
// few ulps of those magnitudes.
constexpr float kRowsMargin = 8e-5f;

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
    const GridKernels gridKernels = kernels ? *kernels : gridKernelsFor(KernelIsa::kScalar);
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
        if (setupAndBin(input, centre, maxU, maxV, maxDepth, maxReferences, scheduler, gridKernels))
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
    SunSetupJob job;
    job.input = &input;
    job.u = u_;
    job.v = v_;
    job.w = w_;
    job.centre = centre;
    job.empty = empty_;
    job.minU = minU_;
    job.minV = minV_;
    job.maxU = maxU;
    job.maxV = maxV;
    job.scaleU = scaleU_;
    job.scaleV = scaleV_;
    job.maxDepth = maxDepth;
    job.resolution = res;
    job.setup = setup_.data();
    job.refCount = refCount_.data();
    job.rect = rect_.data();
    job.minDepth = minDepth_.data();
    scheduler.parallelFor(n, kSetupGrain, [&](std::size_t b, std::size_t e, std::uint32_t) {
        kernels.sunSetup(job, b, e);  // grid/sun_setup_kernel.inl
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
            const std::uint32_t y1 = r[3] & ~kSunNarrowedRows;
            if (!(r[3] & kSunNarrowedRows) || !narrowRows(i, r, y1, sink)) {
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
