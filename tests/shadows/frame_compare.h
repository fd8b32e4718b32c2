#pragma once
// Renders a test scene with the module and with the reference and compares them pixel by
// pixel under the tie policy, printing the tie and mismatch counts of every comparison.

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "brute_force_tracer.h"
#include "gnomon/options.h"
#include "gnomon/shadow_system.h"
#include "test_scenes.h"

namespace gnomon::testing {

/// Everything the module writes for one frame.
struct ModuleFrame {
    RenderResult result;
    FrameStats stats;
    std::vector<std::uint32_t> ids;
    std::vector<float> depth;
    std::vector<std::uint8_t> masks;  ///< lightCount * width * height
    std::vector<std::uint8_t> color;  ///< width * height * 4
};
/// Which buffers the frame is given: all of them, or depth and ids only (a visibility frame:
/// the module then runs no shadow query and shades nothing, TileFrame::shadows).
enum class ModuleOutputs { kAll, kVisibility };
/// One frame of a fresh ShadowSystem. Its stats' spans (lights, eyeTileTriangles) are empty:
/// they would point into the system, which does not outlive the call.
ModuleFrame renderWithModule(const TriangleInput& triangles, const Camera& camera,
                             std::span<const Light> lights, const Options& options,
                             TaskScheduler& scheduler, ModuleOutputs outputs = ModuleOutputs::kAll);
/// The same frame rendered by `system`, which keeps what it keeps between frames (the tone
/// range, adapted light grid resolutions): for tests of a sequence of frames.
ModuleFrame renderWithModule(ShadowSystem& system, const TriangleInput& triangles,
                             const Camera& camera, std::span<const Light> lights,
                             TaskScheduler& scheduler, ModuleOutputs outputs = ModuleOutputs::kAll);

/// Counts of one comparison: mismatches are split into those at reference ties (allowed) and
/// those beyond (failures, each described in `beyond`).
struct Tally {
    std::string label;
    std::size_t compared = 0;
    std::size_t ties = 0;
    std::size_t mismatchesAtTies = 0;
    std::size_t beyondTies = 0;       ///< mismatches where the reference sees no tie
    std::size_t depthOnly = 0;        ///< of those: same triangle, depth off by > kDepthTolerance
    std::vector<std::string> beyond;  ///< the first few of them, described
    std::map<std::string, std::size_t> tieKinds;  ///< ties by the margin that names them
    double tieFraction() const { return compared ? double(ties) / double(compared) : 0.0; }
    std::string summary() const;
};

Tally compareEye(const reference::Frame& ref, const ModuleFrame& module);
Tally compareMask(const reference::Frame& ref, const ModuleFrame& module, std::size_t lightIndex,
                  const Light& light);

/// A named set of module options the comparisons run with.
struct NamedOptions {
    std::string name;
    Options options;
};
/// Default grids, then deliberately coarse and odd-sized ones (cell and tile boundaries fall
/// elsewhere; a cube face of 1 cell makes every list long).
std::vector<NamedOptions> comparisonOptions();

/// Renders every view of the scene at width x height with the reference (eye rays only, or eye
/// and shadow rays) and with the module under each comparisonOptions(), prints each tally and
/// expects no mismatch beyond ties and at most kMaxTieFraction ties.
void expectEyeMatchesReference(const TestScene& scene, std::uint32_t width, std::uint32_t height);
void expectMasksMatchReference(const TestScene& scene, std::uint32_t width, std::uint32_t height);

}  // namespace gnomon::testing
