// An open mesh, and a window whose size is no multiple of the 64-pixel eye tile.

#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "yard_case.h"

namespace gnomon::screenshot {
namespace {

Light lampAbove() {
    Light light;
    light.position = {0.0f, 5.0f, 0.0f};
    light.color = {1.0f, 0.95f, 0.85f};
    return light;
}

TEST(Screenshot, OpenMesh) {
    // The tent's front faces point down, away from the eye and the light: the eye sees and the
    // light lights its back faces (open meshes are two-sided), and it shadows the ground. From
    // (0, 5, 0) its ridge (y = 2, x in [-1, 1]) lands at |x| < 1.67, z = 0 and its eaves
    // (y = 1.2, z = +-1) at |x|, |z| < 1.32; at z = 0.5 the shadow reaches x = 1.53.
    const std::vector<Light> lights = {lampAbove()};
    const std::vector<KnownPoint> known = {
        {"ground under the tent", {0.3f, 0.0f, 0.5f}, {false}},  // seen under the south eave
        {"ground beside the tent", {2.0f, 0.0f, 0.5f}, {true}},
        {"south slope of the roof", {0.3f, 1.6f, 0.5f}, {true}},  // its back face
    };
    const YardRun run = runYardCase(tentYard(), lights, Options{}, known);
    // The roof is seen, not culled: the depth there is the distance to the roof.
    const Pixel roof = run.at(2);
    const float depth = run.frame.depth[run.frame.index(roof.x, roof.y)];
    EXPECT_NEAR(depth, glm::length(glm::vec3(0.3f, 1.6f, 0.5f) - glm::vec3(0.0f, 6.0f, 7.0f)),
                0.05f);
    expectBrighter(run, 1, 0, 2.0);
    expectMatchesGolden("open_mesh", run.shown);
}

TEST(Screenshot, OddWindowSize) {
    // 203 x 117 = 3 x 1 full 64-pixel tiles plus partial ones of 11 columns and 53 rows. The
    // reference samples include the whole last row and column (every 8th pixel).
    const std::vector<Light> lights = {lampAbove()};
    const std::vector<KnownPoint> known = {
        {"ground under the box", {0.3f, 0.0f, 0.4f}, {false}},
        {"ground right of the shadow", {1.5f, 0.0f, 0.5f}, {true}},
    };
    ASSERT_EQ(Options{}.eyeTileSize, 64u);
    const YardRun run = runYardCase(boxYard(), lights, Options{}, known, 203, 117);
    EXPECT_EQ(run.shown.width, 203u);
    EXPECT_EQ(run.shown.height, 117u);
    expectBrighter(run, 1, 0, 2.0);
    expectMatchesGolden("odd_size_203x117", run.shown);
}

}  // namespace
}  // namespace gnomon::screenshot
