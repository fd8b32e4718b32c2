#pragma once
// Do the sides compute the same picture? Embree must agree with Gnomon almost everywhere (both
// are exact ray casts; they differ only where a pixel ray meets a shared edge or a shadow ray
// grazes an occluder within Embree's offset); a 2048^2 shadow map is expected to differ more.

#include <cstdint>
#include <vector>

#include "frame_images.h"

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

/// Pixel-by-pixel: triangle ids and masks of two ray-traced frames.
Agreement compareFrames(const FrameImages& reference, const FrameImages& other);
/// Masks only (the rasteriser has no triangle ids): `mask` is row 0 at the top.
Agreement compareMasks(const FrameImages& reference, const std::vector<std::uint8_t>& mask);

}  // namespace gnomon::bench
