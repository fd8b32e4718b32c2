#pragma once
// gnomon-bench's command line.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace gnomon::bench {

struct BenchOptions {
    bool quick = false;
    std::vector<std::string> scenes;     ///< scene keys, report order
    std::vector<std::uint32_t> threads;  ///< thread counts, as given
    std::uint32_t rounds = 5;            ///< interleaved rounds per scene and thread count
    std::uint32_t frames = 3;            ///< frames per side, mode and round
    std::uint32_t warmupFrames = 2;      ///< untimed frames per side and mode first
    std::uint32_t width = 1920, height = 1200;
    std::uint32_t shadowMapSize = 2048;  ///< llvmpipe cube-face edge, texels
    std::filesystem::path outDir = "bench-results";
    bool soft = true;            ///< also measure soft shadows (soft_bench.h); --no-soft skips them
    bool sweepDefaults = false;  ///< --sweep-defaults: Gnomon's cell-size sweep (sweep_run.h) only
    std::string commandLine;     ///< argv joined, for the report
};

struct ParseResult {
    bool exit = false;  ///< --help or a bad flag: print `text`, return `exitCode`
    int exitCode = 0;
    std::string text;
    BenchOptions options;
};

/// Defaults: every scene, threads 1,2,4,8, 5 rounds of 3 frames, 1920x1200. --quick: the
/// courtyard at 960x600, threads 1 and 2, 2 rounds of 3 frames, 1 warm-up frame; any flag given
/// explicitly overrides the quick value. --sweep-defaults: threads 1,2 by default; with --quick
/// also 1 round.
ParseResult parseBenchOptions(int argc, char** argv);

}  // namespace gnomon::bench
