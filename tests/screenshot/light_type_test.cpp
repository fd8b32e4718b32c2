// Each light type over the box yard, and several lights at once. The point light is the
// ShadowsHard case (shadow_mode_test.cpp).

#include <vector>

#include <gtest/gtest.h>

#include "yard_case.h"

namespace gnomon::screenshot {
namespace {

Options hard() {
    Options options;
    options.shadows = ShadowMode::kHard;
    return options;
}

TEST(Screenshot, SpotLight) {
    // Straight down from (0, 5, 0), 60 degree cone: it reaches the ground within radius
    // 5 tan 30 = 2.89; the box's shadow is the square |x|, |z| < 0.83 as for the point light.
    Light spot;
    spot.type = LightType::kSpot;
    spot.position = {0.0f, 5.0f, 0.0f};
    spot.direction = {0.0f, -1.0f, 0.0f};
    spot.coneAngleDegrees = 60.0f;
    spot.color = {1.0f, 0.9f, 0.7f};
    const std::vector<Light> lights = {spot};
    const std::vector<KnownPoint> known = {
        {"ground under the box", {0.3f, 0.0f, 0.4f}, {false}},
        {"ground in the cone", {1.5f, 0.0f, 0.5f}, {true}},         // 17 degrees off the axis
        {"ground outside the cone", {3.3f, 0.0f, 1.2f}, {false}},   // 35 degrees
        {"ground in the cone, left", {-2.0f, 0.0f, 0.5f}, {true}},  // 22 degrees
    };
    const YardRun run = runYardCase(boxYard(), lights, hard(), known);
    expectBrighter(run, 1, 0, 2.0);
    expectBrighter(run, 1, 2, 2.0);
    expectBrighter(run, 3, 2, 2.0);
    expectMatchesGolden("spot_light", run.shown);
}

TEST(Screenshot, DirectionalLight) {
    // Travelling along (-1, -2, -0.6): a point at height y lands y/2 towards -x and 0.3 y
    // towards -z. The box's top face lands on x in [-1.5, -0.5], z in [-1.1, -0.1], its bottom
    // face on x in [-1, 0], z in [-0.8, 0.2]; the shadow is their hull. The ground under the
    // box's +x half is lit: its ray to the sun leaves at x = 0.8 > 0.5 at the box's bottom.
    Light sun;
    sun.type = LightType::kDirectional;
    sun.direction = {-1.0f, -2.0f, -0.6f};
    sun.color = {1.0f, 0.93f, 0.8f};
    const std::vector<Light> lights = {sun};
    const std::vector<KnownPoint> known = {
        {"ground in the top face's shadow", {-1.0f, 0.0f, -0.5f}, {false}},
        {"ground under the box, lit past it", {0.3f, 0.0f, 0.2f}, {true}},
        {"ground left of the shadow", {-1.3f, 0.0f, 0.6f}, {true}},
        {"ground in the bottom face's shadow", {-0.5f, 0.0f, -0.2f}, {false}},
    };
    const YardRun run = runYardCase(boxYard(), lights, hard(), known);
    expectBrighter(run, 1, 0, 2.0);
    expectBrighter(run, 2, 3, 2.0);
    expectMatchesGolden("directional_light", run.shown);
}

TEST(Screenshot, SeveralLights) {
    // A warm light at (-3, 5, 0) and a cold one at (3, 5, 0). From the warm one, the box's
    // shadow is the hull of its bottom face's square x in [0.13, 1.38], |z| < 0.63 and its top
    // face's x in [1.17, 2.83], |z| < 0.83: the ground at x = 1.6 is in it, x = 0 is not
    // (0.13 clear). The cold light mirrors that in x.
    Light warm;
    warm.position = {-3.0f, 5.0f, 0.0f};
    warm.color = {0.9f, 0.35f, 0.15f};
    Light cold = warm;
    cold.position = {3.0f, 5.0f, 0.0f};
    cold.color = {0.15f, 0.35f, 0.9f};
    const std::vector<Light> lights = {warm, cold};
    const std::vector<KnownPoint> known = {
        {"ground in the warm light's shadow", {1.6f, 0.0f, 0.0f}, {false, true}},
        {"ground in the cold light's shadow", {-1.6f, 0.0f, 0.0f}, {true, false}},
        {"ground under the box, in neither", {0.0f, 0.0f, 0.3f}, {true, true}},
        {"ground in front, in neither", {0.5f, 0.0f, 2.5f}, {true, true}},
    };
    const YardRun run = runYardCase(boxYard(), lights, hard(), known);
    // The screenshot: only the cold light reaches the first point, only the warm one the
    // second.
    const std::uint8_t* coldOnly = run.shown.pixel(run.at(0).x, run.at(0).y);
    const std::uint8_t* warmOnly = run.shown.pixel(run.at(1).x, run.at(1).y);
    EXPECT_GT(coldOnly[2], coldOnly[0] + 40) << "blue over red where only the cold light shines";
    EXPECT_GT(warmOnly[0], warmOnly[2] + 40) << "red over blue where only the warm light shines";
    expectBrighter(run, 2, 0, 1.2);
    expectMatchesGolden("several_lights", run.shown);
}

}  // namespace
}  // namespace gnomon::screenshot
