#pragma once
// The state a ShadowSystem keeps between frames: grids and per-worker scratch (reused, grown,
// never shrunk) and the previous frame's tone-mapping range (paper 5.1).

#include <cstdint>
#include <string>
#include <vector>

#include "frame/hybrid_frame.h"
#include "frame/light_plan.h"
#include "frame/mesh_gather.h"
#include "frame/soft_frame.h"
#include "gnomon/shadow_system.h"
#include "grid/directional_grid.h"
#include "grid/eye_grid.h"
#include "grid/eye_view.h"
#include "grid/grid_kernels.h"
#include "grid/light_grid.h"
#include "grid/receiver_bounds.h"
#include "shade/tone_map.h"
#include "simd/kernel_isa.h"
#include "trace/tile_tracer.h"

namespace gnomon::detail {

/// Input checks shared by full and hybrid frames; the message names the field.
RenderResult invalid(std::string message);
RenderResult validateSoup(const TriangleInput& triangles);
RenderResult validateLights(std::span<const Light> lights);
RenderResult validateAlpha(const TriangleInput& triangles);

class ShadowSystemImpl {
public:
    explicit ShadowSystemImpl(const Options& options);

    RenderResult renderFrame(const FrameInput& input, TaskScheduler& scheduler,
                             const FrameOutput& output, FrameStats* stats);
    /// Hybrid mode (frame/hybrid_frame.cpp): shares the light plans, grids and scratch, so
    /// lightPlans(), lightGrid() and sunGrid() describe the last frame of either kind.
    RenderResult renderShadowMasks(const HybridInput& input, TaskScheduler& scheduler,
                                   const HybridOutput& output, FrameStats* stats);

    const EyeGrid& eyeGrid() const { return eyeGrid_; }
    /// The plan of every light of the last frame; a traced light's grid is lightGrid(plan.grid)
    /// (point, spot) or sunGrid(plan.grid) (directional).
    std::span<const LightPlan> lightPlans() const { return plans_; }
    const LightGrid& lightGrid(std::size_t i) const { return lightGrids_[i]; }
    const DirectionalGrid& sunGrid(std::size_t i) const { return sunGrids_[i]; }
    const Box& receiverBox() const { return receivers_.box(); }
    const EyeView& eyeView() const { return view_; }
    KernelIsa kernelIsa() const { return isa_; }
    /// The soft lights of the last frame: a plan with `soft` set has grid
    /// softFrame().grid(plan.grid).
    const SoftFrame& softFrame() const { return soft_; }

    void setOptions(const Options& options);

    Options options;
    ToneRange history;  ///< previous frame's range; invalid before the first frame

private:
    std::string pendingNote_;             // clamping note, reported once by the next frame
    KernelIsa isa_ = KernelIsa::kScalar;  // chosen when the options are set
    TileKernels kernels_;                 // isa_'s tile kernels
    GridKernels gridKernels_{};           // and its grid-build kernels
    EyeView view_;
    EyeGrid eyeGrid_;
    MeshGather gather_;
    ReceiverBounds receivers_;
    std::vector<LightPlan> plans_;
    std::vector<LightStats> lightStats_;
    std::vector<std::uint32_t> eyeTileTriangles_;  // FrameStats::eyeTileTriangles
    std::vector<std::uint32_t> tracedLights_;
    std::vector<char> gridBuilt_;  // per light: its grid fit the budget (written by its build)
    // Per light: the resolution its build started at (the requested or the adapted one).
    std::vector<std::uint32_t> plannedResolution_;
    std::vector<std::uint32_t> planOrder_;
    std::vector<LightGrid> lightGrids_;  // grown, never shrunk: kept warm across frames
    std::vector<DirectionalGrid> sunGrids_;
    std::size_t lightGridsUsed_ = 0, sunGridsUsed_ = 0;
    std::vector<TileScratch> scratch_;  // one per worker
    HybridState hybrid_;                // hybrid frames only
    SoftFrame soft_;                    // soft shadows of area lights (ShadowMode::kSoft)

    // Builds, concurrently, the grid of every light plans_ traces that is not soft, with its
    // lightStats_ entry (frame/light_grids.cpp). An error names a light whose grid cannot fit
    // Options::maxGridReferences; an ok result's message notes resolutions reduced to fit.
    // `receiverScale` bounds the coordinates the receivers' points were rounded from
    // (grid/receiver_bounds.h: blockerBounds).
    RenderResult buildLightGrids(const TriangleInput& triangles, std::span<const Light> lights,
                                 const Box& receivers, float receiverScale,
                                 TaskScheduler& scheduler);
    // The light grids' totals into `st`: references, memory, costs and the per-light entries.
    void addLightGridStats(FrameStats& st) const;
};

}  // namespace gnomon::detail
