#pragma once
// Module-against-reference comparisons for the robustness tests: a whole frame (small images),
// or chosen pixels only (images too large for a brute-force frame). Both use the tie policy of
// tests/shadows/tie_policy.h through tests/shadows/frame_compare.h, and print every tally.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "brute_force_tracer.h"
#include "frame_compare.h"
#include "gnomon/camera.h"
#include "gnomon/light.h"
#include "gnomon/options.h"
#include "gnomon/task_scheduler.h"
#include "gnomon/triangle_input.h"

namespace gnomon::testing {

/// What a comparison may tolerate: ties are allowed (never mismatches beyond them), up to
/// this fraction of the compared pixels (tie_policy.h's kMaxTieFraction by default; scenes
/// built to sit on ties, such as a light in a surface's plane, raise it and say why).
struct CompareLimits {
    double maxTieFraction = 0.01;
};

/// Renders `camera` with the module (serial scheduler) and the reference, compares the eye
/// pass and every light's mask, and expects agreement. Returns the module's frame for further
/// checks. `label` names the case in every message.
ModuleFrame expectFrameMatchesReference(const std::string& label, const TriangleInput& triangles,
                                        const Camera& camera, std::span<const Light> lights,
                                        const Options& options = {},
                                        const CompareLimits& limits = {});

/// The same for an already rendered module frame, at the given pixels (row-major indices)
/// only. Messages name sample k as "pixel (k, 0)"; `pixels` maps it back.
void expectPixelsMatchReference(const std::string& label, const TriangleInput& triangles,
                                const Camera& camera, std::span<const Light> lights,
                                const ModuleFrame& module, std::span<const std::uint32_t> pixels,
                                const CompareLimits& limits = {});

/// Pixels worth checking in a large image: every pixel of the rows and columns on either side
/// of each tile boundary (tile edge `tileSize`) near the image centre and corners, plus
/// `randomCount` pixels spread by a fixed-seed generator. Sorted, unique.
std::vector<std::uint32_t> samplePixels(std::uint32_t width, std::uint32_t height,
                                        std::uint32_t tileSize, std::size_t randomCount);

}  // namespace gnomon::testing
