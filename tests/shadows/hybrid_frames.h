#pragma once
// A full Gnomon frame and the hybrid inputs made from it (its own depth output in the
// kRayDistance convention and the geometric normals of its visible triangles), shared by the
// scheduler and hybrid-mode tests.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "gnomon/hybrid.h"
#include "gnomon/shadow_system.h"

namespace gnomon::testing {

/// Everything renderFrame writes for one frame, rows top first.
struct FullFrame {
    RenderResult result;
    FrameStats stats;
    std::vector<std::uint8_t> color;  ///< width * height * 4
    std::vector<float> depth;         ///< width * height
    std::vector<std::uint32_t> ids;   ///< width * height
    std::vector<std::uint8_t> masks;  ///< lights * width * height
};
FullFrame renderFull(ShadowSystem& system, const TriangleInput& triangles, const Camera& camera,
                     std::span<const Light> lights, TaskScheduler& scheduler);

/// Per pixel the unit geometric normal (v1 - v0) x (v2 - v0) of the visible triangle, either
/// side (renderShadowMasks turns it towards the eye); zero on background.
std::vector<glm::vec3> geometricNormals(const TriangleInput& triangles,
                                        std::span<const std::uint32_t> ids);

/// The hybrid input of a frame: its depth (kRayDistance) and, unless null, normals, both rows
/// top first; the views point into `depth` and `normals`.
HybridInput hybridInput(const TriangleInput& triangles, const Camera& camera,
                        std::span<const Light> lights, const std::vector<float>& depth,
                        const std::vector<glm::vec3>* normals);

/// renderShadowMasks into a fresh lights * width * height buffer (rows top first).
std::vector<std::uint8_t> renderMasks(ShadowSystem& system, const HybridInput& input,
                                      TaskScheduler& scheduler, RenderResult* result = nullptr,
                                      FrameStats* stats = nullptr);

}  // namespace gnomon::testing
