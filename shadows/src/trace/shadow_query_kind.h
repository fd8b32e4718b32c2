#pragma once
// The debug outputs FrameOutput::shadowQueryKinds and FrameOutput::lightCellRefs, written by
// the shadow pixel loops (trace/shadow_tile.cpp, trace/soft_tile.cpp) and the SIMD shadow
// kernels (trace/shadow_*_kernel.inl) through one recorder per tile and light. The kernels call
// it lane by lane only when active(); a null output pointer writes nothing.

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "gnomon/frame_output.h"
#include "trace/tile_tracer.h"

namespace gnomon::detail {

/// 65535 for counts that do not fit 16 bits (lightCellRefs saturates).
inline std::uint16_t saturate16(std::size_t n) {
    return std::uint16_t(std::min<std::size_t>(n, 0xffffu));
}

class QueryRecorder {
public:
    QueryRecorder(const TileFrame& frame, const TileRect& rect, std::uint32_t stride,
                  std::size_t light)
        : stride_(stride), x0_(rect.x0), y0_(rect.y0), width_(frame.view->width) {
        const std::size_t plane = std::size_t(frame.view->width) * frame.view->height;
        if (frame.output->shadowQueryKinds) kinds_ = frame.output->shadowQueryKinds + light * plane;
        if (frame.output->lightCellRefs) refs_ = frame.output->lightCellRefs + light * plane;
    }

    /// False when neither output was asked for: the kernels then skip their per-lane calls.
    bool active() const { return kinds_ || refs_; }

    /// Pixel p (tile-local, rows `stride` long) was decided as `kind`; its cell, if any, was not
    /// looked up (lightCellRefs 0).
    void kind(std::uint32_t p, ShadowQueryKind kind) const {
        if (kinds_) kinds_[index(p)] = std::uint8_t(kind);
        if (refs_) refs_[index(p)] = 0;
    }
    /// A local light's facing / range / cone test decided p: faces away, else outside.
    void decided(std::uint32_t p, bool facesAway) const {
        kind(p, facesAway ? ShadowQueryKind::kFacesAway : ShadowQueryKind::kOutside);
    }
    /// p's shadow ray fell into a cell listing `cellTriangles` triangles and was answered as
    /// `kind` (kEarlyLit, kTracedLit or kTracedShadowed).
    void cell(std::uint32_t p, ShadowQueryKind kind, std::size_t cellTriangles) const {
        if (kinds_) kinds_[index(p)] = std::uint8_t(kind);
        if (refs_) refs_[index(p)] = saturate16(cellTriangles);
    }
    void traced(std::uint32_t p, bool occluded, std::size_t cellTriangles) const {
        cell(p, occluded ? ShadowQueryKind::kTracedShadowed : ShadowQueryKind::kTracedLit,
             cellTriangles);
    }

private:
    std::size_t index(std::uint32_t p) const {
        return std::size_t(y0_ + p / stride_) * width_ + x0_ + p % stride_;
    }

    std::uint8_t* kinds_ = nullptr;
    std::uint16_t* refs_ = nullptr;
    std::uint32_t stride_, x0_, y0_, width_;
};

}  // namespace gnomon::detail
