#pragma once
// The soft-shadow part of a frame (ShadowMode::kSoft, paper 5.3): which lights are soft, their
// 3D perspective grids, the inputs every tile reads, and the optional passes after the tile
// pass (temporal accumulation, edge-aware denoise, then eye rays again and shading with the
// treated visibility). The frame's orchestration calls it in this order:
//   plan -> (hard grids) -> build -> tile pass (capture after each tile's shadows when
//   postProcessing()) -> finish -> addStats.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "frame/light_plan.h"
#include "gnomon/frame_output.h"
#include "gnomon/light.h"
#include "gnomon/options.h"
#include "gnomon/task_scheduler.h"
#include "gnomon/triangle_input.h"
#include "grid/eye_view.h"
#include "grid/receiver_bounds.h"
#include "grid/regular_grid_count.h"
#include "grid/soft_grid.h"
#include "trace/soft_tile.h"
#include "trace/tile_tracer.h"

namespace gnomon::detail {

class SoftFrame {
public:
    /// Marks the traced area lights of non-zero size soft when options.shadows is kSoft
    /// (LightPlan::soft, LightPlan::grid = their index here); the hard grids skip them.
    void plan(std::span<const Light> lights, std::span<LightPlan> plans, const Options& options);

    /// Builds the grid of every soft light and readies this frame's tile inputs (the scramble
    /// seed, the temporal state). `lightStats` (one per light, or empty) gets the soft lights'
    /// grid figures. Returns an error naming the light when a grid is over
    /// Options::maxGridReferences (empty on success).
    std::string build(const TriangleInput& triangles, std::span<const Light> lights,
                      std::span<const LightPlan> plans, const Box& receivers,
                      const Options& options, const EyeView& view, TaskScheduler& scheduler,
                      std::span<LightStats> lightStats);

    /// Null when the frame has no soft light.
    const SoftTileInputs* tileInputs() const { return used_ > 0 ? &inputs_ : nullptr; }
    /// True when the denoise or temporal pass runs: the tile pass then captures each tile's
    /// shadows instead of shading it, and finish() shades.
    bool postProcessing() const { return post_; }

    /// Post-processing only: keeps the tile's shadow values (every light) and the denoise guides.
    void capture(const TileFrame& frame, const TileRect& rect, const TileScratch& scratch);
    /// Post-processing only: accumulates and filters each soft light's visibility, writes the
    /// masks, then traces every tile's eye rays again and shades it with the kept values.
    void finish(const TileFrame& frame, TaskScheduler& scheduler, std::span<TileScratch> scratch,
                std::uint32_t tileCount);

    /// Adds the soft counters of the workers and the grids' figures.
    void addStats(std::span<const TileScratch> scratch, FrameStats& stats) const;
    std::size_t memoryBytes() const;

    std::size_t gridCount() const { return used_; }
    const SoftGrid& grid(std::size_t i) const { return grids_[i]; }

private:
    std::vector<SoftGrid> grids_;  // grown, never shrunk
    std::vector<RegularGridCount> regular_, regularFace_;
    std::vector<SoftLightInputs> slots_;
    std::vector<std::uint32_t> slotLight_;  // light index of each soft grid
    SoftTileInputs inputs_;
    std::size_t used_ = 0;
    bool post_ = false, denoise_ = false, temporal_ = false;

    // Post-processing buffers, width * height per soft light (raw, history, filtered) or per
    // light (lit), grown only.
    std::uint32_t width_ = 0, height_ = 0;
    std::vector<float> raw_, penumbra_, history_, filtered_, tmp_, sigma_;
    std::vector<std::uint8_t> lit_;
    std::vector<glm::vec3> guidePoint_, guideNormal_;
    glm::vec3 eye_{0.0f};
    float pixelSize_ = 1.0f;
    std::uint64_t signature_ = 0;
    std::uint32_t accumulated_ = 0;  // frames in the running mean, this one included
    double filterMs_ = 0.0;
};

}  // namespace gnomon::detail
