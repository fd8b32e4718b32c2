#pragma once
// What a run prints at the end: the median per-phase timings, and with --json one JSON object
// on the last line (gnomon-render's keys, frame_ms/fps over the whole frame, plus extras).

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "frame_record.h"

namespace gnomon::walkthrough {

struct RunFacts {
    std::string mode;  ///< "headless" or "window"
    std::string scene;
    std::size_t triangles = 0;
    std::uint32_t threads = 0;
    std::string shadows;  ///< "hard" or "off"
    std::uint32_t tileSize = 0, cubeResolution = 0, spotResolution = 0;
    std::string outDir;  ///< empty: no frames written
    std::size_t framesWritten = 0;
    double writeMs = 0.0;  ///< median per frame: read back + PNG
    std::size_t animatedProps = 0;
    std::size_t animations = 0;     ///< glTF animations the scene plays
    std::size_t skinnedMeshes = 0;  ///< skinned mesh instances deformed each frame
    /// Each light's grid resolution in the last frame, as gnomon-render reports it (0 for a
    /// light without a grid).
    std::vector<std::uint32_t> lightResolutions;
};

nlohmann::ordered_json runJson(const RunFacts& facts, const std::vector<FrameRecord>& frames);
std::string runSummary(const RunFacts& facts, const std::vector<FrameRecord>& frames);

}  // namespace gnomon::walkthrough
