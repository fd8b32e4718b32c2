#include "shade/soft_denoise.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace gnomon::detail {
namespace {

// Spatial falloff: a Gaussian whose sigma is kPenumbraSigma penumbra widths (a ramp blurred by
// a third of its width keeps its shape), in [kMinSigma, kMaxSigma] pixels; kMinSigma where no
// ray was blocked (sigmaPass).
constexpr float kPenumbraSigma = 0.35f;
constexpr float kMinSigma = 0.5f, kMaxSigma = 0.5f * float(kDenoiseRadius);
// A neighbour one pixel away whose surface point is one pixel footprint off this pixel's
// tangent plane gets weight e^-1: a silhouette or a step is many footprints off.
constexpr float kPlaneSigma = 1.0f;
// Normal agreement: (n . n')^kNormalPower (a 30 degree crease weighs 0.1).
constexpr float kNormalPower = 16.0f;

// One separable pass along (dx, dy) = (1, 0) or (0, 1).
float footprintOf(const DenoiseGuide& g, std::size_t p) {
    return std::max(glm::length(g.point[p] - g.eye) * g.pixelSize, 1e-30f);
}

// Per pixel, the filter's sigma in pixels, from its own penumbra estimate; the smallest where
// no ray was blocked. (Taking the mean estimate of the neighbours there instead blurred the lit
// side of contact shadows: 0.7% -> 1.3% error on the blob's, measured.)
void sigmaPass(const DenoiseGuide& g, const float* penumbra, float* sigma,
               TaskScheduler& scheduler) {
    const std::size_t pixels = std::size_t(g.width) * g.height;
    scheduler.parallelFor(pixels, 16384, [&](std::size_t b, std::size_t e, std::uint32_t) {
        for (std::size_t p = b; p < e; ++p)
            sigma[p] = g.normal[p] == glm::vec3(0.0f) || penumbra[p] < 0.0f
                           ? kMinSigma
                           : std::clamp(kPenumbraSigma * penumbra[p] / footprintOf(g, p), kMinSigma,
                                        kMaxSigma);
    });
}

void filterPass(const DenoiseGuide& g, const float* sigmas, const float* in, float* out, int dx,
                int dy, TaskScheduler& scheduler) {
    const int w = int(g.width), h = int(g.height);
    scheduler.parallelFor(std::size_t(h), 8, [&](std::size_t yb, std::size_t ye, std::uint32_t) {
        for (int y = int(yb); y < int(ye); ++y) {
            for (int x = 0; x < w; ++x) {
                const std::size_t p = std::size_t(y) * w + x;
                const glm::vec3 n = g.normal[p];
                if (n == glm::vec3(0.0f)) {
                    out[p] = in[p];
                    continue;
                }
                const glm::vec3 P = g.point[p];
                // World size of one pixel at this point.
                const float footprint = glm::length(P - g.eye) * g.pixelSize;
                const float inv = 1.0f / std::max(footprint * kPlaneSigma, 1e-30f);
                const float sigma = sigmas[p];
                float spatial[kDenoiseRadius + 1];
                for (int i = 1; i <= kDenoiseRadius; ++i)
                    spatial[i] = std::exp(-float(i * i) / (2.0f * sigma * sigma));
                float sum = in[p], weight = 1.0f;
                for (int i = -kDenoiseRadius; i <= kDenoiseRadius; ++i) {
                    if (i == 0) continue;
                    const int qx = x + i * dx, qy = y + i * dy;
                    if (qx < 0 || qy < 0 || qx >= w || qy >= h) continue;
                    const std::size_t q = std::size_t(qy) * w + qx;
                    const glm::vec3 nq = g.normal[q];
                    const float c = glm::dot(n, nq);
                    if (!(c > 0.0f)) continue;  // background (zero normal) or facing apart
                    const float plane =
                        std::fabs(glm::dot(n, g.point[q] - P)) * inv / float(std::abs(i));
                    const float wq =
                        spatial[std::abs(i)] * std::exp(-plane * plane) * std::pow(c, kNormalPower);
                    sum += wq * in[q];
                    weight += wq;
                }
                out[p] = sum / weight;
            }
        }
    });
}

}  // namespace

void accumulateVisibility(const float* raw, float* history, std::size_t pixels,
                          std::uint32_t frames, TaskScheduler& scheduler) {
    const float a = 1.0f / float(std::max(frames, 1u));
    scheduler.parallelFor(pixels, 16384, [&](std::size_t b, std::size_t e, std::uint32_t) {
        if (a == 1.0f) {
            std::copy(raw + b, raw + e, history + b);
            return;
        }
        for (std::size_t p = b; p < e; ++p)
            history[p] += (raw[p] - history[p]) * a;
    });
}

void denoiseVisibility(const DenoiseGuide& guide, const float* penumbra, const float* in,
                       float* tmp, float* sigma, float* out, TaskScheduler& scheduler) {
    sigmaPass(guide, penumbra, sigma, scheduler);
    filterPass(guide, sigma, in, tmp, 1, 0, scheduler);
    filterPass(guide, sigma, tmp, out, 0, 1, scheduler);
}

}  // namespace gnomon::detail
