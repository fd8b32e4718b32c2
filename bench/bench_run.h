#pragma once
// The measurement itself. For each scene, R rounds; in each round every thread count in turn,
// and at each thread count every side renders K frames of each mode (A B C A B C ...). Slow
// drift of a shared machine (up to 2x within minutes) thus hits all sides and thread counts
// of a round alike: per round the median frame of each side, per round the ratios between
// sides and between thread counts, and over rounds the median of those ratios.

#include <array>
#include <cstdint>
#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "agreement.h"
#include "bench_options.h"
#include "llvmpipe_side.h"
#include "machine_info.h"
#include "phase_times.h"
#include "scenes.h"

namespace gnomon::bench {

/// One side in one mode at one thread count.
struct SideResult {
    bool ran = false;
    std::string error;                     ///< why it did not run, if it did not
    std::vector<PhaseTimes> roundMedians;  ///< one per round
    PhaseTimes median;                     ///< median over the round medians
};

/// Speed of Gnomon relative to another side for one phase: the other side's time divided by
/// Gnomon's (2 means Gnomon takes half the time), median over rounds; NaN where undefined.
using PhaseRatios = std::array<double, kPhaseCount>;

/// Other sides compared with Gnomon: index 0 Embree, 1 llvmpipe.
inline constexpr int kOtherSides = 2;
inline Side otherSide(int i) {
    return i == 0 ? Side::kEmbree : Side::kLlvmpipe;
}

struct CellResult {
    std::uint32_t threads = 0;
    std::array<std::array<SideResult, kModeCount>, kSideCount> sides;     ///< [side][mode]
    std::array<std::array<PhaseRatios, kModeCount>, kOtherSides> ratios;  ///< [other][mode]
    /// Each side's speed-up over its own first thread count of the run (that count's time
    /// divided by this one's), per round, median over rounds: [side][mode].
    std::array<std::array<PhaseRatios, kModeCount>, kSideCount> scaling;
    const PhaseRatios& speedup(Side s, Mode m) const {
        return scaling[std::size_t(s)][std::size_t(m)];
    }
    const SideResult& at(Side s, Mode m) const { return sides[std::size_t(s)][std::size_t(m)]; }
};

struct SceneResult {
    const BenchScene* scene = nullptr;
    std::vector<CellResult> cells;  ///< one per thread count, in the order given
    Agreement embree;               ///< Embree vs Gnomon on a hard frame
    Agreement llvmpipe;             ///< llvmpipe shadow-map mask vs Gnomon's exact mask
    ReferenceAgreement reference;   ///< Gnomon and llvmpipe vs the Embree reference
    float embreeShadowEpsilon = 0.0f;
    /// Cells per cube-face edge of Gnomon's grid for the scene's light in the last timed hard
    /// frame (LightStats::resolution; Options::adaptLightResolution moves it from the default
    /// cubeFaceResolution), 0 when no hard frame ran.
    std::uint32_t gnomonLightResolution = 0;
    /// Share of the machine's CPU time that other processes took while this scene ran.
    double foreignCpuShare = 0.0;
    const CellResult* cell(std::uint32_t threads) const;
};

struct LlvmpipeInfo {
    std::uint32_t threads = 0;         ///< LP_NUM_THREADS
    std::uint32_t contextThreads = 0;  ///< threads its context started
};

struct BenchResults {
    BenchOptions options;
    MachineInfo machine;
    std::string llvmpipeRenderer;
    std::vector<LlvmpipeInfo> llvmpipe;
    std::vector<SceneResult> scenes;
    std::vector<std::string> skipped;  ///< scenes and sides left out, with reasons
    double elapsedSeconds = 0.0;
    std::string loadBefore, loadAfter;  ///< /proc/loadavg's 1, 5, 15-minute load averages
    double foreignCpuShare = 0.0;       ///< over the whole run, as SceneResult's
    const SceneResult* scene(const std::string& key) const;
};

/// The llvmpipe children, one per thread count: start them before any other thread exists.
using LlvmpipePool = std::map<std::uint32_t, std::unique_ptr<LlvmpipeProcess>>;

/// Runs every scene x thread count; progress lines go to `progress`.
BenchResults runBench(const BenchOptions& options, const SceneSet& scenes, LlvmpipePool& llvmpipe,
                      std::ostream& progress);

}  // namespace gnomon::bench
