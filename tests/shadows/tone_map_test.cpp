// The shade kernel's sRGB levels (shade/tone_map.h) against the sRGB curve in double: at most one
// level from the exactly rounded value anywhere in [0, 1], monotone, 0 at black and 255 at white.

#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

#include "shade/tone_map.h"

namespace gnomon::testing {
namespace {

int exactLevel(double x) {
    const double s = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
    return int(std::lround(255.0 * s));
}

int kernelLevel(float x) {
    return int(detail::srgbLevelPlusHalf(x, std::sqrt(std::sqrt(x))));
}

TEST(SrgbLevels, WithinOneLevelOfTheCurveAndMonotone) {
    constexpr int kSamples = 1 << 20;
    int previous = 0, offByOne = 0;
    for (int i = 0; i <= kSamples; ++i) {
        const float x = float(double(i) / kSamples);
        const int level = kernelLevel(x);
        const int exact = exactLevel(double(x));
        ASSERT_LE(std::abs(level - exact), 1) << "x = " << x;
        ASSERT_GE(level, previous) << "x = " << x;
        offByOne += level != exact;
        previous = level;
    }
    EXPECT_EQ(kernelLevel(0.0f), 0);
    EXPECT_EQ(kernelLevel(1.0f), 255);
    // Both sides of the toe, where the two formulas meet.
    EXPECT_LE(std::abs(kernelLevel(0.0031308f) - exactLevel(0.0031308)), 1);
    EXPECT_LE(std::abs(kernelLevel(std::nextafter(0.0031308f, 1.0f)) - exactLevel(0.0031308)), 1);
    // A fit within 0.075 of a level rounds to the exact level except near half-levels.
    EXPECT_LT(double(offByOne) / kSamples, 0.1);
}

}  // namespace
}  // namespace gnomon::testing
