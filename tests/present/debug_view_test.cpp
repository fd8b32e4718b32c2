// The debug views' colour mappings, against hand-computed values.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "debug_view.h"
#include "gnomon/frame_output.h"

namespace gnomon::walkthrough {
namespace {

TEST(DebugView, DepthIsBrightNearDarkFarBackgroundBlue) {
    const float inf = std::numeric_limits<float>::infinity();
    const std::vector<float> depth = {1.0f, 3.0f, 7.0f, inf};
    std::vector<std::uint8_t> rgba(depth.size() * 4);
    depthToRgba(depth.data(), depth.size(), rgba.data());
    EXPECT_EQ(rgba[0], 255);  // nearest
    EXPECT_EQ(rgba[8], 40);   // farthest
    // log(1+d) from log 2 to log 8: d = 3 is half way, 255 - 215 / 2 = 147.5 (either rounding).
    EXPECT_NEAR(rgba[4], 147.5, 0.51);
    EXPECT_EQ(rgba[4], rgba[5]);
    EXPECT_EQ(rgba[12], kBackground[0]);
    EXPECT_EQ(rgba[13], kBackground[1]);
    EXPECT_EQ(rgba[14], kBackground[2]);
    for (std::size_t i = 0; i < depth.size(); ++i)
        EXPECT_EQ(rgba[4 * i + 3], 255);
}

TEST(DebugView, MaskKeepsLitAndShadowedAndMarksBackground) {
    const std::vector<std::uint8_t> mask = {255, 0, 128};
    std::vector<std::uint8_t> rgba(mask.size() * 4);
    maskToRgba(mask.data(), mask.size(), rgba.data());
    EXPECT_EQ(rgba[0], 255);
    EXPECT_EQ(rgba[4], 0);
    EXPECT_EQ(rgba[8], kBackground[0]);
    EXPECT_EQ(rgba[10], kBackground[2]);
}

TEST(DebugView, TriangleIdsGetStableDistinctColours) {
    std::set<std::uint32_t> seen;
    for (std::uint32_t id = 0; id < 1000; ++id) {
        std::uint8_t a[3], b[3];
        triangleIdColor(id, a);
        triangleIdColor(id, b);
        EXPECT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]);
        for (int c = 0; c < 3; ++c)
            EXPECT_GE(a[c], 64);  // never the background (its red and green are below 64)
        seen.insert(std::uint32_t(a[0]) << 16 | std::uint32_t(a[1]) << 8 | a[2]);
    }
    EXPECT_GE(seen.size(), 995u);  // a hash into 191^3 colours: a handful of collisions at most
    std::uint8_t none[3];
    triangleIdColor(gnomon::kNoTriangle, none);
    EXPECT_EQ(none[0], kBackground[0]);
    EXPECT_EQ(none[1], kBackground[1]);
    EXPECT_EQ(none[2], kBackground[2]);
}

TEST(DebugView, EachViewAsksOnlyForItsBuffer) {
    EXPECT_FALSE(outputsFor(DebugView::kColor).depth);
    EXPECT_FALSE(outputsFor(DebugView::kColor).masks);
    EXPECT_FALSE(outputsFor(DebugView::kColor).triangleIds);
    EXPECT_TRUE(outputsFor(DebugView::kDepth).depth);
    EXPECT_TRUE(outputsFor(DebugView::kMask).masks);
    EXPECT_TRUE(outputsFor(DebugView::kTriangleId).triangleIds);
    EXPECT_FALSE(outputsFor(DebugView::kTriangleId).depth);
}

}  // namespace
}  // namespace gnomon::walkthrough
