#include "sweep_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>
#include <span>

#include "cpu_meter.h"
#include "gnomon/engine/job_system.h"
#include "gnomon/options.h"
#include "gnomon_side.h"
#include "medians.h"
#include "run_frames.h"

namespace gnomon::bench {
namespace {

using Clock = std::chrono::steady_clock;

std::uint32_t& field(gnomon::Options& o, SweepParameter p) {
    switch (p) {
        case SweepParameter::kEyeTileSize:
            return o.eyeTileSize;
        case SweepParameter::kCubeFaceResolution:
            return o.cubeFaceResolution;
        case SweepParameter::kSpotResolution:
            return o.spotResolution;
        case SweepParameter::kDirectionalResolution:
            break;
    }
    return o.directionalResolution;
}

// The issue's lists (issue 3): around the paper's sizes (5.1: ~100-pixel tiles; 5.2: 200^2
// cube faces and spot grids) and the directional default.
std::vector<std::uint32_t> issueValues(SweepParameter p) {
    switch (p) {
        case SweepParameter::kEyeTileSize:
            return {16, 32, 64, 128};
        case SweepParameter::kCubeFaceResolution:
            return {100, 150, 200, 300, 400};
        case SweepParameter::kSpotResolution:
            return {100, 150, 200, 300};
        case SweepParameter::kDirectionalResolution:
            break;
    }
    return {256, 512, 1024};
}

// The swept light's index in the frame's light list: the scene's light first, the sun or the
// spot second.
std::size_t sweptLight(SweepParameter p) {
    return p == SweepParameter::kDirectionalResolution || p == SweepParameter::kSpotResolution ? 1
                                                                                               : 0;
}

std::uint32_t appliedValue(const gnomon::FrameStats& stats, SweepParameter p) {
    if (p == SweepParameter::kEyeTileSize) return stats.eyeTileSize;
    const std::size_t i = sweptLight(p);
    return i < stats.lights.size() ? stats.lights[i].resolution : 0;
}

// Warm-up, then the timed frames of one setting in one round, on a fresh ShadowSystem.
void runSetting(const BenchOptions& options, const BenchScene& scene, engine::JobSystem& jobs,
                std::span<const gnomon::Light> lights, SweepParameter p, SweepSetting& setting) {
    gnomon::Options o;
    field(o, p) = setting.value;
    o.adaptLightResolution = false;  // the sweep measures the resolutions it names
    GnomonSide side(scene, jobs, o, lights);
    std::vector<PhaseTimes> frames;
    if (!runTraced(side, Mode::kHard, options.warmupFrames, frames, setting.error)) return;
    if (!runTraced(side, Mode::kHard, options.frames, frames, setting.error)) return;
    setting.roundMedians.push_back(medianTimes(frames));
    setting.applied = appliedValue(side.lastStats(), p);
    setting.tracedShadowRays = side.lastStats().shadowRaysTraced;
}

// After the last round: which settings ran, their medians, their speed against the default
// and the fastest of the group.
void finishGroup(SweepGroup& group, std::uint32_t rounds) {
    for (SweepSetting& s : group.settings) {
        s.ran = s.error.empty() && s.roundMedians.size() == rounds;
        if (s.ran) {
            s.median = medianTimes(s.roundMedians);
        } else {
            if (s.error.empty()) s.error = "did not complete every round";
            s.roundMedians.clear();
        }
    }
    const auto def = std::find_if(group.settings.begin(), group.settings.end(),
                                  [](const SweepSetting& s) { return s.isDefault; });
    SweepSetting* best = nullptr;
    for (SweepSetting& s : group.settings) {
        std::vector<double> perRound;
        if (def != group.settings.end() && def->ran && s.ran)
            for (std::size_t r = 0; r < s.roundMedians.size(); ++r)
                perRound.push_back(ratio(def->roundMedians[r].frameMs, s.roundMedians[r].frameMs));
        s.speedup = median(std::move(perRound));
        if (!std::isfinite(s.speedup)) continue;
        if (!best || s.speedup > best->speedup ||
            (s.speedup == best->speedup && s.median.frameMs < best->median.frameMs))
            best = &s;
    }
    if (best) best->fastest = true;
}

}  // namespace

const char* sweepParameterName(SweepParameter p) {
    switch (p) {
        case SweepParameter::kEyeTileSize:
            return "eyeTileSize";
        case SweepParameter::kCubeFaceResolution:
            return "cubeFaceResolution";
        case SweepParameter::kSpotResolution:
            return "spotResolution";
        case SweepParameter::kDirectionalResolution:
            break;
    }
    return "directionalResolution";
}

std::uint32_t sweepDefault(SweepParameter p) {
    gnomon::Options o;
    return field(o, p);
}

std::vector<std::uint32_t> sweepValues(SweepParameter p, bool quick) {
    std::vector<std::uint32_t> values = issueValues(p);
    const std::uint32_t def = sweepDefault(p);
    if (std::find(values.begin(), values.end(), def) == values.end()) values.push_back(def);
    std::sort(values.begin(), values.end());
    if (!quick) return values;
    const auto at = std::find(values.begin(), values.end(), def);
    const std::uint32_t other = at == values.begin() ? *(at + 1) : *(at - 1);
    return {std::min(def, other), std::max(def, other)};
}

gnomon::Light sweepSun() {
    gnomon::Light sun;
    sun.type = gnomon::LightType::kDirectional;
    sun.direction = {0.3f, -1.0f, 0.2f};
    sun.color = {0.6f, 0.6f, 0.55f};
    return sun;
}

gnomon::Light sweepSpot(const BenchScene& scene) {
    gnomon::Light spot;
    spot.type = gnomon::LightType::kSpot;
    spot.position = scene.light.position;
    spot.direction = scene.camera.target - scene.light.position;
    spot.color = sweepSun().color;
    return spot;
}

bool SweepResults::allRan() const {
    for (const SweepSceneResult& s : scenes)
        for (const SweepGroup& g : s.groups)
            for (const SweepSetting& x : g.settings)
                if (!x.ran) return false;
    return true;
}

SweepResults runSweep(const BenchOptions& options, const SceneSet& set, std::ostream& progress) {
    SweepResults results;
    results.options = options;
    results.machine = queryMachine();
    results.sun = sweepSun();
    results.skipped = set.skipped;
    results.loadBefore = loadAverage();
    const CpuSample runStart = sampleCpu({});
    const Clock::time_point start = Clock::now();
    const std::size_t stepsTotal = set.scenes.size() * options.rounds * options.threads.size();
    std::size_t step = 0;

    for (const BenchScene& scene : set.scenes) {
        SweepSceneResult sceneResult;
        sceneResult.scene = &scene;
        const CpuSample sceneStart = sampleCpu({});
        for (std::uint32_t threads : options.threads) {
            for (int p = 0; p < kSweepParameterCount; ++p) {
                SweepGroup group;
                group.parameter = SweepParameter(p);
                group.threads = threads;
                for (std::uint32_t v : sweepValues(group.parameter, options.quick)) {
                    SweepSetting s;
                    s.value = v;
                    s.isDefault = v == sweepDefault(group.parameter);
                    group.settings.push_back(s);
                }
                sceneResult.groups.push_back(std::move(group));
            }
        }
        const gnomon::Light withSun[2] = {scene.light, results.sun};
        const gnomon::Light withSpot[2] = {scene.light, sweepSpot(scene)};

        for (std::uint32_t round = 0; round < options.rounds; ++round) {
            for (std::size_t ti = 0; ti < options.threads.size(); ++ti) {
                const std::uint32_t threads = options.threads[ti];
                char head[200];
                std::snprintf(head, sizeof head,
                              "[%zu/%zu] %s (%zu triangles), round %u/%u, %u thread%s", ++step,
                              stepsTotal, scene.label.c_str(), scene.triangleCount(), round + 1,
                              options.rounds, threads, threads == 1 ? "" : "s");
                engine::JobSystem jobs(threads);  // fresh each round, as the bench's
                for (int p = 0; p < kSweepParameterCount; ++p) {
                    SweepGroup& group = sceneResult.groups[ti * kSweepParameterCount + p];
                    const std::span<const gnomon::Light> lights =
                        group.parameter == SweepParameter::kDirectionalResolution
                            ? std::span<const gnomon::Light>(withSun)
                        : group.parameter == SweepParameter::kSpotResolution
                            ? std::span<const gnomon::Light>(withSpot)
                            : std::span<const gnomon::Light>(withSun, 1);
                    progress << head << ": " << sweepParameterName(group.parameter);
                    for (SweepSetting& s : group.settings) {
                        if (s.error.empty())  // a setting that failed once stays out
                            runSetting(options, scene, jobs, lights, group.parameter, s);
                        char ms[64];
                        if (s.error.empty() && s.roundMedians.size() == round + 1)
                            std::snprintf(ms, sizeof ms, "%.1f ms", s.roundMedians.back().frameMs);
                        else
                            std::snprintf(ms, sizeof ms, "failed");
                        progress << (&s == &group.settings.front() ? " " : ", ") << s.value
                                 << (s.isDefault ? " (default) " : " ") << ms;
                    }
                    progress << "\n" << std::flush;
                }
            }
        }

        for (SweepGroup& group : sceneResult.groups) {
            finishGroup(group, options.rounds);
            for (const SweepSetting& s : group.settings)
                if (!s.ran)
                    results.skipped.push_back(scene.label + ", " + std::to_string(group.threads) +
                                              " threads, " + sweepParameterName(group.parameter) +
                                              " " + std::to_string(s.value) + ": " + s.error);
        }
        sceneResult.foreignCpuShare = foreignShare(sceneStart, sampleCpu({}));
        results.scenes.push_back(std::move(sceneResult));
    }
    results.elapsedSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    results.loadAfter = loadAverage();
    results.foreignCpuShare = foreignShare(runStart, sampleCpu({}));
    return results;
}

}  // namespace gnomon::bench
