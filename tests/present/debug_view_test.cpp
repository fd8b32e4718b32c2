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

TEST(DebugView, ShadowQueryViewsAskForKindsAndCells) {
    EXPECT_TRUE(outputsFor(DebugView::kQueryKinds).queryKinds);
    EXPECT_TRUE(outputsFor(DebugView::kEarlyOut).queryKinds);
    EXPECT_TRUE(outputsFor(DebugView::kBackFacing).queryKinds);
    EXPECT_TRUE(outputsFor(DebugView::kCellOccupancy).queryKinds);
    EXPECT_TRUE(outputsFor(DebugView::kCellOccupancy).cellRefs);
    EXPECT_FALSE(outputsFor(DebugView::kQueryKinds).cellRefs);
    EXPECT_FALSE(outputsFor(DebugView::kEyeTiles).queryKinds);
    EXPECT_FALSE(outputsFor(DebugView::kColor).queryKinds);
    EXPECT_TRUE(perLightView(DebugView::kMask));
    EXPECT_FALSE(perLightView(DebugView::kEyeTiles));
}

TEST(DebugView, EveryQueryKindHasItsOwnColour) {
    std::set<std::vector<std::uint8_t>> colours;
    for (int k = 0; k < gnomon::kShadowQueryKindCount; ++k) {
        std::uint8_t rgb[3];
        queryKindColor(static_cast<std::uint8_t>(k), rgb);
        colours.insert({rgb[0], rgb[1], rgb[2]});
    }
    EXPECT_EQ(colours.size(), std::size_t(gnomon::kShadowQueryKindCount));
    std::uint8_t background[3];
    queryKindColor(0, background);
    EXPECT_EQ(background[2], kBackground[2]);
}

TEST(DebugView, HighlightShowsOneKind) {
    using K = gnomon::ShadowQueryKind;
    const std::vector<std::uint8_t> kinds = {
        std::uint8_t(K::kBackground), std::uint8_t(K::kEarlyLit), std::uint8_t(K::kTracedLit)};
    std::vector<std::uint8_t> rgba(kinds.size() * 4);
    highlightKindToRgba(kinds.data(), std::uint8_t(K::kEarlyLit), kinds.size(), rgba.data());
    std::uint8_t early[3];
    queryKindColor(std::uint8_t(K::kEarlyLit), early);
    EXPECT_EQ(rgba[0], kBackground[0]);
    EXPECT_EQ(rgba[4], early[0]);
    EXPECT_EQ(rgba[5], early[1]);
    EXPECT_EQ(rgba[8], rgba[9]);  // the others: grey
    EXPECT_EQ(rgba[9], rgba[10]);
}

TEST(DebugView, HeatRunsBlackRedYellowWhite) {
    std::uint8_t c[3];
    heatColor(0.0f, c);
    EXPECT_EQ(c[0] + c[1] + c[2], 0);
    heatColor(1.0f / 3.0f, c);
    EXPECT_EQ(c[0], 255);
    EXPECT_EQ(c[1], 0);
    heatColor(2.0f / 3.0f, c);
    EXPECT_EQ(c[0], 255);
    EXPECT_EQ(c[1], 255);
    EXPECT_EQ(c[2], 0);
    heatColor(1.0f, c);
    EXPECT_EQ(c[2], 255);
    heatColor(std::nanf(""), c);
    EXPECT_EQ(c[0], 0);
}

TEST(DebugView, CellOccupancyScalesToTheLargestLookedUpCell) {
    using K = gnomon::ShadowQueryKind;
    // The largest count (7) belongs to a pixel with no cell (faces away) and must not count.
    const std::vector<std::uint8_t> kinds = {
        std::uint8_t(K::kTracedShadowed), std::uint8_t(K::kEarlyLit), std::uint8_t(K::kFacesAway),
        std::uint8_t(K::kBackground)};
    const std::vector<std::uint16_t> refs = {3, 0, 7, 0};
    std::vector<std::uint8_t> rgba(kinds.size() * 4);
    EXPECT_EQ(cellRefsToRgba(refs.data(), kinds.data(), kinds.size(), rgba.data()), 3u);
    std::uint8_t top[3];
    heatColor(1.0f, top);
    EXPECT_EQ(rgba[0], top[0]);
    EXPECT_EQ(rgba[2], top[2]);
    EXPECT_GT(rgba[4], 0);  // an empty cell is not black
    EXPECT_EQ(rgba[8], rgba[9]);
    EXPECT_EQ(rgba[12], kBackground[0]);
}

TEST(DebugView, EyeTilesPaintEachTilesCount) {
    // 2 x 1 tiles of 2 px over a 3 x 2 image (the second tile is cut).
    const std::vector<std::uint32_t> tiles = {0, 15};
    std::vector<std::uint8_t> rgba(3 * 2 * 4);
    EXPECT_EQ(eyeTilesToRgba(tiles.data(), tiles.size(), 2, 2, 3, 2, rgba.data()), 15u);
    std::uint8_t top[3];
    heatColor(1.0f, top);
    // Pixel (2, 1) is inside tile 1, off its border row/column (x % 2 == 0 is a border).
    EXPECT_EQ(rgba[4 * (1 * 3 + 1) + 0], 0);           // tile 0: count 0 is black
    EXPECT_EQ(rgba[4 * (1 * 3 + 2) + 0], top[0] / 2);  // tile 1, on its left border
}

}  // namespace
}  // namespace gnomon::walkthrough
