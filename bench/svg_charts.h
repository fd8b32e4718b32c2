#pragma once
// Hand-written SVG charts of a run (no plotting dependency): the thread-scaling curves, the
// per-phase frame breakdown (stacked bars, Gnomon beside Embree and llvmpipe) and the bunny's
// triangle scaling. Each chart is small multiples, one panel per scene with its own axis, since
// the scenes' frame times span two orders of magnitude.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_run.h"

namespace gnomon::bench {

/// Frames per second against thread count, one line per side; solid eye + hard, dashed eye only.
std::string threadScalingSvg(const BenchResults& results);

/// Stacked build / eye / shadow / shade milliseconds of one mode's frame at `threads`.
std::string phaseBreakdownSvg(const BenchResults& results, std::uint32_t threads, Mode mode);

/// Eye + hard frame milliseconds against triangle count on the bunny series (log-log), or empty
/// when the run has fewer than two bunny scenes.
std::string triangleScalingSvg(const BenchResults& results, std::uint32_t threads);

/// Writes every chart of the run into `dir`; the names written go to `written`. Empty on
/// success, else one line naming the file that failed.
std::string writeCharts(const BenchResults& results, const std::filesystem::path& dir,
                        std::vector<std::string>& written);

}  // namespace gnomon::bench
