#pragma once
// The eye perspective grid (paper 5.1): screen tiles, no depth splits. Each tile lists every
// triangle whose projection (after near-plane clipping) may cover one of the tile's pixel
// centres: in ascending triangle id, or nearest first where the view's overdraw is deep, so
// that the tile pass can stop at the first triangle behind everything the tile holds
// (trace/eye_tile.cpp). Per listed triangle the build also stores the setup the tile tracer
// needs, three edge functions that are linear in pixel coordinates as in a rasterizer, and a
// lower bound of the depths it computes from them (grid/eye_rect_bounds.h).

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/box.h"
#include "gnomon/task_scheduler.h"
#include "gnomon/triangle_input.h"
#include "grid/bin_sort.h"
#include "grid/distance_order.h"
#include "grid/eye_view.h"

namespace gnomon::detail {

struct GridKernels;  // grid/grid_kernels.h

/// What the setup of a range of triangles counts (GridKernels::eyeSetup).
struct EyeSetupCounts {
    std::uint64_t skipped = 0;     ///< unusable triangles: non-finite or of zero area
    std::uint64_t rectPixels = 0;  ///< the listed triangles' pixel rectangles, summed
    /// The largest camera-relative coordinate of a listed triangle's vertices: the size the
    /// rounding of its hit points and of its clip to the frustum is relative to.
    float listedScale = 0.0f;
};

/// Per-triangle setup for eye rays, camera-relative. For the pixel-centre coordinate (px, py)
/// edge function i is e_i = c0[i] + px * cx[i] + py * cy[i] (i = 3: the plane function); the
/// ray hits the triangle iff e_0..e_2 >= 0 (inclusive, so a shared edge is covered by both
/// neighbours: no cracks) and e_3 > 0, at t = det / e_3 along the unnormalised pixel direction,
/// with barycentrics e_i / e_3 for (v0, v1, v2). Everything is pre-multiplied by the sign of
/// det, so two-sided triangles seen from the back need no second code path.
struct EyeTriangle {
    float c0[4], cx[4], cy[4];
    float det;                    ///< |(v0 - eye) . ((v1 - eye) x (v2 - eye))|, > 0
    glm::vec3 normal;             ///< unit geometric normal, turned towards the eye
    std::int32_t x0, y0, x1, y1;  ///< inclusive pixel rectangle that may be covered
};

/// The tiles a listed triangle's pixel rectangle touches, inclusive, in tile units: what the
/// bin sort reads of it, twice, kept apart from the 80-byte setup (reading the rectangle from
/// the setups cost two passes over 5 MB on the courtyard).
struct TileSpan {
    std::uint32_t x0, y0, x1, y1;
};

class EyeGrid {
public:
    /// Rebuilds the grid for this frame. `tileSize` is the tile edge in pixels (>= 1).
    /// Returns false, leaving a grid that must not be queried, when the references exceed
    /// `maxReferences` (references() then tells how many they were).
    /// `kernels` picks the ISA of the setup step (null: the scalar one).
    bool build(const TriangleInput& triangles, const EyeView& view, std::uint32_t tileSize,
               TaskScheduler& scheduler, std::uint64_t maxReferences = BinSort::kMaxReferences,
               const GridKernels* kernels = nullptr);
    /// build() in its two steps, for a frame that runs other work between them: setup() makes
    /// the per-triangle setups, skippedTriangles() and listedBox() (all a light plan needs);
    /// bin() then makes the tile lists, reading only what setup() wrote, so it may run
    /// concurrently with anything that only reads the setups or the box.
    void setup(const TriangleInput& triangles, const EyeView& view, std::uint32_t tileSize,
               TaskScheduler& scheduler, const GridKernels* kernels = nullptr);
    bool bin(TaskScheduler& scheduler, std::uint64_t maxReferences = BinSort::kMaxReferences);

    std::uint32_t tileSize() const { return tileSize_; }
    std::uint32_t tilesX() const { return tilesX_; }
    std::uint32_t tilesY() const { return tilesY_; }
    std::uint32_t tileCount() const { return tilesX_ * tilesY_; }
    /// Source triangle ids listed in a tile (row-major tile index): ascending, or when
    /// depthOrdered() by ascending distanceKey of their depth bounds (ids ascending within a key).
    std::span<const std::uint32_t> tileTriangles(std::uint32_t tile) const {
        return bins_.cell(tile);
    }
    bool depthOrdered() const { return order_.ordered(); }
    /// At most every depth the eye kernel computes for a listed triangle over its pixel
    /// rectangle (grid/eye_rect_bounds.h).
    float depthBound(std::uint32_t id) const { return depthBound_[id]; }
    /// True when the triangle is listed in at least one tile this frame.
    bool listed(std::uint32_t id) const { return refCount_[id] != 0; }
    /// Setup of a source triangle; valid only for triangles listed in some tile.
    const EyeTriangle& triangle(std::uint32_t id) const { return setup_[id]; }
    /// The setups indexed by source triangle id, for kernels that gather them per pixel.
    const EyeTriangle* triangles() const { return setup_.data(); }
    /// The box around the parts of the listed triangles inside the frustum of pixel centres,
    /// with no rounding margin (grid/receiver_bounds.h adds it); empty when none is listed.
    const Box& listedBox() const { return listedBox_; }
    /// EyeSetupCounts::listedScale over every listed triangle.
    float listedScale() const { return listedScale_; }
    /// Input triangles skipped as non-finite or degenerate this frame.
    std::uint64_t skippedTriangles() const { return skipped_; }
    std::uint64_t references() const { return bins_.references(); }
    std::size_t memoryBytes() const;

private:
    std::uint32_t tileSize_ = 0, tilesX_ = 0, tilesY_ = 0;
    std::vector<EyeTriangle> setup_;       // indexed by source triangle id
    std::vector<std::uint32_t> refCount_;  // per source triangle: tiles it is listed in
    std::vector<TileSpan> tileSpans_;      // per source triangle; valid where listed
    std::vector<float> depthBound_;        // per source triangle; valid where listed
    std::vector<EyeSetupCounts> workerCounts_;
    std::vector<Box> workerBoxes_;
    Box listedBox_;
    float listedScale_ = 0.0f;
    bool deepOverdraw_ = false;  // setup(): the tiles are to be listed nearest first
    DistanceOrder order_;
    BinSort bins_;
    std::uint64_t skipped_ = 0;
};

}  // namespace gnomon::detail
