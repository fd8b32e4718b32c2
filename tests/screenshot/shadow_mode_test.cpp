// Shadows off and hard under one point light straight above the box (soft shadows from an
// area light there: soft_shadow_test.cpp).
//
// The light at (0, 5, 0) throws the box's shadow onto the ground as the square
// |x|, |z| < 0.5 * 5/3 = 0.83 (its top face decides: the bottom face's square, 0.625, is
// inside it).

#include <vector>

#include <gtest/gtest.h>

#include "yard_case.h"

namespace gnomon::screenshot {
namespace {

std::vector<Light> lampAbove() {
    Light light;
    light.type = LightType::kPoint;
    light.position = {0.0f, 5.0f, 0.0f};
    light.color = {1.0f, 0.95f, 0.85f};
    return {light};
}

// 0.4 m inside the shadow's edge; 0.6 and 0.8 m outside it; the top face, facing the light.
const std::vector<KnownPoint>& boxPoints() {
    static const std::vector<KnownPoint> points = {
        {"ground under the box", {0.3f, 0.0f, 0.4f}, {false}},
        {"ground right of the shadow", {1.5f, 0.0f, 0.5f}, {true}},
        {"ground left of the shadow", {-1.6f, 0.0f, 1.5f}, {true}},
        {"top of the box", {0.1f, 2.0f, 0.2f}, {true}},
    };
    return points;
}

Options withShadows(ShadowMode mode) {
    Options options;
    options.shadows = mode;
    return options;
}

TEST(Screenshot, ShadowsOff) {
    const std::vector<Light> lights = lampAbove();
    const YardRun run = runYardCase(boxYard(), lights, withShadows(ShadowMode::kOff), boxPoints());
    // No shadow under the box: the ground there is about as bright as beside it (N.L differs
    // by 3%).
    const double under = luma(run.shown, run.at(0)), beside = luma(run.shown, run.at(1));
    EXPECT_GT(under, 0.9 * beside) << "with shadows off the ground under the box is lit";
    expectMatchesGolden("shadows_off", run.shown);
}

TEST(Screenshot, ShadowsHard) {
    const std::vector<Light> lights = lampAbove();
    const YardRun run = runYardCase(boxYard(), lights, withShadows(ShadowMode::kHard), boxPoints());
    // Ambient only (0.08) under the box against 0.08 + N.L beside it.
    expectBrighter(run, 1, 0, 2.0);
    expectBrighter(run, 2, 0, 2.0);
    expectMatchesGolden("shadows_hard", run.shown);
}

}  // namespace
}  // namespace gnomon::screenshot
