#pragma once
// How far a shadow mask is from the reference mask of the same view: disagreements on the
// pixels that are surface in both, split into those in a one-pixel band around the reference's
// shadow edges (where any resolution or rounding difference shows first) and those away from it.

#include <cstdint>
#include <span>

namespace gnomon::reference {

struct MaskAgreement {
    std::uint64_t compared = 0;    ///< pixels that are surface (not 128) in both masks
    std::uint64_t inBand = 0;      ///< of those, pixels in the reference's edge band
    std::uint64_t differ = 0;      ///< compared pixels whose values differ
    std::uint64_t awayDiffer = 0;  ///< of those, pixels outside the band
    double differPercent() const { return compared ? 100.0 * double(differ) / compared : 0.0; }
    double awayPercent() const { return compared ? 100.0 * double(awayDiffer) / compared : 0.0; }
    MaskAgreement& operator+=(const MaskAgreement& o);
};

/// True when any of the 8 neighbours of (x, y) inside the image has a different value.
bool inEdgeBand(std::span<const std::uint8_t> mask, std::uint32_t width, std::uint32_t height,
                std::uint32_t x, std::uint32_t y);

/// Compares `mask` with `reference`, both width * height CONTRACT mask bytes (255 lit, 0
/// shadowed, 128 background), row-major. `alsoSurface` (optional, width * height): only pixels
/// where it is non-zero are compared (e.g. "the reference's own eye ray hits a surface there").
MaskAgreement compareMasks(std::span<const std::uint8_t> reference,
                           std::span<const std::uint8_t> mask, std::uint32_t width,
                           std::uint32_t height, std::span<const std::uint8_t> alsoSurface = {});

}  // namespace gnomon::reference
