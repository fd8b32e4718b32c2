#pragma once
// Do the sides compute the same picture? Embree must agree with Gnomon almost everywhere (both
// are exact ray casts; they differ only where a pixel ray meets a shared edge or a shadow ray
// grazes an occluder within Embree's offset); a 2048^2 shadow map is expected to differ more.

#include <cstdint>
#include <string>
#include <vector>

#include "frame_images.h"
#include "gnomon/task_scheduler.h"
#include "mask_agreement.h"
#include "scenes.h"

namespace gnomon::bench {

struct Agreement {
    bool measured = false;
    std::uint64_t pixels = 0;
    std::uint64_t triangleDiffers = 0;  ///< visible triangle id differs (Embree only)
    /// Of those, pixels whose two hits lie at the same distance (relative 1e-4): ties on a
    /// shared edge or between coplanar triangles, where either answer is right.
    std::uint64_t triangleTies = 0;
    std::uint64_t maskDiffers = 0;    ///< shadow mask value differs
    std::uint64_t eitherDiffers = 0;  ///< id or mask differs
    double percent() const { return pixels ? 100.0 * double(eitherDiffers) / double(pixels) : 0.0; }
};

/// How far each mask is from the exact answer: the Embree reference of tests/embree (Embree 3
/// with Gnomon's semantics: closed meshes front-face culled, the own triangle excluded) casting
/// the shadow query from Gnomon's visible points. Compared on pixels that are surface in both;
/// "away" counts the disagreements outside the one-pixel band around the reference's shadow
/// edges, where no resolution or rounding difference can explain them.
struct ReferenceAgreement {
    bool measured = false;
    std::string error;                ///< why it was not measured, if it was not
    reference::MaskAgreement gnomon;  ///< Gnomon's exact mask
    bool llvmpipeMeasured = false;
    reference::MaskAgreement llvmpipe;  ///< the 2048^2 cube shadow map's mask
};

/// `llvmpipeMask` (row 0 at the top) may be null when llvmpipe did not run.
ReferenceAgreement compareWithReference(const BenchScene& scene, const FrameImages& gnomon,
                                        const std::vector<std::uint8_t>* llvmpipeMask,
                                        gnomon::TaskScheduler& scheduler, unsigned buildThreads);

/// Pixel-by-pixel: triangle ids and masks of two ray-traced frames.
Agreement compareFrames(const FrameImages& reference, const FrameImages& other);
/// Masks only (the rasteriser has no triangle ids): `mask` is row 0 at the top.
Agreement compareMasks(const FrameImages& reference, const std::vector<std::uint8_t>& mask);

}  // namespace gnomon::bench
