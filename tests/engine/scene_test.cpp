// Scene: local TRS matrices, world matrices through the hierarchy, bounds and instance counts,
// against transforms written out by hand.

#include "gnomon/engine/scene.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

namespace gnomon::engine {
namespace {

void expectVec3Near(const glm::vec3& actual, const glm::vec3& expected) {
    EXPECT_NEAR(actual.x, expected.x, 1e-5f);
    EXPECT_NEAR(actual.y, expected.y, 1e-5f);
    EXPECT_NEAR(actual.z, expected.z, 1e-5f);
}

glm::vec3 apply(const glm::mat4& m, const glm::vec3& p) {
    return glm::vec3(m * glm::vec4(p, 1.0f));
}

/// Rotation by `degrees` about +Z as a glTF-style quaternion.
glm::quat rotationZ(float degrees) {
    const float half = glm::radians(degrees) / 2.0f;
    return glm::quat(std::cos(half), 0.0f, 0.0f, std::sin(half));
}

Mesh triangle() {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.indices = {0, 1, 2};
    return m;
}

TEST(SceneTest, LocalMatrixScalesThenRotatesThenTranslates) {
    Node n;
    n.translation = {10, 20, 30};
    n.rotation = rotationZ(90.0f);
    n.scale = {2, 3, 4};
    // (1,1,1) -> scale (2,3,4) -> Rz90 (x,y,z)->(-y,x,z): (-3,2,4) -> + t: (7,22,34).
    expectVec3Near(apply(n.localMatrix(), {1, 1, 1}), {7, 22, 34});
    expectVec3Near(apply(Node{}.localMatrix(), {1, 2, 3}), {1, 2, 3});
}

TEST(SceneTest, WorldMatricesComposeParentFirst) {
    Scene s;
    s.nodes.resize(4);
    s.nodes[0].translation = {0, 0, 5};
    s.nodes[0].children = {1};
    s.nodes[1].rotation = rotationZ(90.0f);
    s.nodes[1].children = {2};
    s.nodes[2].translation = {1, 0, 0};
    s.nodes[3].translation = {9, 9, 9};  // not reachable from a root
    s.roots = {0};
    std::vector<glm::mat4> world(7, glm::mat4(0.0f));  // resized and overwritten
    s.computeWorldMatrices(world);
    ASSERT_EQ(world.size(), 4u);
    // Node 2's origin: (1,0,0) rotated to (0,1,0), then lifted to z = 5.
    expectVec3Near(apply(world[2], {0, 0, 0}), {0, 1, 5});
    // Its (1,0,0): (2,0,0) -> (0,2,0) -> (0,2,5).
    expectVec3Near(apply(world[2], {1, 0, 0}), {0, 2, 5});
    expectVec3Near(apply(world[3], {1, 2, 3}), {1, 2, 3});  // identity
}

TEST(SceneTest, BoundsAndTriangleCountCoverEveryInstance) {
    Scene s;
    s.meshes = {triangle()};
    s.nodes.resize(3);
    s.nodes[0].mesh = 0;
    s.nodes[1].mesh = 0;
    s.nodes[1].translation = {5, 0, 0};
    s.nodes[1].scale = {2, 2, 2};
    s.nodes[2].mesh = 0;  // unreachable: not an instance
    s.roots = {0, 1};
    EXPECT_EQ(s.instancedTriangleCount(), 2u);
    const Bounds b = s.worldBounds();
    ASSERT_FALSE(b.empty);
    expectVec3Near(b.min, {0, 0, 0});
    expectVec3Near(b.max, {7, 2, 0});
    expectVec3Near(b.center(), {3.5f, 1, 0});
    expectVec3Near(b.extent(), {7, 2, 0});
}

TEST(SceneTest, EmptySceneHasEmptyBounds) {
    Scene s;
    EXPECT_TRUE(s.worldBounds().empty);
    EXPECT_EQ(s.instancedTriangleCount(), 0u);
}

TEST(SceneTest, NonFiniteVerticesStayOutOfBounds) {
    Scene s;
    Mesh m = triangle();
    m.positions[1] = {NAN, 0, 0};
    s.meshes = {m};
    s.nodes.resize(1);
    s.nodes[0].mesh = 0;
    s.roots = {0};
    const Bounds b = s.worldBounds();
    expectVec3Near(b.min, {0, 0, 0});
    expectVec3Near(b.max, {0, 1, 0});
}

TEST(SceneTest, HandBuiltCyclesAndBadIndicesDoNotLoopOrCrash) {
    Scene s;
    s.meshes = {triangle()};
    s.nodes.resize(2);
    s.nodes[0].children = {1, 7, -3};
    s.nodes[1].children = {0};  // cycle
    s.nodes[1].mesh = 0;
    s.roots = {0, 0, 42};
    std::vector<glm::mat4> world;
    s.computeWorldMatrices(world);
    EXPECT_EQ(world.size(), 2u);
    EXPECT_EQ(s.instancedTriangleCount(), 1u);  // node 1 visited once
}

TEST(SceneTest, BoundsExtend) {
    Bounds b;
    EXPECT_TRUE(b.empty);
    b.extend({1, -2, 3});
    EXPECT_FALSE(b.empty);
    EXPECT_EQ(b.min, glm::vec3(1, -2, 3));
    EXPECT_EQ(b.max, glm::vec3(1, -2, 3));
    b.extend({-1, 5, 0});
    EXPECT_EQ(b.min, glm::vec3(-1, -2, 0));
    EXPECT_EQ(b.max, glm::vec3(1, 5, 3));
}

}  // namespace
}  // namespace gnomon::engine
