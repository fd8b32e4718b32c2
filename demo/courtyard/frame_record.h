#pragma once
// What one walkthrough frame measured, and the recent history the panel graphs.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "gnomon/engine/frame_loop.h"

namespace gnomon::walkthrough {

struct FrameRecord {
    engine::FrameTimings trace;  ///< animate, update, skin, flatten, the module (FrameLoop)
    double uploadMs = 0.0;       ///< image into the presenter's texture
    double uiMs = 0.0;           ///< building the panel and drawing image + UI
    double presentMs = 0.0;      ///< swap (window) / nothing (headless)
    double frameMs = 0.0;        ///< the whole frame, input to present
    std::uint32_t width = 0, height = 0;
    std::size_t lights = 0;
};

/// Per-phase values of a set of frames (means for the panel, medians for reports).
struct PhaseSummary {
    double animateMs = 0, updateMs = 0, skinMs = 0;  ///< glTF animations, props, skinning
    double flattenMs = 0, buildMs = 0, eyeMs = 0, shadowMs = 0, shadeMs = 0;
    double uploadMs = 0, uiMs = 0, presentMs = 0, frameMs = 0;
    double eyeMraysPerS = 0, shadowMraysPerS = 0;  ///< as gnomon-render's --json defines them
    double buildShare() const { return frameMs > 0 ? buildMs / frameMs : 0.0; }
    double fps() const { return frameMs > 0 ? 1000.0 / frameMs : 0.0; }
};

/// The last kCapacity frames, oldest first in frameTimes().
class FrameHistory {
public:
    static constexpr std::size_t kCapacity = 240;

    void push(const FrameRecord& record);
    bool empty() const { return count_ == 0; }
    const FrameRecord& last() const;
    /// Mean over the most recent `frames` frames (fewer if fewer are held).
    PhaseSummary recentMean(std::size_t frames) const;
    /// Frame times in ms, oldest first, for a graph.
    const std::vector<float>& frameTimes() const;

private:
    std::vector<FrameRecord> ring_;
    std::size_t next_ = 0, count_ = 0;
    mutable std::vector<float> times_;
};

/// Medians of every field over `frames`, skipping the first when there are several (it faults
/// pages in and builds caches), like gnomon-render's report.
PhaseSummary medianSummary(const std::vector<FrameRecord>& frames);

}  // namespace gnomon::walkthrough
