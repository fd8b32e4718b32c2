#include "golden_image.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <system_error>

#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include "gnomon/engine/image_io.h"

namespace gnomon::screenshot {

Comparison compareImages(const Image& actual, const Image& golden) {
    Comparison c;
    c.pixels = std::size_t(actual.width) * actual.height;
    c.sameSize = actual.width == golden.width && actual.height == golden.height &&
                 actual.rgba.size() == golden.rgba.size() && actual.rgba.size() == 4 * c.pixels;
    if (!c.sameSize) {
        c.differing = c.pixels;
        return c;
    }
    for (std::size_t i = 0; i < c.pixels; ++i) {
        int worst = 0;
        for (int k = 0; k < 4; ++k)
            worst = std::max(worst, std::abs(int(actual.rgba[4 * i + k]) - golden.rgba[4 * i + k]));
        c.maxDifference = std::max(c.maxDifference, worst);
        c.differing += worst > kChannelTolerance;
    }
    return c;
}

Image diffImage(const Image& actual, const Image& golden) {
    Image d;
    d.width = actual.width;
    d.height = actual.height;
    d.rgba.assign(actual.rgba.size(), 255);
    const bool comparable = compareImages(actual, golden).sameSize;
    for (std::size_t i = 0; i < actual.rgba.size() / 4; ++i) {
        const std::uint8_t* a = &actual.rgba[4 * i];
        int worst = 256;  // everything differs when the sizes do
        if (comparable) {
            worst = 0;
            for (int k = 0; k < 4; ++k)
                worst = std::max(worst, std::abs(int(a[k]) - golden.rgba[4 * i + k]));
        }
        std::uint8_t* o = &d.rgba[4 * i];
        if (worst > kChannelTolerance) {
            o[0] = std::uint8_t(std::min(255, 128 + worst / 2));
            o[1] = o[2] = 0;
        } else {
            const auto grey = std::uint8_t((int(a[0]) + a[1] + a[2]) / 12);
            o[0] = o[1] = o[2] = grey;
        }
    }
    return d;
}

Image readPng(const std::filesystem::path& path) {
    Image image;
    int w = 0, h = 0, channels = 0;
    stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (data == nullptr) return image;
    image.width = std::uint32_t(w);
    image.height = std::uint32_t(h);
    image.rgba.assign(data, data + std::size_t(w) * h * 4);
    stbi_image_free(data);
    return image;
}

std::string writePng(const std::filesystem::path& path, const Image& image) {
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) return path.parent_path().string() + ": cannot create the directory: " + ec.message();
    return engine::writePng(path, image.rgba.data(), image.width, image.height);
}

std::filesystem::path goldenPath(const std::string& name) {
    return std::filesystem::path(GNOMON_GOLDEN_DIR) / (name + ".png");
}

std::filesystem::path outputDir() {
    return GNOMON_SCREENSHOT_OUT_DIR;
}

bool updatingGoldens() {
    const char* value = std::getenv("GNOMON_UPDATE_GOLDENS");
    return value != nullptr && std::strcmp(value, "1") == 0;
}

void expectMatchesGolden(const std::string& name, const Image& actual) {
    ASSERT_GT(actual.width, 0u) << name << ": nothing was read back";
    const std::filesystem::path golden = goldenPath(name);
    if (updatingGoldens()) {
        if (::testing::Test::HasFailure()) {
            ADD_FAILURE() << name << ": the case failed its own checks, so " << golden
                          << " was NOT updated";
            return;
        }
        const std::string error = writePng(golden, actual);
        EXPECT_TRUE(error.empty()) << error;
        std::cout << "[ golden ] wrote " << golden.string() << " (" << actual.width << "x"
                  << actual.height << "); look at it before committing\n";
        return;
    }

    const std::filesystem::path actualPath = outputDir() / (name + "_actual.png");
    const std::filesystem::path diffPath = outputDir() / (name + "_diff.png");
    std::error_code ec;
    std::filesystem::remove(actualPath, ec);  // a stale file would name a failure that is gone
    std::filesystem::remove(diffPath, ec);
    const Image expected = readPng(golden);
    if (expected.width == 0) {
        const std::string error = writePng(actualPath, actual);
        ADD_FAILURE() << "SCREENSHOT " << name << ": golden " << golden
                      << " is missing or unreadable; actual image written to " << actualPath
                      << (error.empty() ? "" : " (failed: " + error + ")")
                      << ". Review it, then run scripts/update-goldens.sh";
        return;
    }
    const Comparison c = compareImages(actual, expected);
    if (c.matches()) return;
    const std::string actualError = writePng(actualPath, actual);
    const std::string diffError = writePng(diffPath, diffImage(actual, expected));
    std::ostringstream s;
    s << "SCREENSHOT MISMATCH " << name << ": ";
    if (!c.sameSize) {
        s << "size " << actual.width << "x" << actual.height << ", golden " << expected.width << "x"
          << expected.height;
    } else {
        s << c.differing << " of " << c.pixels << " pixels (" << 100.0 * c.share()
          << "%) differ by more than " << kChannelTolerance << " in some channel (allowed "
          << 100.0 * kMaxDifferingShare << "%), largest difference " << c.maxDifference;
    }
    s << "\n  golden: " << golden.string() << "\n  actual: " << actualPath.string()
      << (actualError.empty() ? "" : " (failed: " + actualError + ")")
      << "\n  diff:   " << diffPath.string()
      << (diffError.empty() ? "" : " (failed: " + diffError + ")")
      << "\n  if the change is intended: scripts/update-goldens.sh, then look at the new golden";
    ADD_FAILURE() << s.str();
}

}  // namespace gnomon::screenshot
