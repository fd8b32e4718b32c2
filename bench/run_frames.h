#pragma once
// Running a ray-tracing side (GnomonSide, EmbreeSide) for a number of frames.

#include <cstdint>
#include <string>
#include <vector>

#include "phase_times.h"

namespace gnomon::bench {

/// Runs `frames` frames of one ray-tracing side; false with `error` set on the first failure.
template <class SideT>
bool runTraced(SideT& side, Mode mode, std::uint32_t frames, std::vector<PhaseTimes>& out,
               std::string& error) {
    out.clear();
    for (std::uint32_t i = 0; i < frames; ++i) {
        PhaseTimes t;
        if (!side.renderFrame(mode, t, error)) return false;
        out.push_back(t);
    }
    return true;
}

}  // namespace gnomon::bench
