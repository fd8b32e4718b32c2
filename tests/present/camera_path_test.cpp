// The walkthrough path: a Catmull-Rom loop through its waypoints at constant speed, and clear
// of every object of the committed courtyard asset.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

#include <glm/geometric.hpp>

#include "camera_path.h"
#include "gnomon/engine/scene_loader.h"

namespace gnomon::walkthrough {
namespace {

TEST(CatmullRom, EndsAtTheInnerPointsWithCentralDifferenceTangents) {
    const glm::vec3 p0(0, 0, 0), p1(1, 0, 0), p2(2, 1, 0), p3(4, 1, 0);
    const glm::vec3 a = CameraPath::catmullRom(p0, p1, p2, p3, 0.0f);
    const glm::vec3 b = CameraPath::catmullRom(p0, p1, p2, p3, 1.0f);
    EXPECT_FLOAT_EQ(a.x, 1.0f);
    EXPECT_FLOAT_EQ(a.y, 0.0f);
    EXPECT_FLOAT_EQ(b.x, 2.0f);
    EXPECT_FLOAT_EQ(b.y, 1.0f);
    // Hermite form at u = 0.5: (p1 + p2) / 2 + (m1 - m2) / 8 with m1 = (p2 - p0) / 2 = (1, 0.5)
    // and m2 = (p3 - p1) / 2 = (1.5, 0.5): (1.5, 0.5) + (-0.0625, 0) = (1.4375, 0.5).
    const glm::vec3 mid = CameraPath::catmullRom(p0, p1, p2, p3, 0.5f);
    EXPECT_NEAR(mid.x, 1.4375f, 1e-6f);
    EXPECT_NEAR(mid.y, 0.5f, 1e-6f);
}

TEST(CameraPath, PassesThroughEveryWaypointAndLoops) {
    const CameraPath path(courtyardWaypoints(), kWalkSpeed);
    ASSERT_GT(path.period(), 10.0);
    EXPECT_LT(glm::length(path.position(0.0) - courtyardWaypoints()[0]), 1e-3f);
    EXPECT_LT(glm::length(path.position(path.period()) - path.position(0.0)), 1e-3f);
    EXPECT_LT(glm::length(path.position(-path.period() / 3) - path.position(2 * path.period() / 3)),
              1e-3f);
    // Every waypoint is on the curve: the closest of a fine sampling is within a few mm.
    for (const glm::vec3& waypoint : courtyardWaypoints()) {
        float closest = std::numeric_limits<float>::infinity();
        for (double t = 0.0; t < path.period(); t += 0.002)
            closest = std::min(closest, glm::length(path.position(t) - waypoint));
        EXPECT_LT(closest, 0.005f) << waypoint.x << "," << waypoint.y << "," << waypoint.z;
    }
}

TEST(CameraPath, WalksAtConstantSpeed) {
    const CameraPath path(courtyardWaypoints(), kWalkSpeed);
    const double dt = 0.1;
    for (double t = 0.0; t < path.period(); t += dt) {
        const float step = glm::length(path.position(t + dt) - path.position(t));
        // A chord is at most the arc; on this gently curving loop it is within 3% of it.
        EXPECT_LE(step, kWalkSpeed * dt * 1.01) << "t = " << t;
        EXPECT_GE(step, kWalkSpeed * dt * 0.97) << "t = " << t;
    }
}

TEST(CameraPath, CameraLooksAheadAlongThePathAndTowardsTheFocus) {
    const CameraPath path(courtyardWaypoints(), kWalkSpeed);
    const gnomon::Camera camera = path.camera(5.0, 60.0f, 320, 200);
    EXPECT_EQ(camera.width, 320u);
    EXPECT_EQ(camera.height, 200u);
    const glm::vec3 ahead =
        path.position(5.0 + CameraPath::kLookAhead) - glm::vec3(0, CameraPath::kLookDrop, 0);
    EXPECT_LT(glm::length(camera.target - ahead), 1e-6f);
    EXPECT_LT(glm::length(camera.eye - path.position(5.0)), 1e-6f);

    // Half way towards a focus point.
    const glm::vec3 focus(1.0f, 2.0f, 3.0f);
    const CameraPath focused(courtyardWaypoints(), kWalkSpeed, focus, 0.5f);
    const gnomon::Camera pulled = focused.camera(5.0, 60.0f, 320, 200);
    EXPECT_LT(glm::length(pulled.target - 0.5f * (ahead + focus)), 1e-5f);
    EXPECT_LT(glm::length(pulled.eye - camera.eye), 1e-6f);
}

// Distance from p to an axis-aligned box (0 inside).
float boxDistance(const glm::vec3& p, const engine::Bounds& b) {
    const glm::vec3 d = glm::max(glm::max(b.min - p, p - b.max), glm::vec3(0.0f));
    return glm::length(d);
}

TEST(CameraPath, StaysClearOfEveryObjectInTheCourtyard) {
    const engine::LoadResult loaded = engine::loadScene(GNOMON_COURTYARD_ASSET);
    ASSERT_TRUE(loaded.ok) << loaded.error;
    const engine::Scene& scene = loaded.scene;
    std::vector<glm::mat4> world;
    scene.computeWorldMatrices(world);
    // Each instance's world-space box, from its transformed vertices.
    std::vector<engine::Bounds> boxes;
    std::vector<std::string> names;
    for (std::size_t n = 0; n < scene.nodes.size(); ++n) {
        if (scene.nodes[n].mesh < 0) continue;
        engine::Bounds box;
        for (const glm::vec3& p : scene.meshes[std::size_t(scene.nodes[n].mesh)].positions)
            box.extend(glm::vec3(world[n] * glm::vec4(p, 1.0f)));
        boxes.push_back(box);
        names.push_back(scene.nodes[n].name);
    }
    ASSERT_GT(boxes.size(), 40u);
    // Props move (tests: prop_animation_test) by at most 0.6 m upwards: grow boxes by that.
    const float kClearance = 0.3f;
    const float kPropRise = 0.6f;
    const CameraPath path(courtyardWaypoints(), kWalkSpeed);
    float closest = std::numeric_limits<float>::infinity();
    std::string closestName;
    for (double t = 0.0; t < path.period(); t += 0.05) {
        const glm::vec3 eye = path.position(t);
        EXPECT_GT(eye.y, 1.6f);
        EXPECT_LT(eye.y, 2.7f);
        EXPECT_LT(std::abs(eye.x), 18.5f) << "t = " << t;
        EXPECT_LT(std::abs(eye.z), 18.5f) << "t = " << t;
        for (std::size_t i = 0; i < boxes.size(); ++i) {
            engine::Bounds grown = boxes[i];
            grown.max.y += kPropRise;
            const float d = boxDistance(eye, grown);
            if (d < closest) {
                closest = d;
                closestName = names[i];
            }
            ASSERT_GE(d, kClearance) << "t = " << t << " s: eye " << eye.x << "," << eye.y << ","
                                     << eye.z << " is " << d << " m from " << names[i];
        }
    }
    std::cout << "closest approach: " << closest << " m, to " << closestName << "\n";
}

}  // namespace
}  // namespace gnomon::walkthrough
