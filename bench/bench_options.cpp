#include "bench_options.h"

#include <algorithm>

#include <CLI/CLI.hpp>

#include "scenes.h"

namespace gnomon::bench {

ParseResult parseBenchOptions(int argc, char** argv) {
    ParseResult result;
    BenchOptions& o = result.options;
    for (int i = 0; i < argc; ++i)
        o.commandLine += (i ? " " : "") + std::string(argv[i]);

    CLI::App app{
        "gnomon-bench: Gnomon beside Embree 3 (BVH rebuilt every frame) and Mesa llvmpipe "
        "(depth buffer, cube shadow map) on the same scenes, cameras, lights, resolution and "
        "threads. Prints a Markdown report on stdout, progress on stderr, and writes "
        "bench.json and SVG charts to --out-dir.",
        "gnomon-bench"};
    std::string sceneList;
    std::vector<std::uint32_t> threads;
    std::string outDir;
    app.add_flag("--quick", o.quick,
                 "development run, under a minute: courtyard, 960x600, threads 1,2, "
                 "2 rounds of 3 frames");
    app.add_option("--scenes", sceneList,
                   "comma-separated scene keys (default: all): courtyard, sponza, bunny-69k, "
                   "bunny-16k, bunny-4k, bunny-1k");
    app.add_option("--threads-list", threads, "comma-separated thread counts (default 1,2,4,8)")
        ->delimiter(',')
        ->check(CLI::Range(1u, 256u));
    app.add_option("--rounds", o.rounds, "interleaved rounds (default 5)")
        ->check(CLI::Range(1u, 1000u));
    app.add_option("--frames", o.frames, "timed frames per side, mode and round (default 3)")
        ->check(CLI::Range(1u, 1000u));
    app.add_option("--warmup", o.warmupFrames, "untimed frames first (default 2)")
        ->check(CLI::Range(0u, 100u));
    app.add_option("--width", o.width, "image width (default 1920)")->check(CLI::Range(1u, 16384u));
    app.add_option("--height", o.height, "image height (default 1200)")
        ->check(CLI::Range(1u, 16384u));
    app.add_option("--shadow-map-size", o.shadowMapSize,
                   "llvmpipe cube shadow map face edge (default 2048)")
        ->check(CLI::Range(16u, 8192u));
    bool noSoft = false;
    app.add_flag("--no-soft", noSoft, "skip the soft-shadow measurement (paper 5.3, Table 5)");
    app.add_flag("--sweep-defaults", o.sweepDefaults,
                 "instead of the comparison: Gnomon alone, hard shadows, varying one option at a "
                 "time around the module's defaults (eyeTileSize, cubeFaceResolution, "
                 "directionalResolution with a sun added, spotResolution with a spot added), "
                 "settings interleaved in rounds "
                 "(default threads 1,2; with --quick 1 round and 2 settings per option)");
    app.add_option("--out-dir", outDir,
                   "directory for bench.json and the SVGs (default bench-results)");

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        result.exit = true;
        result.text = app.help();
        return result;
    } catch (const CLI::ParseError& e) {
        result.exit = true;
        result.exitCode = 1;
        result.text = "gnomon-bench: " + std::string(e.what());
        return result;
    }

    if (o.quick) {
        if (!app.count("--width")) o.width = 960;
        if (!app.count("--height")) o.height = 600;
        if (!app.count("--rounds")) o.rounds = o.sweepDefaults ? 1 : 2;
        if (!app.count("--frames")) o.frames = 3;
        if (!app.count("--warmup")) o.warmupFrames = 1;
        if (sceneList.empty()) sceneList = "courtyard";
        if (threads.empty()) threads = {1, 2};
    }
    if (threads.empty() && o.sweepDefaults) threads = {1, 2};
    if (threads.empty()) threads = {1, 2, 4, 8};
    for (std::uint32_t t : threads)  // a repeated count would only repeat a measurement
        if (std::find(o.threads.begin(), o.threads.end(), t) == o.threads.end())
            o.threads.push_back(t);
    if (!outDir.empty()) o.outDir = outDir;
    o.soft = !noSoft;

    if (sceneList.empty() || sceneList == "all") {
        o.scenes = knownSceneKeys();
    } else {
        std::size_t start = 0;
        while (start <= sceneList.size()) {
            const std::size_t comma = std::min(sceneList.find(',', start), sceneList.size());
            const std::string key = sceneList.substr(start, comma - start);
            if (key.empty()) {
                result.exit = true;
                result.exitCode = 1;
                result.text = "gnomon-bench: --scenes: empty scene name in '" + sceneList + "'";
                return result;
            }
            const std::vector<std::string>& known = knownSceneKeys();
            if (std::find(known.begin(), known.end(), key) == known.end()) {
                std::string list;
                for (const std::string& k : known)
                    list += (list.empty() ? "" : ", ") + k;
                result.exit = true;
                result.exitCode = 1;
                result.text =
                    "gnomon-bench: --scenes: unknown scene '" + key + "' (known: " + list + ")";
                return result;
            }
            if (std::find(o.scenes.begin(), o.scenes.end(), key) == o.scenes.end())
                o.scenes.push_back(key);
            start = comma + 1;
        }
    }
    return result;
}

}  // namespace gnomon::bench
