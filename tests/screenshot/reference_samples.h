#pragma once
// The golden-independent half of every case: the brute-force reference (tests/reference) at a
// sparse set of pixels and at hand-picked world points, and checks of what the module traced
// and what the presenter showed against it. Pixels the reference names a tie
// (tests/shadows/tie_policy.h) are left out, as in the shadows tests.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "brute_force_tracer.h"
#include "gnomon/camera.h"
#include "gnomon/light.h"
#include "golden_image.h"
#include "headless_frame.h"
#include "yard_scene.h"

namespace gnomon::screenshot {

/// Every `stride`-th pixel in both directions (from stride / 2), plus the last row and the last
/// column at the same stride: the pixels of partial tiles at the right and bottom edges.
std::vector<Pixel> samplePixels(std::uint32_t width, std::uint32_t height, std::uint32_t stride);

struct Sample {
    Pixel pixel;
    reference::EyeHit eye;
    bool eyeTie = false;
    std::vector<reference::ShadowHit> shadows;  ///< per light
    std::vector<bool> shadowTie;                ///< per light
    /// Decided mask byte of light l (128 background, 0 shadowed, 255 lit); call only when
    /// neither the eye ray nor that shadow is a tie.
    std::uint8_t mask(std::size_t light) const { return reference::maskValue(eye, shadows[light]); }
    /// The same with occluders ignored (shadows off): shadowed only facing away, outside a
    /// spot cone or beyond the light's range.
    std::uint8_t unoccludedMask(std::size_t light) const {
        if (!eye.hit()) return 128;
        const reference::ShadowHit& s = shadows[light];
        return s.facingAway || s.outsideCone || s.outsideRange ? 0 : 255;
    }
};

/// The reference at `pixels`.
std::vector<Sample> referenceSamples(const reference::Triangles& triangles, const Camera& camera,
                                     std::span<const Light> lights, std::span<const Pixel> pixels);

/// What the masks are compared with: the reference's hard shadows, or (shadows off) only its
/// facing and cone tests, every surface facing a light being lit by it.
enum class Occlusion { kTraced, kIgnored };

/// Traced ids and masks of every light equal the reference at every sample that is not a tie.
/// Also asks the samples to include lit, shadowed (kTraced only) and background pixels, so
/// the comparison is not vacuous.
void expectTraceMatches(const std::vector<Sample>& samples, const TracedFrame& frame,
                        Occlusion occlusion = Occlusion::kTraced);

/// The presented image shows exactly the traced colour (the presenter adds nothing).
void expectShowsTraced(const Image& shown, const std::uint8_t* traced, std::uint32_t width,
                       std::uint32_t height);

/// A world point the case knows, by hand geometry, to be lit or shadowed by each light.
struct KnownPoint {
    std::string what;
    glm::vec3 point;
    std::vector<bool> lit;  ///< per light
};

/// Where a known point is seen: its pixel, and the reference's hit there.
struct SeenPoint {
    Pixel pixel;
    Sample reference;
};

/// Finds the pixel of `known` and checks, with the reference, that its ray really hits the
/// surface at that point (within 2 cm) and that the hand-computed light answers hold there
/// (not ties). Test assertions; on failure the returned pixel is still the projection.
SeenPoint locate(const reference::Triangles& triangles, const Camera& camera,
                 std::span<const Light> lights, const KnownPoint& known);

/// The module's mask of every light at a located point is the hand-computed one.
void expectKnownMasks(const TracedFrame& frame, const SeenPoint& seen, const KnownPoint& known);

/// Rec. 709 luma of an 8-bit pixel (sRGB-encoded values, enough to order brightness).
double luma(const Image& image, const Pixel& p);

}  // namespace gnomon::screenshot
