#include "mask_agreement.h"

#include <cmath>
#include <vector>

namespace gnomon::example {
namespace {

constexpr std::uint8_t kBackground = 128;

// Per pixel: a depth discontinuity or crease runs through it (see kDepthBreak).
std::vector<std::uint8_t> depthBreaks(const float* depth, std::uint32_t w, std::uint32_t h) {
    std::vector<std::uint8_t> breaks(std::size_t(w) * h, 0);
    const int lines[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
    for (std::uint32_t y = 0; y < h; ++y) {
        for (std::uint32_t x = 0; x < w; ++x) {
            const std::size_t c = std::size_t(y) * w + x;
            if (std::isinf(depth[c])) continue;
            const double ic = 1.0 / double(depth[c]);
            bool found = false;
            for (const auto& l : lines) {
                const int ax = int(x) - l[0], ay = int(y) - l[1];
                const int bx = int(x) + l[0], by = int(y) + l[1];
                const bool aIn = ax >= 0 && ay >= 0 && ax < int(w) && ay < int(h);
                const bool bIn = bx >= 0 && by >= 0 && bx < int(w) && by < int(h);
                const float da = aIn ? depth[std::size_t(ay) * w + std::size_t(ax)] : depth[c];
                const float db = bIn ? depth[std::size_t(by) * w + std::size_t(bx)] : depth[c];
                if (std::isinf(da) || std::isinf(db)) {
                    found = true;  // borders the background
                    break;
                }
                if (!aIn || !bIn) continue;
                const double second = 1.0 / double(da) + 1.0 / double(db) - 2.0 * ic;
                if (std::fabs(second) > kDepthBreak * ic) {
                    found = true;
                    break;
                }
            }
            breaks[c] = found;
        }
    }
    return breaks;
}

}  // namespace

MaskAgreement compareMasks(const std::uint8_t* reference, const std::uint8_t* other,
                           const float* depth, std::uint32_t width, std::uint32_t height,
                           std::size_t lights) {
    MaskAgreement a;
    const std::size_t pixels = std::size_t(width) * height;
    const std::vector<std::uint8_t> breaks = depthBreaks(depth, width, height);
    for (std::size_t l = 0; l < lights; ++l) {
        const std::uint8_t* ref = reference + l * pixels;
        const std::uint8_t* got = other + l * pixels;
        for (std::uint32_t y = 0; y < height; ++y) {
            for (std::uint32_t x = 0; x < width; ++x) {
                const std::size_t p = std::size_t(y) * width + x;
                const bool refSurface = ref[p] != kBackground, gotSurface = got[p] != kBackground;
                if (refSurface != gotSurface) ++a.coverage;
                if (!refSurface || !gotSurface) continue;
                ++a.surfacePairs;
                const bool differs = ref[p] != got[p];
                a.disagree += differs;
                bool band = false;
                for (int dy = -1; dy <= 1 && !band; ++dy) {
                    for (int dx = -1; dx <= 1 && !band; ++dx) {
                        const int nx = int(x) + dx, ny = int(y) + dy;
                        if (nx < 0 || ny < 0 || nx >= int(width) || ny >= int(height)) continue;
                        const std::size_t q = std::size_t(ny) * width + std::size_t(nx);
                        band = ref[q] != ref[p] || breaks[q];
                    }
                }
                if (band) continue;
                ++a.awayPairs;
                a.disagreeAway += differs;
                a.darkerAway += differs && ref[p] == 255;
            }
        }
    }
    return a;
}

}  // namespace gnomon::example
