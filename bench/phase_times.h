#pragma once
// What one frame of one side costs, split the way the paper's Table 1 and our report read it.

#include <cstdint>

namespace gnomon::bench {

/// The three renderers compared in the same run.
enum class Side { kGnomon = 0, kEmbree = 1, kLlvmpipe = 2 };
inline constexpr int kSideCount = 3;

/// What a frame computes: eye visibility only, or eye visibility plus one hard shadow per light.
enum class Mode { kEye = 0, kHard = 1 };
inline constexpr int kModeCount = 2;

const char* sideName(Side side);  ///< "gnomon", "embree", "llvmpipe"
const char* modeName(Mode mode);  ///< "eye", "hard"

/// Wall-clock milliseconds of one frame by phase. For each side the phases mean:
/// - build: Gnomon's eye and light grids; Embree's rtcCommitScene (a full BVH rebuild);
///   llvmpipe's vertex upload (glBufferData of every world triangle, then glFinish);
/// - eye: eye rays; llvmpipe's depth-only pass of the view;
/// - shadow: shadow rays; llvmpipe's six 2048^2 cube-face depth passes from the light;
/// - shade: diffuse shading and 8-bit output; llvmpipe's eye pass that samples the cube map.
/// frame is the whole frame (at least the sum: it also holds what no phase claims).
struct PhaseTimes {
    double buildMs = 0.0;
    double eyeMs = 0.0;
    double shadowMs = 0.0;
    double shadeMs = 0.0;
    double frameMs = 0.0;
    std::uint64_t eyeRays = 0;     ///< one per pixel
    std::uint64_t shadowRays = 0;  ///< pixel-light pairs on visible surfaces (Gnomon's queries)
};

/// The phases in report order, for loops over them.
enum class Phase { kBuild = 0, kEye = 1, kShadow = 2, kShade = 3, kFrame = 4 };
inline constexpr int kPhaseCount = 5;
const char* phaseName(Phase phase);  ///< "build", "eye", "shadow", "shade", "frame"
double phaseMs(const PhaseTimes& t, Phase phase);

}  // namespace gnomon::bench
