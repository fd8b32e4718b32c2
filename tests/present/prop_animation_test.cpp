// Moving props: bob and spin from time alone, missing nodes counted.

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "prop_animation.h"

namespace gnomon::walkthrough {
namespace {

engine::Scene twoNodes() {
    engine::Scene scene;
    scene.nodes.resize(2);
    scene.nodes[0].name = "ball";
    scene.nodes[0].translation = {1, 2, 3};
    scene.nodes[1].name = "crate";
    scene.roots = {0, 1};
    return scene;
}

TEST(PropAnimator, BobsFromRestUpToItsHeightAndBack) {
    engine::Scene scene = twoNodes();
    PropAnimator animator(scene, {{"ball", 0.5f, 4.0f, 0.0f, 0.0f}});
    EXPECT_EQ(animator.animatedCount(), 1u);
    animator.apply(scene, 0.0);
    EXPECT_FLOAT_EQ(scene.nodes[0].translation.y, 2.0f);
    animator.apply(scene, 2.0);  // half a period: the top
    EXPECT_FLOAT_EQ(scene.nodes[0].translation.y, 2.5f);
    animator.apply(scene, 1.0);  // a quarter: half way
    EXPECT_NEAR(scene.nodes[0].translation.y, 2.25f, 1e-6f);
    EXPECT_FLOAT_EQ(scene.nodes[0].translation.x, 1.0f);
    for (double t = 0.0; t < 8.0; t += 0.1) {
        animator.apply(scene, t);
        EXPECT_GE(scene.nodes[0].translation.y, 2.0f - 1e-6f);
        EXPECT_LE(scene.nodes[0].translation.y, 2.5f + 1e-6f);
    }
}

TEST(PropAnimator, SpinsAboutLocalY) {
    engine::Scene scene = twoNodes();
    PropAnimator animator(scene, {{"crate", 0.0f, 1.0f, 0.0f, 90.0f}});
    animator.apply(scene, 1.0);  // 90 degrees: local +X goes to -Z
    const glm::vec3 x = scene.nodes[1].rotation * glm::vec3(1, 0, 0);
    EXPECT_NEAR(x.x, 0.0f, 1e-5f);
    EXPECT_NEAR(x.z, -1.0f, 1e-5f);
}

TEST(PropAnimator, NamesTheNodesItCannotFind) {
    engine::Scene scene = twoNodes();
    PropAnimator animator(scene,
                          {{"ball", 0.1f, 1.0f, 0.0f, 0.0f}, {"statue", 0.1f, 1.0f, 0.0f, 0.0f}});
    EXPECT_EQ(animator.animatedCount(), 1u);
    ASSERT_EQ(animator.missing().size(), 1u);
    EXPECT_EQ(animator.missing()[0], "statue");
}

TEST(PropAnimator, LeavesNodesTheScenesOwnAnimationsDrive) {
    engine::Scene scene = twoNodes();
    engine::Animation spin;
    engine::AnimationSampler s;
    s.times = {0.0f, 1.0f};
    s.values = {{0, 0, 0, 1}, {0, 1, 0, 0}};
    spin.samplers.push_back(s);
    spin.channels.push_back({0, 1, engine::AnimatedProperty::kRotation});  // the crate
    scene.animations.push_back(spin);
    PropAnimator animator(scene,
                          {{"ball", 0.5f, 4.0f, 0.0f, 0.0f}, {"crate", 0.0f, 1.0f, 0.0f, 90.0f}});
    EXPECT_EQ(animator.animatedCount(), 1u);
    ASSERT_EQ(animator.superseded().size(), 1u);
    EXPECT_EQ(animator.superseded()[0], "crate");
    scene.nodes[1].rotation = glm::quat(0.0f, 0.0f, 1.0f, 0.0f);  // as the animation set it
    animator.apply(scene, 1.0);
    EXPECT_EQ(scene.nodes[1].rotation, glm::quat(0.0f, 0.0f, 1.0f, 0.0f));
}

TEST(PropAnimator, EveryCourtyardMotionRisesAtMostSixtyCentimetres) {
    // camera_path_test grows the asset's boxes by this much for the path's clearance.
    for (const PropMotion& motion : courtyardMotions()) {
        EXPECT_GE(motion.bobHeight, 0.0f) << motion.node;
        EXPECT_LE(motion.bobHeight, 0.6f) << motion.node;
    }
}

}  // namespace
}  // namespace gnomon::walkthrough
