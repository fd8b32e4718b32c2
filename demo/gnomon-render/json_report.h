#pragma once
// The --json line of CONTRACT.md and the human summary printed without --json.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gnomon/engine/frame_loop.h"

namespace gnomon::demo {

/// Everything a run reports. `frames` holds every frame's timings, first frame included.
struct RunReport {
    std::string scene;
    std::size_t triangles = 0;
    std::uint32_t width = 0, height = 0;
    std::uint32_t threads = 0;
    std::size_t lights = 0;
    std::string shadows;  ///< "off", "hard" or "soft"
    std::vector<engine::FrameTimings> frames;
    std::uint32_t tileSize = 0;
    std::uint32_t lightGridResolution = 0;  ///< cells per edge of a point light's cube face
    std::uint32_t spotGridResolution = 0;
    /// Per light, the last frame's LightStats::resolution: the grid resolution actually used,
    /// below the option's when the grid was halved to fit Options::maxGridReferences; 0 for
    /// lights not traced through a grid of their own (soft, culled, unshadowed).
    std::vector<std::uint32_t> lightResolutions;
    std::size_t warnings = 0;       ///< loader warnings printed on stderr
    std::uint32_t softSamples = 0;  ///< soft-shadow rays per pixel and area light
};

/// Medians, in milliseconds, over the frames after the first (the first builds caches and
/// faults pages in); with a single frame, that frame's values.
struct MedianTimings {
    double updateMs = 0, flattenMs = 0, shadowsMs = 0, outputMs = 0, frameMs = 0;
    double buildMs = 0, eyeMs = 0, shadowMs = 0, shadeMs = 0, moduleMs = 0;
};
MedianTimings medianTimings(const std::vector<engine::FrameTimings>& frames);

/// Median of `values` (mean of the two middle ones for an even count); 0 when empty.
double median(std::vector<double> values);

/// Millions of rays per second for `rays` traced in `ms`; null when no time was measured.
nlohmann::ordered_json mraysPerSecond(std::uint64_t rays, double ms);

/// The JSON object: every key CONTRACT.md requires, then extras.
nlohmann::ordered_json jsonReport(const RunReport& report);

/// A few lines for a human reader.
std::string humanSummary(const RunReport& report);

}  // namespace gnomon::demo
