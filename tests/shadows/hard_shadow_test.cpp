// Test 2: the hard-shadow masks of point and spot lights equal the brute-force reference for
// every pixel where both see the same surface; mismatches only at reference ties. The scenes
// include a light inside a closed room, grazing lights, and a light at the corner of its cube.

#include <string>

#include <gtest/gtest.h>

#include "frame_compare.h"
#include "test_scenes.h"
#ifdef GNOMON_TESTS_HAVE_ENGINE
#include "asset_scenes.h"
#endif

namespace gnomon::testing {
namespace {

class HardShadowMasks : public ::testing::TestWithParam<std::string> {};

TEST_P(HardShadowMasks, MatchesReference) {
    // 160 x 120: neither a multiple of the 64 px tile nor of the coarse option sets' tiles.
    expectMasksMatchReference(generatedScene(GetParam()), 160, 120);
}

INSTANTIATE_TEST_SUITE_P(Generated, HardShadowMasks, ::testing::ValuesIn(generatedSceneNames()),
                         [](const auto& info) { return info.param; });

#ifdef GNOMON_TESTS_HAVE_ENGINE
TEST(HardShadowAssets, Courtyard) {
    std::string why;
    const auto scene = courtyardScene(why);
    if (!scene) GTEST_SKIP() << why;
    expectMasksMatchReference(*scene, 160, 100);
}

TEST(HardShadowAssets, StanfordBunny) {
    std::string why;
    const auto scene = bunnyScene(why);
    if (!scene) GTEST_SKIP() << why;
    expectMasksMatchReference(*scene, 96, 96);
}
#endif

}  // namespace
}  // namespace gnomon::testing
