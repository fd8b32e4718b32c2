// Free flight, against hand-computed poses.

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "fly_camera.h"

namespace gnomon::walkthrough {
namespace {

void expectNear(const glm::vec3& a, const glm::vec3& b, float tolerance = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(FlyCamera, YawZeroLooksDownMinusZWithPlusXToTheRight) {
    FlyCamera fly;
    expectNear(fly.forward(), {0, 0, -1});
    expectNear(fly.right(), {1, 0, 0});
    fly.yawDegrees = 90.0f;
    expectNear(fly.forward(), {1, 0, 0});
    expectNear(fly.right(), {0, 0, 1});
}

TEST(FlyCamera, MovesAtItsSpeedAlongTheView) {
    FlyCamera fly;
    fly.position = {1, 2, 3};
    FlyInput input;
    input.forward = 1.0f;
    fly.update(input, 0.5f);
    expectNear(fly.position, {1, 2, 3 - 0.5f * FlyCamera::kSpeed});
    input = {};
    input.right = -1.0f;  // A: left
    input.fast = true;
    fly.update(input, 0.25f);
    expectNear(fly.position, {1 - 0.25f * FlyCamera::kSpeed * FlyCamera::kFastFactor, 2,
                              3 - 0.5f * FlyCamera::kSpeed});
}

TEST(FlyCamera, DiagonalsAreNoFaster) {
    FlyCamera fly;
    FlyInput input;
    input.forward = 1.0f;
    input.right = 1.0f;
    input.up = 1.0f;
    fly.update(input, 1.0f);
    EXPECT_NEAR(glm::length(fly.position - glm::vec3(0, 1.7f, 0)), FlyCamera::kSpeed, 1e-4f);
}

TEST(FlyCamera, MouseTurnsAndPitchIsClamped) {
    FlyCamera fly;
    FlyInput input;
    input.look = {100.0f, 0.0f};  // right by 100 px
    fly.update(input, 0.0f);
    EXPECT_NEAR(fly.yawDegrees, 100.0f * FlyCamera::kDegreesPerPixel, 1e-4f);
    input.look = {0.0f, -100000.0f};  // far up
    fly.update(input, 0.0f);
    EXPECT_FLOAT_EQ(fly.pitchDegrees, FlyCamera::kMaxPitch);
}

TEST(FlyCamera, LookAtTakesOverAPose) {
    FlyCamera fly;
    fly.lookAt({0, 1, 0}, {1, 2, -1});  // 45 degrees right, up by atan(1 / sqrt 2)
    EXPECT_NEAR(fly.yawDegrees, 45.0f, 1e-4f);
    EXPECT_NEAR(fly.pitchDegrees, 35.26439f, 1e-3f);
    const gnomon::Camera camera = fly.camera(50.0f, 64, 32);
    expectNear(glm::normalize(camera.target - camera.eye), glm::normalize(glm::vec3(1, 1, -1)));
    EXPECT_EQ(camera.fovYDegrees, 50.0f);
}

}  // namespace
}  // namespace gnomon::walkthrough
