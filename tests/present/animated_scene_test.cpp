// The walkthrough plays a scene's glTF animations and deforms its skinned meshes: a small glTF
// written at test time (a box the animation slides, a bar bent by an animated joint) through
// the trace session and through the built courtyard binary; the same scene without its
// animations stands still; gnomon-render --time poses the same scene at a given time.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include "gltf_test_writer.h"
#include "gnomon/engine/scene_loader.h"
#include "run_process.h"
#include "trace_session.h"

namespace gnomon::walkthrough {
namespace {

namespace fs = std::filesystem;
using engine::testing::GltfBuilder;
using nlohmann::json;

int addFloats(GltfBuilder& b, const std::vector<float>& values, const char* type,
              std::size_t count) {
    return b.addAccessor(b.addView(values.data(), values.size() * sizeof(float)),
                         engine::testing::kFloat, count, type);
}

/// Node 0 a 20 m floor at y = 0; node 1 "box" (a 1 m cube) that animation "life" slides from
/// x = -3 to x = 3 over 2 s; node 2 the root joint, node 3 the elbow joint (animated: 0 to 90
/// degrees about Z over 2 s); node 4 a bar skinned to them, 2 m long at x = 1..3, y = 1.
GltfBuilder animatedScene() {
    GltfBuilder b;
    const int floor = b.addVec3({{-10, 0, -10}, {-10, 0, 10}, {10, 0, 10}, {10, 0, -10}});
    const int floorIndices = b.addIndices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3});
    std::vector<glm::vec3> cube;
    std::vector<std::uint16_t> cubeIndices;
    for (int face = 0; face < 6; ++face) {
        const int axis = face / 2;
        const float side = face % 2 == 0 ? 0.5f : -0.5f;
        glm::vec3 n(0.0f), u(0.0f), v(0.0f);
        n[axis] = side * 2.0f;
        u[(axis + 1) % 3] = 1.0f;
        v[(axis + 2) % 3] = side * 2.0f;
        const auto base = static_cast<std::uint16_t>(cube.size());
        const glm::vec3 c = 0.5f * n;
        cube.insert(cube.end(), {c + 0.5f * (-u - v), c + 0.5f * (u - v), c + 0.5f * (u + v),
                                 c + 0.5f * (-u + v)});
        cubeIndices.insert(cubeIndices.end(),
                           {base, std::uint16_t(base + 1), std::uint16_t(base + 2), base,
                            std::uint16_t(base + 2), std::uint16_t(base + 3)});
    }
    const int cubePositions = b.addVec3(cube);
    const int cubeIndexAccessor = b.addIndices(cubeIndices);
    std::vector<glm::vec3> bar;
    std::vector<std::uint8_t> joints;
    std::vector<float> weights;
    for (int k = 0; k < 3; ++k) {
        for (float y : {1.25f, 0.75f}) {
            bar.push_back({1.0f + k, y, 0.0f});
            joints.insert(joints.end(), {0, 1, 0, 0});
            const float w1 = 0.5f * k;
            weights.insert(weights.end(), {1.0f - w1, w1, 0.0f, 0.0f});
        }
    }
    const int barPositions = b.addVec3(bar);
    const int barIndices =
        b.addIndices(std::vector<std::uint16_t>{1, 3, 2, 1, 2, 0, 3, 5, 4, 3, 4, 2});
    const int jointAccessor = b.addAccessor(b.addView(joints.data(), joints.size()),
                                            engine::testing::kUnsignedByte, 6, "VEC4");
    const int weightAccessor = addFloats(b, weights, "VEC4", 6);
    std::vector<float> inverseBind;
    for (const glm::mat4& m : {glm::translate(glm::mat4(1.0f), glm::vec3(-1, -1, 0)),
                               glm::translate(glm::mat4(1.0f), glm::vec3(-2, -1, 0))}) {
        inverseBind.insert(inverseBind.end(), glm::value_ptr(m), glm::value_ptr(m) + 16);
    }
    const int inverseBindAccessor = addFloats(b, inverseBind, "MAT4", 2);

    b.addMesh("floor",
              json::array({{{"attributes", {{"POSITION", floor}}}, {"indices", floorIndices}}}));
    b.addMesh("box", json::array({{{"attributes", {{"POSITION", cubePositions}}},
                                   {"indices", cubeIndexAccessor}}}));
    b.addMesh("bar", json::array({{{"attributes",
                                    {{"POSITION", barPositions},
                                     {"JOINTS_0", jointAccessor},
                                     {"WEIGHTS_0", weightAccessor}}},
                                   {"indices", barIndices}}}));
    b.addNode({{"name", "floor"}, {"mesh", 0}});
    b.addNode({{"name", "box"}, {"mesh", 1}, {"translation", {-3, 0.5, 2}}});
    b.addNode({{"name", "shoulder"}, {"translation", {1, 1, 0}}, {"children", json::array({3})}});
    b.addNode({{"name", "elbow"}, {"translation", {1, 0, 0}}});
    b.addNode({{"name", "bar"}, {"mesh", 2}, {"skin", 0}});
    b.setScene({0, 1, 2, 4});
    b.doc["skins"] = json::array(
        {{{"name", "arm"}, {"joints", {2, 3}}, {"inverseBindMatrices", inverseBindAccessor}}});

    const float h = std::sqrt(0.5f);
    const int times = addFloats(b, {0.0f, 2.0f}, "SCALAR", 2);
    const int slide = addFloats(b, {-3, 0.5f, 2, 3, 0.5f, 2}, "VEC3", 2);
    const int bend = addFloats(b, {0, 0, 0, 1, 0, 0, h, h}, "VEC4", 2);
    b.doc["animations"] = json::array(
        {{{"name", "life"},
          {"samplers", json::array({{{"input", times}, {"output", slide}},
                                    {{"input", times}, {"output", bend}}})},
          {"channels",
           json::array({{{"sampler", 0}, {"target", {{"node", 1}, {"path", "translation"}}}},
                        {{"sampler", 1}, {"target", {{"node", 3}, {"path", "rotation"}}}}})}}});
    return b;
}

class AnimatedScene : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::path(::testing::TempDir()) / (std::string("courtyard_anim_") + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        path_ = dir_ / "animated.glb";
        animatedScene().writeGlb(path_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    fs::path dir_, path_;
};

gnomon::Camera overview() {
    gnomon::Camera c;
    c.eye = {0, 6, 10};
    c.target = {0, 0.5f, 0};
    c.width = 96;
    c.height = 64;
    return c;
}

std::vector<std::uint8_t> image(const TraceSession& s) {
    return {s.image(), s.image() + std::size_t{s.width()} * s.height() * 4};
}

TEST_F(AnimatedScene, TheSessionPlaysTheAnimationsAndSkinsTheBar) {
    engine::LoadResult loaded = engine::loadScene(path_);
    ASSERT_TRUE(loaded.ok) << loaded.error;
    EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
    engine::Scene scene = std::move(loaded.scene);
    ASSERT_EQ(scene.animations.size(), 1u);
    TraceSession session(scene, 2, gnomon::Options{}, [](engine::Scene&, double) {});
    EXPECT_EQ(session.animationCount(), 1u);
    gnomon::Light light;
    light.position = {0, 8, 3};
    engine::FrameTimings timings;
    // Twice at t = 0, so that the compared frames both tone-map from a previous frame.
    ASSERT_TRUE(session.render(0.0, overview(), {&light, 1}, DebugView::kColor, 0, timings).ok());
    ASSERT_TRUE(session.render(0.0, overview(), {&light, 1}, DebugView::kColor, 0, timings).ok());
    const std::vector<std::uint8_t> still = image(session);
    EXPECT_EQ(session.skinnedCount(), 1u);
    ASSERT_TRUE(session.render(1.0, overview(), {&light, 1}, DebugView::kColor, 0, timings).ok());
    EXPECT_NE(image(session), still);
    // Half way: the box at x = 0, the elbow turned 45 degrees.
    EXPECT_NEAR(scene.nodes[1].translation.x, 0.0f, 1e-5f);
    EXPECT_NEAR(glm::angle(scene.nodes[3].rotation), glm::radians(45.0f), 1e-4f);
    EXPECT_GE(timings.animateMs, 0.0);
    EXPECT_GE(timings.skinMs, 0.0);
}

TEST_F(AnimatedScene, WithoutItsAnimationsTheSceneStandsStill) {
    engine::LoadResult loaded = engine::loadScene(path_);
    ASSERT_TRUE(loaded.ok) << loaded.error;
    engine::Scene scene = std::move(loaded.scene);
    scene.animations.clear();
    TraceSession session(scene, 2, gnomon::Options{}, [](engine::Scene&, double) {});
    gnomon::Light light;
    light.position = {0, 8, 3};
    engine::FrameTimings timings;
    ASSERT_TRUE(session.render(0.0, overview(), {&light, 1}, DebugView::kColor, 0, timings).ok());
    ASSERT_TRUE(session.render(0.0, overview(), {&light, 1}, DebugView::kColor, 0, timings).ok());
    const std::vector<std::uint8_t> still = image(session);
    ASSERT_TRUE(session.render(1.0, overview(), {&light, 1}, DebugView::kColor, 0, timings).ok());
    EXPECT_EQ(image(session), still);
    EXPECT_EQ(session.skinnedCount(), 1u);  // skinned in its rest pose all the same
}

TEST_F(AnimatedScene, TheCourtyardBinaryReportsTheAnimatePhase) {
    const fs::path out = dir_ / "frames";
    const demo::test::ProcessResult r = demo::test::runProcess(
        GNOMON_COURTYARD_EXE,
        {"--headless", "--scene", path_.string(), "--frames", "3", "--width", "96", "--height",
         "64", "--threads", "2", "--out", out.string(), "--json"},
        dir_);
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    ASSERT_FALSE(r.outLines().empty());
    const json j = json::parse(r.outLines().back());
    EXPECT_EQ(j["animations"], 1);
    EXPECT_EQ(j["skinned_meshes"], 1);
    EXPECT_EQ(j["animated_props"], 0);  // none of the courtyard's prop names
    for (const char* key : {"animate_ms", "skin_ms", "update_ms", "flatten_ms"}) {
        ASSERT_TRUE(j.contains(key)) << key;
        EXPECT_GE(j[key].get<double>(), 0.0) << key;
    }
    EXPECT_NE(r.out.find("animate "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(", skin "), std::string::npos) << r.out;
}

// The centre pixel's depth in a PFM written by gnomon-render (an odd size: the centre pixel's ray
// is the camera's axis). NaN if unreadable.
double centreDepth(const fs::path& pfm) {
    std::ifstream in(pfm, std::ios::binary);
    std::string magic;
    int width = 0, height = 0;
    double scale = 0.0;
    in >> magic >> width >> height >> scale;
    in.get();  // the one whitespace byte before the data
    if (!in || magic != "Pf" || width <= 0 || height <= 0)
        return std::numeric_limits<double>::quiet_NaN();
    std::vector<float> data(std::size_t(width) * height);
    in.read(reinterpret_cast<char*>(data.data()), std::streamsize(data.size() * sizeof(float)));
    if (!in) return std::numeric_limits<double>::quiet_NaN();
    return data[std::size_t(height / 2) * width + width / 2];  // the centre row either way
}

TEST_F(AnimatedScene, GnomonRenderPosesTheAnimationsAtTime) {
    // Eye (0, 1, 10) looking at (0, 0.5, 2): the axis d = (0, -0.5, -8) meets the box's front
    // face z = 2.5 (box at x = 0 at t = 1: x in [-0.5, 0.5]) at s = 7.5 / 8, y = 0.53; with the
    // box at x = -3 (rest, t = 0) it goes on to the floor y = 0 at s = 2.
    const double axis = std::sqrt(0.25 + 64.0);
    const struct {
        std::vector<std::string> time;
        double depth;
    } cases[] = {{{}, 2.0 * axis},
                 {{"--time", "0"}, 2.0 * axis},
                 {{"--time", "1"}, 7.5 / 8.0 * axis},
                 {{"--time", "3"}, 7.5 / 8.0 * axis}};  // looped on its 2 s duration
    int n = 0;
    for (const auto& c : cases) {
        const fs::path depth = dir_ / ("depth_" + std::to_string(n++) + ".pfm");
        std::vector<std::string> args = {"--scene",  path_.string(), "--width",     "65",
                                         "--height", "49",           "--eye",       "0,1,10",
                                         "--target", "0,0.5,2",      "--out-depth", depth.string()};
        args.insert(args.end(), c.time.begin(), c.time.end());
        const demo::test::ProcessResult r = demo::test::runProcess(GNOMON_RENDER_EXE, args, dir_);
        ASSERT_EQ(r.exitStatus, 0) << r.err;
        EXPECT_NEAR(centreDepth(depth), c.depth, 1e-4 * c.depth)
            << (c.time.empty() ? "no --time" : c.time[1]);
    }
    const demo::test::ProcessResult bad = demo::test::runProcess(
        GNOMON_RENDER_EXE, {"--scene", path_.string(), "--time", "-1"}, dir_);
    EXPECT_NE(bad.exitStatus, 0);
    EXPECT_NE(bad.err.find("--time -1"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace gnomon::walkthrough
