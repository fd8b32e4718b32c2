#pragma once
// --sweep-defaults (issue 3): the module's cell sizes measured per scene size instead of taken
// from the paper. Gnomon alone, hard shadows, at the bench's resolution and thread counts, one
// option varied at a time around gnomon::Options' defaults with every other option at its
// default: the eye-grid tile edge and the point light's cube-face resolution with the scene's
// light, and the directional and spot grids' resolutions with a sun or a spot added to it. The
// settings of one option are interleaved in rounds (A B C A B C ...) as the bench interleaves
// sides, so a shared machine's drift hits them alike; a setting's speed against the default is the
// median over rounds of that round's ratio.

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "bench_options.h"
#include "gnomon/light.h"
#include "machine_info.h"
#include "phase_times.h"
#include "scenes.h"

namespace gnomon::bench {

/// The options swept, each a field of gnomon::Options.
enum class SweepParameter {
    kEyeTileSize = 0,
    kCubeFaceResolution = 1,
    kDirectionalResolution = 2,
    kSpotResolution = 3
};
inline constexpr int kSweepParameterCount = 4;

const char* sweepParameterName(SweepParameter p);  ///< the Options field, e.g. "eyeTileSize"
std::uint32_t sweepDefault(SweepParameter p);      ///< its value in a default gnomon::Options
/// The values measured, ascending: the list plus the default if it is not in it; with
/// `quick` only the default and its next smaller value (the next larger for the smallest).
std::vector<std::uint32_t> sweepValues(SweepParameter p, bool quick);
/// The directional light added to the scene's for kDirectionalResolution.
gnomon::Light sweepSun();
/// The spot light added to the scene's for kSpotResolution: at the scene's point light, aimed
/// at the camera's target, with Light's default cone and the sun's colour.
gnomon::Light sweepSpot(const BenchScene& scene);

struct SweepSetting {
    std::uint32_t value = 0;
    bool isDefault = false;
    bool ran = false;                      ///< every round completed
    std::string error;                     ///< why not, if not
    std::vector<PhaseTimes> roundMedians;  ///< hard-shadow frames, one median per round
    PhaseTimes median;                     ///< median over the round medians
    /// What the module used (FrameStats::eyeTileSize, LightStats::resolution of the swept
    /// light): below `value` when clamped or over Options::maxGridReferences; 0 if culled.
    std::uint32_t applied = 0;
    std::uint64_t tracedShadowRays = 0;  ///< FrameStats::shadowRaysTraced (all lights)
    /// The default's frame ms over this setting's, per round, median over rounds: above 1 is
    /// faster than the default. NaN when either did not run.
    double speedup = 0.0;
    bool fastest = false;  ///< highest speedup of its group (ties: the lower median frame)
};

/// One option at one thread count for one scene.
struct SweepGroup {
    SweepParameter parameter = SweepParameter::kEyeTileSize;
    std::uint32_t threads = 0;
    std::vector<SweepSetting> settings;  ///< ascending values
};

struct SweepSceneResult {
    const BenchScene* scene = nullptr;
    std::vector<SweepGroup> groups;  ///< thread count major, then SweepParameter order
    double foreignCpuShare = 0.0;    ///< as SceneResult's
};

struct SweepResults {
    BenchOptions options;
    MachineInfo machine;
    gnomon::Light sun;
    std::vector<SweepSceneResult> scenes;
    std::vector<std::string> skipped;  ///< scenes and settings left out, with reasons
    double elapsedSeconds = 0.0;
    std::string loadBefore, loadAfter;
    double foreignCpuShare = 0.0;
    bool allRan() const;
};

/// Runs every scene x round x thread count x option x setting; progress lines go to `progress`.
SweepResults runSweep(const BenchOptions& options, const SceneSet& scenes, std::ostream& progress);

}  // namespace gnomon::bench
