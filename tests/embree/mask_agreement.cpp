#include "mask_agreement.h"

namespace gnomon::reference {
namespace {
constexpr std::uint8_t kBackground = 128;
}

MaskAgreement& MaskAgreement::operator+=(const MaskAgreement& o) {
    compared += o.compared;
    inBand += o.inBand;
    differ += o.differ;
    awayDiffer += o.awayDiffer;
    return *this;
}

bool inEdgeBand(std::span<const std::uint8_t> mask, std::uint32_t width, std::uint32_t height,
                std::uint32_t x, std::uint32_t y) {
    const std::uint8_t v = mask[std::size_t(y) * width + x];
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            const std::int64_t nx = std::int64_t(x) + dx, ny = std::int64_t(y) + dy;
            if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
            if (mask[std::size_t(ny) * width + std::size_t(nx)] != v) return true;
        }
    }
    return false;
}

MaskAgreement compareMasks(std::span<const std::uint8_t> reference,
                           std::span<const std::uint8_t> mask, std::uint32_t width,
                           std::uint32_t height, std::span<const std::uint8_t> alsoSurface) {
    MaskAgreement a;
    const std::size_t n = std::size_t(width) * height;
    if (reference.size() < n || mask.size() < n || (!alsoSurface.empty() && alsoSurface.size() < n))
        return a;
    for (std::uint32_t y = 0; y < height; ++y) {
        for (std::uint32_t x = 0; x < width; ++x) {
            const std::size_t o = std::size_t(y) * width + x;
            if (reference[o] == kBackground || mask[o] == kBackground) continue;
            if (!alsoSurface.empty() && alsoSurface[o] == 0) continue;
            ++a.compared;
            const bool band = inEdgeBand(reference, width, height, x, y);
            a.inBand += band;
            if (reference[o] != mask[o]) {
                ++a.differ;
                a.awayDiffer += !band;
            }
        }
    }
    return a;
}

}  // namespace gnomon::reference
