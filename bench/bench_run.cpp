#include "bench_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "cpu_meter.h"
#include "embree_side.h"
#include "gnomon/engine/job_system.h"
#include "gnomon_side.h"
#include "medians.h"
#include "run_frames.h"

namespace gnomon::bench {
namespace {

using Clock = std::chrono::steady_clock;

std::string formatMs(const SideResult& r, std::size_t round) {
    if (round >= r.roundMedians.size()) return "-";
    char text[32];
    std::snprintf(text, sizeof text, "%.1f ms", r.roundMedians[round].frameMs);
    return text;
}

// Per round and phase, the other side's time over Gnomon's; the median over rounds.
void computeRatios(CellResult& cell) {
    for (int o = 0; o < kOtherSides; ++o) {
        for (int m = 0; m < kModeCount; ++m) {
            const SideResult& g = cell.sides[std::size_t(Side::kGnomon)][std::size_t(m)];
            const SideResult& x = cell.sides[std::size_t(otherSide(o))][std::size_t(m)];
            PhaseRatios& out = cell.ratios[std::size_t(o)][std::size_t(m)];
            for (int p = 0; p < kPhaseCount; ++p) {
                std::vector<double> perRound;
                if (g.ran && x.ran)
                    for (std::size_t r = 0;
                         r < std::min(g.roundMedians.size(), x.roundMedians.size()); ++r)
                        perRound.push_back(ratio(phaseMs(x.roundMedians[r], Phase(p)),
                                                 phaseMs(g.roundMedians[r], Phase(p))));
                out[std::size_t(p)] = median(std::move(perRound));
            }
        }
    }
}

}  // namespace

const CellResult* SceneResult::cell(std::uint32_t threads) const {
    for (const CellResult& c : cells)
        if (c.threads == threads) return &c;
    return nullptr;
}

const SceneResult* BenchResults::scene(const std::string& key) const {
    for (const SceneResult& s : scenes)
        if (s.scene && s.scene->key == key) return &s;
    return nullptr;
}

namespace {

// Per round and phase, each side's time at the run's first thread count over its time here.
void computeScaling(std::vector<CellResult>& cells) {
    if (cells.empty()) return;
    const CellResult& base = cells.front();
    for (CellResult& cell : cells) {
        for (int s = 0; s < kSideCount; ++s) {
            for (int m = 0; m < kModeCount; ++m) {
                const SideResult& b = base.sides[std::size_t(s)][std::size_t(m)];
                const SideResult& x = cell.sides[std::size_t(s)][std::size_t(m)];
                PhaseRatios& out = cell.scaling[std::size_t(s)][std::size_t(m)];
                for (int p = 0; p < kPhaseCount; ++p) {
                    std::vector<double> perRound;
                    if (b.ran && x.ran)
                        for (std::size_t r = 0;
                             r < std::min(b.roundMedians.size(), x.roundMedians.size()); ++r)
                            perRound.push_back(ratio(phaseMs(b.roundMedians[r], Phase(p)),
                                                     phaseMs(x.roundMedians[r], Phase(p))));
                    out[std::size_t(p)] = median(std::move(perRound));
                }
            }
        }
    }
}

// What fails in a cell stays failed for the rest of the run: [side] -> error, empty if fine.
using SideErrors = std::array<std::string, kSideCount>;

// One round at one thread count: fresh JobSystem, ShadowSystems and Embree device (so the
// thread count is the one asked for), warm-up, then K frames per side and mode.
void runRoundAtThreads(const BenchOptions& options, const BenchScene& scene, LlvmpipeProcess* lp,
                       bool measureAgreement, CellResult& cell, SceneResult& sceneResult,
                       SideErrors& errors, const std::string& head, std::ostream& progress) {
    engine::JobSystem jobs(cell.threads);
    GnomonSide gnomon(scene, jobs);
    EmbreeSide embree(scene, jobs);
    std::string& gErr = errors[std::size_t(Side::kGnomon)];
    std::string& eErr = errors[std::size_t(Side::kEmbree)];
    std::string& lErr = errors[std::size_t(Side::kLlvmpipe)];
    if (eErr.empty()) eErr = embree.error();
    if (lErr.empty() && !lp) lErr = "no llvmpipe process for this thread count";

    // Warm-up: first-frame allocations, Embree's first build, llvmpipe's shader JIT.
    std::vector<PhaseTimes> frames;
    for (int m = 0; m < kModeCount; ++m) {
        if (gErr.empty()) runTraced(gnomon, Mode(m), options.warmupFrames, frames, gErr);
        if (eErr.empty()) runTraced(embree, Mode(m), options.warmupFrames, frames, eErr);
        if (lErr.empty() && options.warmupFrames > 0)
            lp->runFrames(Mode(m), options.warmupFrames, frames, lErr);
    }

    // Do the sides compute the same answer? Once per scene (Gnomon's output is identical for
    // any worker count), on a hard frame rendered by each.
    if (measureAgreement && gErr.empty()) {
        PhaseTimes t;
        if (gnomon.renderFrame(Mode::kHard, t, gErr)) {
            if (eErr.empty() && embree.renderFrame(Mode::kHard, t, eErr)) {
                sceneResult.embree = compareFrames(gnomon.images(), embree.images());
                sceneResult.embreeShadowEpsilon = embree.shadowEpsilon();
            }
            std::vector<std::uint8_t> mask;
            const bool haveMask = lErr.empty() && lp->readMask(mask, lErr);
            if (haveMask) sceneResult.llvmpipe = compareMasks(gnomon.images(), mask);
            sceneResult.reference = compareWithReference(
                scene, gnomon.images(), haveMask ? &mask : nullptr, jobs, jobs.workerCount());
        }
        char line[240];
        std::snprintf(line, sizeof line,
                      "%s: agreement with Gnomon: Embree %.4f%% of pixels differ, llvmpipe "
                      "shadow map %.3f%%\n",
                      head.c_str(), sceneResult.embree.percent(), sceneResult.llvmpipe.percent());
        progress << line << std::flush;
        const ReferenceAgreement& ref = sceneResult.reference;
        if (ref.measured) {
            std::snprintf(line, sizeof line,
                          "%s: against the Embree reference: Gnomon %.4f%% of surface pixels "
                          "differ (%.4f%% away from shadow edges), llvmpipe shadow map %.3f%% "
                          "(%.3f%%)\n",
                          head.c_str(), ref.gnomon.differPercent(), ref.gnomon.awayPercent(),
                          ref.llvmpipe.differPercent(), ref.llvmpipe.awayPercent());
            progress << line << std::flush;
        } else if (!ref.error.empty()) {
            progress << head << ": Embree reference not measured: " << ref.error << "\n";
        }
    }

    for (int m = 0; m < kModeCount; ++m) {
        const auto mi = std::size_t(m);
        auto& sides = cell.sides;
        if (gErr.empty() && runTraced(gnomon, Mode(m), options.frames, frames, gErr)) {
            sides[std::size_t(Side::kGnomon)][mi].roundMedians.push_back(medianTimes(frames));
            if (Mode(m) == Mode::kHard && !gnomon.lastStats().lights.empty())
                sceneResult.gnomonLightResolution = gnomon.lastStats().lights[0].resolution;
        }
        if (eErr.empty() && runTraced(embree, Mode(m), options.frames, frames, eErr))
            sides[std::size_t(Side::kEmbree)][mi].roundMedians.push_back(medianTimes(frames));
        if (lErr.empty() && lp->runFrames(Mode(m), options.frames, frames, lErr))
            sides[std::size_t(Side::kLlvmpipe)][mi].roundMedians.push_back(medianTimes(frames));
    }
}

}  // namespace

BenchResults runBench(const BenchOptions& options, const SceneSet& set, LlvmpipePool& llvmpipe,
                      std::ostream& progress) {
    BenchResults results;
    results.options = options;
    results.machine = queryMachine();
    results.loadBefore = loadAverage();
    results.skipped = set.skipped;
    for (const auto& [threads, process] : llvmpipe) {
        if (!process || !process->running()) continue;
        results.llvmpipe.push_back({threads, process->contextThreads()});
        if (results.llvmpipeRenderer.empty()) results.llvmpipeRenderer = process->renderer();
    }
    std::vector<pid_t> children;
    for (const auto& [threads, process] : llvmpipe)
        if (process && process->running()) children.push_back(process->pid());
    const CpuSample runStart = sampleCpu(children);
    const Clock::time_point start = Clock::now();
    const std::size_t stepsTotal = set.scenes.size() * options.rounds * options.threads.size();
    std::size_t step = 0;

    for (std::size_t si = 0; si < set.scenes.size(); ++si) {
        const BenchScene& scene = set.scenes[si];
        SceneResult sceneResult;
        sceneResult.scene = &scene;
        const CpuSample sceneStart = sampleCpu(children);
        sceneResult.cells.resize(options.threads.size());
        std::vector<SideErrors> errors(options.threads.size());
        for (std::size_t ti = 0; ti < options.threads.size(); ++ti) {
            const std::uint32_t threads = options.threads[ti];
            sceneResult.cells[ti].threads = threads;
            // Each child keeps the scene for all rounds: it is sent once per scene.
            auto it = llvmpipe.find(threads);
            if (it != llvmpipe.end() && it->second->running()) {
                std::string& lErr = errors[ti][std::size_t(Side::kLlvmpipe)];
                it->second->setScene(scene, options.shadowMapSize, lErr);
            }
        }
        for (std::uint32_t round = 0; round < options.rounds; ++round) {
            for (std::size_t ti = 0; ti < options.threads.size(); ++ti) {
                CellResult& cell = sceneResult.cells[ti];
                ++step;
                char head[200];
                std::snprintf(head, sizeof head,
                              "[%zu/%zu] %s (%zu triangles), round %u/%u, %u thread%s", step,
                              stepsTotal, scene.label.c_str(), scene.triangleCount(), round + 1,
                              options.rounds, cell.threads, cell.threads == 1 ? "" : "s");
                auto it = llvmpipe.find(cell.threads);
                LlvmpipeProcess* lp =
                    (it != llvmpipe.end() && it->second->running()) ? it->second.get() : nullptr;
                runRoundAtThreads(options, scene, lp, round == 0 && ti == 0, cell, sceneResult,
                                  errors[ti], head, progress);
                const auto hard = std::size_t(Mode::kHard), eye = std::size_t(Mode::kEye);
                const auto& G = cell.sides[std::size_t(Side::kGnomon)];
                const auto& E = cell.sides[std::size_t(Side::kEmbree)];
                const auto& L = cell.sides[std::size_t(Side::kLlvmpipe)];
                progress << head << ": eye+hard frame: gnomon " << formatMs(G[hard], round)
                         << ", embree " << formatMs(E[hard], round) << ", llvmpipe "
                         << formatMs(L[hard], round) << "; eye only: gnomon "
                         << formatMs(G[eye], round) << ", embree " << formatMs(E[eye], round)
                         << ", llvmpipe " << formatMs(L[eye], round) << "\n"
                         << std::flush;
            }
        }

        // A side ran in a cell if every round completed there; else it is reported with its
        // error and left out of every ratio.
        for (std::size_t ti = 0; ti < options.threads.size(); ++ti) {
            CellResult& cell = sceneResult.cells[ti];
            for (int s = 0; s < kSideCount; ++s) {
                const std::string& error = errors[ti][std::size_t(s)];
                for (int m = 0; m < kModeCount; ++m) {
                    SideResult& r = cell.sides[std::size_t(s)][std::size_t(m)];
                    r.ran = error.empty() && r.roundMedians.size() == options.rounds;
                    if (r.ran) {
                        r.median = medianTimes(r.roundMedians);
                    } else {
                        r.error = error.empty() ? "did not complete every round" : error;
                        r.roundMedians.clear();
                    }
                }
                if (!error.empty())
                    results.skipped.push_back(scene.label + ", " + std::to_string(cell.threads) +
                                              " threads, " + sideName(Side(s)) + ": " + error);
            }
            computeRatios(cell);
        }
        computeScaling(sceneResult.cells);
        sceneResult.foreignCpuShare = foreignShare(sceneStart, sampleCpu(children));
        results.scenes.push_back(std::move(sceneResult));
    }
    results.elapsedSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    results.loadAfter = loadAverage();
    results.foreignCpuShare = foreignShare(runStart, sampleCpu(children));
    return results;
}

}  // namespace gnomon::bench
