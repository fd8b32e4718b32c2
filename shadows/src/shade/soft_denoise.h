#pragma once
// Beyond the paper: two optional treatments of the soft-shadow visible fraction, both off by
// default (Options::softTemporal, Options::softDenoise).
// - Temporal accumulation: while camera, lights and geometry are still, each frame draws new
//   samples (the scramble seed advances) and the running mean over the still frames converges
//   to the exact fraction; any change restarts it, so nothing ghosts.
// - Edge-aware spatial filter: a cross-bilateral blur of the visibility (separable, radius
//   kDenoiseRadius) whose weights fall off with the distance of a neighbour's surface point
//   from this pixel's tangent plane (in units of this pixel's footprint) and with the angle
//   between their normals, so penumbrae are smoothed within a surface and never across a
//   silhouette or a crease. Its width follows the penumbra: a contact shadow a pixel wide
//   stays sharp, a wide penumbra is smoothed over the full radius. (A fixed width of 2
//   pixels tripled the error of 8 rays on a blob's contact shadow, 0.7% -> 2.1%.)

#include <cstddef>
#include <cstdint>

#include <glm/vec3.hpp>

#include "gnomon/task_scheduler.h"

namespace gnomon::detail {

inline constexpr int kDenoiseRadius = 4;

/// Per-pixel guides, row-major, width * height: world point and unit eye-facing normal of the
/// visible surface; a zero normal marks background (never filtered, never a neighbour).
struct DenoiseGuide {
    const glm::vec3* point = nullptr;
    const glm::vec3* normal = nullptr;
    std::uint32_t width = 0, height = 0;
    glm::vec3 eye{0.0f};
    float pixelSize = 1.0f;  ///< image-plane size of a pixel at distance 1
};

/// history = history + (raw - history) / frames (frames >= 1 counts this one; 1 restarts).
void accumulateVisibility(const float* raw, float* history, std::size_t pixels,
                          std::uint32_t frames, TaskScheduler& scheduler);

/// out = the edge-aware filter of `in`; `tmp` and `sigma` are width * height scratch.
/// `penumbra` holds each pixel's estimated penumbra width in world units (negative: unknown,
/// no ray was blocked; such a pixel takes the narrowest filter).
void denoiseVisibility(const DenoiseGuide& guide, const float* penumbra, const float* in,
                       float* tmp, float* sigma, float* out, TaskScheduler& scheduler);

}  // namespace gnomon::detail
