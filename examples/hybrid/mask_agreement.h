#pragma once
// How far two sets of shadow masks of one view agree (FrameOutput::masks values: 255 lit,
// 0 shadowed, 128 background), overall and away from where two rasterizers legitimately
// differ: mask edges and depth discontinuities, where a pixel centre falls on one side of an
// edge for one of them and on the other side for the other.

#include <cstddef>
#include <cstdint>

namespace gnomon::example {

struct MaskAgreement {
    std::uint64_t surfacePairs = 0;  ///< pixel-light pairs that are surface in both
    std::uint64_t disagree = 0;      ///< of those, lit in one and shadowed in the other
    std::uint64_t awayPairs = 0;     ///< surface pairs outside the band
    std::uint64_t disagreeAway = 0;  ///< disagreements outside the band
    /// Of those: lit in the reference, shadowed in the other (the other's surface, or one
    /// touching it, shadowing a point the reference sees lit); the rest are the other way round.
    std::uint64_t darkerAway = 0;
    std::uint64_t coverage = 0;  ///< pairs that are background in exactly one
    double share() const { return surfacePairs ? double(disagree) / double(surfacePairs) : 0.0; }
    double shareAway() const { return awayPairs ? double(disagreeAway) / double(awayPairs) : 0.0; }
};

/// A pixel is a depth discontinuity or crease when the inverse depth (affine in the image
/// across a plane, so its second difference vanishes there) breaks by more than this fraction
/// along a row, column or diagonal through it, or when it borders the background.
inline constexpr double kDepthBreak = 1e-3;

/// Compares `lights` masks of width x height pixels, rows top first. The band is every pixel
/// whose 3 x 3 neighbourhood holds another `reference` mask value (a mask edge, or the edge of
/// the background) or a depth discontinuity or crease of `referenceDepth` (distance per pixel,
/// +inf on background).
MaskAgreement compareMasks(const std::uint8_t* reference, const std::uint8_t* other,
                           const float* referenceDepth, std::uint32_t width, std::uint32_t height,
                           std::size_t lights);

}  // namespace gnomon::example
