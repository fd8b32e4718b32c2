#include "scene_defaults.h"

#include <unistd.h>

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

namespace gnomon::demo {
namespace {

namespace fs = std::filesystem;

void expectNear(const glm::vec3& a, const glm::vec3& b) {
    EXPECT_NEAR(a.x, b.x, 1e-5f);
    EXPECT_NEAR(a.y, b.y, 1e-5f);
    EXPECT_NEAR(a.z, b.z, 1e-5f);
}

TEST(SceneDefaults, SceneCameraUsesItsNodesWorldTransform) {
    // Parent translated by (10,0,0); child at (1,2,3) turned 90 degrees about +Y, so the
    // camera's -Z (its view direction) becomes world -X: x' = x cos + z sin = -1 for (0,0,-1).
    engine::Scene scene;
    engine::Node parent;
    parent.translation = glm::vec3(10.0f, 0.0f, 0.0f);
    parent.children = {1};
    engine::Node child;
    child.translation = glm::vec3(1.0f, 2.0f, 3.0f);
    child.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    child.camera = 0;
    scene.nodes = {parent, child};
    scene.roots = {0};
    scene.cameras.push_back({"cam", 35.0f, 1});

    gnomon::Camera camera;
    ASSERT_TRUE(sceneCamera(scene, camera));
    expectNear(camera.eye, glm::vec3(11.0f, 2.0f, 3.0f));
    expectNear(glm::normalize(camera.target - camera.eye), glm::vec3(-1.0f, 0.0f, 0.0f));
    expectNear(camera.up, glm::vec3(0.0f, 1.0f, 0.0f));
    EXPECT_EQ(camera.fovYDegrees, 35.0f);
}

TEST(SceneDefaults, NoCameraMeansNoSceneCamera) {
    engine::Scene scene;
    gnomon::Camera camera;
    EXPECT_FALSE(sceneCamera(scene, camera));
}

// Every corner of the bounds must project inside the image and lie in front of the eye.
void expectBoundsInView(const engine::Bounds& b, float fov, std::uint32_t w, std::uint32_t h) {
    const gnomon::Camera c = boundsCamera(b, fov, w, h);
    const glm::vec3 f = glm::normalize(c.target - c.eye);
    const glm::vec3 r = glm::normalize(glm::cross(f, c.up));
    const glm::vec3 u = glm::cross(r, f);
    const float t = std::tan(glm::radians(fov) * 0.5f);
    const float aspect = float(w) / float(h);
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 p((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                          (i & 4) ? b.max.z : b.min.z);
        const glm::vec3 d = p - c.eye;
        const float z = glm::dot(d, f);
        ASSERT_GT(z, 0.0f) << "corner " << i;
        EXPECT_LE(std::abs(glm::dot(d, u) / z), t) << "corner " << i;
        EXPECT_LE(std::abs(glm::dot(d, r) / z), aspect * t) << "corner " << i;
    }
    expectNear(c.target, b.center());
    EXPECT_EQ(c.fovYDegrees, fov);
}

TEST(SceneDefaults, BoundsCameraSeesTheWholeScene) {
    engine::Bounds b;
    b.extend(glm::vec3(-3.0f, 0.0f, 1.0f));
    b.extend(glm::vec3(5.0f, 2.0f, 9.0f));
    expectBoundsInView(b, 60.0f, 1920, 1200);
    expectBoundsInView(b, 60.0f, 400, 1000);  // portrait: the horizontal field is the narrow one
    expectBoundsInView(b, 20.0f, 64, 48);
}

TEST(SceneDefaults, DefaultLightIsInTheTopOfTheBoundsOrAboveAFlatScene) {
    engine::Bounds box;
    box.extend(glm::vec3(0.0f, 0.0f, 0.0f));
    box.extend(glm::vec3(10.0f, 8.0f, 10.0f));
    const gnomon::Light a = defaultLight(box);
    EXPECT_EQ(a.type, gnomon::LightType::kPoint);
    EXPECT_EQ(a.color, glm::vec3(1.0f));
    EXPECT_NEAR(a.position.y, 7.2f, 1e-5f);  // 90% of the height
    EXPECT_GT(a.position.x, 0.0f);
    EXPECT_LT(a.position.x, 10.0f);
    EXPECT_GT(a.position.z, 0.0f);
    EXPECT_LT(a.position.z, 10.0f);

    engine::Bounds flat;
    flat.extend(glm::vec3(-5.0f, 1.0f, -5.0f));
    flat.extend(glm::vec3(5.0f, 1.0f, 5.0f));
    EXPECT_NEAR(defaultLight(flat).position.y, 1.0f + 1.0f, 1e-5f);  // 10% of the width up
}

TEST(SceneDefaults, CameraProblemsAreFound) {
    gnomon::Camera c;
    EXPECT_EQ(cameraProblem(c), "");
    c.target = c.eye;
    EXPECT_NE(cameraProblem(c), "");
    c = gnomon::Camera{};
    c.up = glm::vec3(0.0f, 0.0f, 2.0f);  // parallel to the default view direction (0,0,-1)
    EXPECT_NE(cameraProblem(c), "");
}

TEST(SceneDefaults, DefaultScenePathFallsBackToTheSourceTree) {
    const fs::path root =
        fs::temp_directory_path() / ("gnomon_scene_defaults_" + std::to_string(::getpid()));
    const fs::path source = root / "source";
    const fs::path elsewhere = root / "elsewhere";
    fs::create_directories(source / "assets");
    fs::create_directories(elsewhere);
    std::ofstream(source / kDefaultScene) << "x";
    const fs::path previous = fs::current_path();
    fs::current_path(elsewhere);

    std::vector<fs::path> tried;
    EXPECT_EQ(resolveScenePath("given.obj", source, tried), fs::path("given.obj"));
    EXPECT_EQ(resolveScenePath("", source, tried), source / kDefaultScene);
    EXPECT_EQ(tried.size(), 2u);
    // Found relative to the current directory first.
    fs::create_directories(elsewhere / "assets");
    std::ofstream(elsewhere / kDefaultScene) << "x";
    EXPECT_EQ(resolveScenePath("", source, tried), fs::path(kDefaultScene));

    fs::current_path(previous);
    fs::remove_all(root);
}

}  // namespace
}  // namespace gnomon::demo
