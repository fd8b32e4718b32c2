// gnomon-bench: Gnomon beside Embree 3 and Mesa llvmpipe on the same scenes, views, light,
// resolution and threads. This file only orchestrates: parse -> start the llvmpipe children
// (before any thread exists) -> load scenes -> run the interleaved rounds -> report; or, with
// --sweep-defaults, parse -> load scenes -> sweep Gnomon's options (sweep_run.h) -> report.
// Exit status: 0 when every side (every setting) ran everywhere, 1 on bad input or setup
// failure, 2 when the report was written but something failed somewhere (under "Skipped").

#include <csignal>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "bench_options.h"
#include "bench_run.h"
#include "llvmpipe_side.h"
#include "report_json.h"
#include "report_markdown.h"
#include "scenes.h"
#include "soft_bench.h"
#include "svg_charts.h"
#include "sweep_report.h"
#include "sweep_run.h"
#include "targets.h"

#ifndef GNOMON_SOURCE_DIR
#define GNOMON_SOURCE_DIR "."
#endif

namespace gnomon::bench {
namespace {

constexpr const char* kPrefix = "gnomon-bench: ";

int fail(const std::string& line) {
    std::cerr << kPrefix << line << '\n';
    return 1;
}

// The scenes of the run, skipped ones reported on stderr; false (reported too) when one failed
// to load or none is left.
bool loadScenes(const BenchOptions& options, SceneSet& scenes) {
    scenes = loadBenchScenes(options.scenes, GNOMON_SOURCE_DIR, options.width, options.height);
    if (!scenes.error.empty()) return fail(scenes.error), false;
    for (const std::string& line : scenes.skipped)
        std::cerr << kPrefix << line << '\n';
    if (scenes.scenes.empty()) return fail("no scene left to run (every one was skipped)"), false;
    return true;
}

// --sweep-defaults: Gnomon alone, so no llvmpipe children and no Embree.
int runSweepMode(const BenchOptions& options) {
    SceneSet scenes;
    if (!loadScenes(options, scenes)) return 1;

    const SweepResults results = runSweep(options, scenes, std::cerr);
    const std::filesystem::path jsonPath = options.outDir / "bench.json";
    nlohmann::json report = jsonRunHeader(options, results.machine);
    report["sweep"] = sweepJson(results);
    if (std::string e = writeJsonFile(jsonPath, report); !e.empty()) return fail(e);
    writeSweepMarkdown(std::cout, results);
    std::cout.flush();
    std::cerr << kPrefix << "wrote " << jsonPath.string() << " in " << results.elapsedSeconds
              << " s\n";
    if (!results.allRan()) {
        std::cerr << kPrefix << "some settings did not run everywhere (see \"Skipped\")\n";
        return 2;
    }
    return 0;
}

int run(int argc, char** argv) {
    const ParseResult parsed = parseBenchOptions(argc, argv);
    if (parsed.exit) {
        (parsed.exitCode == 0 ? std::cout : std::cerr) << parsed.text << '\n';
        return parsed.exitCode;
    }
    const BenchOptions& options = parsed.options;
    std::error_code ec;
    std::filesystem::create_directories(options.outDir, ec);
    if (ec || !std::filesystem::is_directory(options.outDir, ec))
        return fail(options.outDir.string() + ": cannot create the output directory");
    if (options.sweepDefaults) return runSweepMode(options);

    // A child that dies must turn into an error line, not a SIGPIPE on the next request.
    std::signal(SIGPIPE, SIG_IGN);

    // Forked now, while this process is still single-threaded.
    LlvmpipePool llvmpipe;
    for (std::uint32_t threads : options.threads) {
        auto process = std::make_unique<LlvmpipeProcess>();
        std::string error;
        if (!process->start(threads, error)) return fail(error);
        std::cerr << kPrefix << "llvmpipe process for LP_NUM_THREADS=" << threads << ": "
                  << process->renderer() << ", its context started " << process->contextThreads()
                  << " threads\n";
        llvmpipe.emplace(threads, std::move(process));
    }

    SceneSet scenes;
    if (!loadScenes(options, scenes)) return 1;

    const BenchResults results = runBench(options, scenes, llvmpipe, std::cerr);
    for (auto& [threads, process] : llvmpipe)
        process->stop();
    const std::vector<SoftBenchRow> soft =
        options.soft ? runSoftBench(options, scenes, std::cerr) : std::vector<SoftBenchRow>{};

    const std::vector<TargetResult> targets = evaluateTargets(results);
    const std::filesystem::path jsonPath = options.outDir / "bench.json";
    nlohmann::json report = jsonReport(results, targets);
    if (!soft.empty()) report["soft"] = softJson(soft);
    if (std::string e = writeJsonFile(jsonPath, report); !e.empty()) return fail(e);
    std::vector<std::string> charts;
    if (std::string e = writeCharts(results, options.outDir, charts); !e.empty()) return fail(e);

    writeMarkdownReport(std::cout, results, targets);
    writeSoftMarkdown(std::cout, soft);
    std::cout.flush();
    std::cerr << kPrefix << "wrote " << jsonPath.string();
    for (const std::string& c : charts)
        std::cerr << ", " << c;
    std::cerr << " in " << results.elapsedSeconds << " s\n";

    bool allRan = true;
    for (const SceneResult& s : results.scenes)
        for (const CellResult& c : s.cells)
            for (const auto& side : c.sides)
                for (const SideResult& m : side)
                    allRan = allRan && m.ran;
    if (!allRan) {
        std::cerr << kPrefix << "some sides did not run everywhere (see \"Skipped\")\n";
        return 2;
    }
    return 0;
}

}  // namespace
}  // namespace gnomon::bench

int main(int argc, char** argv) {
    try {
        return gnomon::bench::run(argc, argv);
    } catch (const std::exception& e) {
        std::cerr << "gnomon-bench: error: " << e.what() << '\n';
    } catch (...) {
        std::cerr << "gnomon-bench: error: unknown exception\n";
    }
    return 1;
}
