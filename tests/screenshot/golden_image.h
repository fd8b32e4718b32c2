#pragma once
// Golden images: a case's read-back compared with tests/golden/NAME.png under one stated
// metric. On a mismatch (or a missing golden) the actual image and a diff image are written to
// the build tree's screenshot-out/ and the case fails naming both files. Goldens are rewritten
// only when GNOMON_UPDATE_GOLDENS=1 is set (scripts/update-goldens.sh sets it), never by a
// normal run.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace gnomon::screenshot {

/// RGBA8, row 0 at the top (what Presenter::readPixels returns and PNG files hold).
struct Image {
    std::uint32_t width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
    const std::uint8_t* pixel(std::uint32_t x, std::uint32_t y) const {
        return rgba.data() + 4 * (std::size_t(y) * width + x);
    }
};

/// The metric. A pixel differs when any channel (R, G, B or A) is more than kChannelTolerance
/// away from the golden's; an image matches when the sizes agree and at most kMaxDifferingShare
/// of its pixels differ. The tolerance absorbs llvmpipe rasterisation and Dear ImGui font
/// anti-aliasing across Mesa versions; the share (64 pixels of 320 x 200) lets a few shadow-edge
/// pixels flip on a CPU whose float rounding differs, and no more: a shadow edge moved by
/// one pixel along its length already exceeds it.
inline constexpr int kChannelTolerance = 16;
inline constexpr double kMaxDifferingShare = 0.001;

struct Comparison {
    bool sameSize = false;
    std::size_t pixels = 0;
    std::size_t differing = 0;  ///< pixels over kChannelTolerance
    int maxDifference = 0;      ///< largest channel difference anywhere, 0..255
    double share() const { return pixels ? double(differing) / double(pixels) : 1.0; }
    bool matches() const { return sameSize && share() <= kMaxDifferingShare; }
};
Comparison compareImages(const Image& actual, const Image& golden);

/// For inspection: pixels within tolerance as the actual image at a quarter of its brightness
/// in grey, differing ones in red, brighter the larger the difference (at least 128).
Image diffImage(const Image& actual, const Image& golden);

/// Empty (width 0) when the file is missing or not a PNG.
Image readPng(const std::filesystem::path& path);
/// "" on success, else one line naming the file.
std::string writePng(const std::filesystem::path& path, const Image& image);

std::filesystem::path goldenPath(const std::string& name);
/// screenshot-out/ in the build tree.
std::filesystem::path outputDir();
/// GNOMON_UPDATE_GOLDENS=1 in the environment.
bool updatingGoldens();

/// The golden check of a case (gtest assertions). Normal run: compares with goldenPath(name);
/// on failure writes outputDir()/NAME_actual.png and NAME_diff.png (only the actual image if
/// the golden is missing) and fails naming them and the counts. Update mode: writes the golden,
/// unless the case has already failed its own checks (a wrong image must not become golden).
void expectMatchesGolden(const std::string& name, const Image& actual);

}  // namespace gnomon::screenshot
