#pragma once
// Hybrid mode's stand-in for the eye pass: the engine's depth buffer (and normals) read back
// into the per-tile buffers the shadow pass reads (TileScratch point, normal, pointError, tri),
// and the box of every reconstructed point, which takes the place of the eye grid's receiver
// bounds (grid/receiver_bounds.h) for light culling and the directional grids.

#include <cstdint>
#include <vector>

#include "geometry/depth_unproject.h"
#include "gnomon/hybrid.h"
#include "gnomon/task_scheduler.h"
#include "grid/receiver_bounds.h"
#include "trace/tile_tracer.h"

namespace gnomon::detail {

/// TileScratch::tri of a hybrid surface pixel. The shadow pass treats any id but kNoTriangle
/// as a surface and excludes that id from the pixel's shadow ray; no triangle has this one
/// (frames hold fewer than 2^31 triangles), so nothing is excluded, as if the exclude id were
/// kNoTriangle: the pixel's own triangle is unknown (gnomon/hybrid.h).
inline constexpr std::uint32_t kUnknownTriangle = kNoTriangle - 1;

/// Reads an engine's depth and normal images (PixelView) at image pixel (x, y), row 0 at the top.
class HybridPixels {
public:
    /// Validates the views; returns an error naming the field, or "".
    const char* setup(const HybridInput& input, const EyeView& view);

    /// Decodes pixel (x, y) of the image, row 0 at the top.
    DepthKind sample(std::uint32_t x, std::uint32_t y, DepthPoint& out) const;
    /// The engine's normal at (x, y), unit and turned towards the eye; false when there are no
    /// normals or this one is zero or not finite.
    bool normal(std::uint32_t x, std::uint32_t y, const glm::vec3& point, glm::vec3& n) const;
    bool hasNormals() const { return normals_.data != nullptr; }

private:
    const std::byte* address(const PixelView& v, std::size_t pixelStride, std::uint32_t x,
                             std::uint32_t y) const;

    DepthUnprojector unproject_;
    PixelView depth_, normals_;
    std::size_t depthStride_ = 0, normalStride_ = 0;  // pixel strides, defaults resolved
    glm::vec3 eye_{0.0f};
    std::uint32_t width_ = 0, height_ = 0;
};

/// Per-worker tallies of the hybrid passes.
struct HybridTally {
    Box box;                       ///< of the reconstructed points
    float maxError = 0.0f;         ///< largest sum of a point's error components
    std::uint64_t invalid = 0;     ///< depth values that are neither surface nor background
    std::uint64_t badNormals = 0;  ///< engine normals that were zero or not finite (derived)
    std::uint64_t skipped = 0;     ///< input triangles the grids skip (FrameStats)
};

/// The receiver box of the frame's reconstructed points, grown to hold every shadow ray's
/// offset start; `tallies` (one per worker, reset here) also count the invalid depth values.
Box hybridReceivers(const HybridPixels& pixels, const EyeView& view, TaskScheduler& scheduler,
                    std::vector<HybridTally>& tallies);

/// Fills the tile's point, normal, pointError and tri from the engine's images (kNoTriangle on
/// background and invalid pixels); counts bad normals into `tally`.
void readHybridTile(const HybridPixels& pixels, const EyeView& view, const TileRect& rect,
                    TileScratch& scratch, HybridTally& tally);

}  // namespace gnomon::detail
