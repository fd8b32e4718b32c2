// Test 1: the module's visible triangle and depth equal the brute-force reference pixel for
// pixel; mismatches only at pixels the reference names as ties.

#include <string>

#include <gtest/gtest.h>

#include "frame_compare.h"
#include "test_scenes.h"
#ifdef GNOMON_TESTS_HAVE_ENGINE
#include "asset_scenes.h"
#endif

namespace gnomon::testing {
namespace {

class EyeVisibility : public ::testing::TestWithParam<std::string> {};

TEST_P(EyeVisibility, MatchesReference) {
    // 160 x 120: neither a multiple of the 64 px tile nor of the coarse option sets' tiles.
    expectEyeMatchesReference(generatedScene(GetParam()), 160, 120);
}

INSTANTIATE_TEST_SUITE_P(Generated, EyeVisibility, ::testing::ValuesIn(generatedSceneNames()),
                         [](const auto& info) { return info.param; });

#ifdef GNOMON_TESTS_HAVE_ENGINE
TEST(EyeVisibilityAssets, Courtyard) {
    std::string why;
    const auto scene = courtyardScene(why);
    if (!scene) GTEST_SKIP() << why;
    expectEyeMatchesReference(*scene, 160, 100);
}

TEST(EyeVisibilityAssets, StanfordBunny) {
    std::string why;
    const auto scene = bunnyScene(why);
    if (!scene) GTEST_SKIP() << why;
    expectEyeMatchesReference(*scene, 96, 96);
}
#endif

}  // namespace
}  // namespace gnomon::testing
