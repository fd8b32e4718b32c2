// glTF node animations: samplers against values worked out by hand (linear, step, cubic spline
// with known tangents, slerp of a 90 degree turn), the clock (clamp, loop), the frame loop
// playing them, and loading from glTF files written at test time, broken ones included.

#include "gnomon/engine/animation.h"

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "gltf_test_writer.h"
#include "gnomon/engine/frame_loop.h"
#include "gnomon/engine/job_system.h"
#include "gnomon/engine/scene.h"
#include "gnomon/engine/scene_loader.h"

namespace gnomon::engine {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::GltfBuilder;

constexpr float kPi = 3.14159265358979f;

void expectVec3Near(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-5f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance) << "x";
    EXPECT_NEAR(actual.y, expected.y, tolerance) << "y";
    EXPECT_NEAR(actual.z, expected.z, tolerance) << "z";
}

/// Two quaternions are the same rotation when they are equal up to sign.
void expectSameRotation(const glm::quat& actual, const glm::quat& expected,
                        float tolerance = 1e-5f) {
    const float sign = glm::dot(actual, expected) < 0.0f ? -1.0f : 1.0f;
    EXPECT_NEAR(actual.w * sign, expected.w, tolerance) << "w";
    EXPECT_NEAR(actual.x * sign, expected.x, tolerance) << "x";
    EXPECT_NEAR(actual.y * sign, expected.y, tolerance) << "y";
    EXPECT_NEAR(actual.z * sign, expected.z, tolerance) << "z";
}

/// Rotation about +Y by `degrees`, as glTF stores it: x, y, z, w.
glm::vec4 aboutY(float degrees) {
    const float half = degrees * kPi / 360.0f;
    return {0.0f, std::sin(half), 0.0f, std::cos(half)};
}

glm::quat quatAboutY(float degrees) {
    const glm::vec4 v = aboutY(degrees);
    return glm::quat(v.w, v.x, v.y, v.z);
}

AnimationSampler sampler(Interpolation interpolation, std::vector<float> times,
                         std::vector<glm::vec4> values) {
    AnimationSampler s;
    s.interpolation = interpolation;
    s.times = std::move(times);
    s.values = std::move(values);
    return s;
}

TEST(AnimationSampler, LinearHitsKeyframesAndInterpolatesBetween) {
    const AnimationSampler s = sampler(Interpolation::kLinear, {1.0f, 2.0f, 4.0f},
                                       {{0, 0, 0, 0}, {10, -2, 4, 0}, {30, -2, 0, 0}});
    expectVec3Near(sampleVec3(s, 1.0f), {0, 0, 0});
    expectVec3Near(sampleVec3(s, 2.0f), {10, -2, 4});
    expectVec3Near(sampleVec3(s, 4.0f), {30, -2, 0});
    expectVec3Near(sampleVec3(s, 1.5f), {5, -1, 2});   // half way through [1, 2]
    expectVec3Near(sampleVec3(s, 3.0f), {20, -2, 2});  // half way through the longer [2, 4]
    expectVec3Near(sampleVec3(s, 3.5f), {25, -2, 1});
    // Outside the keyframes the end values hold.
    expectVec3Near(sampleVec3(s, 0.0f), {0, 0, 0});
    expectVec3Near(sampleVec3(s, 9.0f), {30, -2, 0});
}

TEST(AnimationSampler, StepHoldsEachKeyframeUntilTheNext) {
    const AnimationSampler s = sampler(Interpolation::kStep, {0.0f, 1.0f, 2.0f},
                                       {{1, 0, 0, 0}, {2, 0, 0, 0}, {3, 0, 0, 0}});
    EXPECT_FLOAT_EQ(sampleVec3(s, 0.0f).x, 1.0f);
    EXPECT_FLOAT_EQ(sampleVec3(s, 0.999f).x, 1.0f);
    EXPECT_FLOAT_EQ(sampleVec3(s, 1.0f).x, 2.0f);
    EXPECT_FLOAT_EQ(sampleVec3(s, 1.5f).x, 2.0f);
    EXPECT_FLOAT_EQ(sampleVec3(s, 2.0f).x, 3.0f);
    EXPECT_FLOAT_EQ(sampleVec3(s, 7.0f).x, 3.0f);
}

/// Keyframes at t = 0 and t = 2 with values 0 and 1, out-tangent 3 at the first and
/// in-tangent -1 at the second (units per second); the unused in-tangent of the first and
/// out-tangent of the last are 100 so that reading them would show.
AnimationSampler cubicZeroToOne() {
    return sampler(Interpolation::kCubicSpline, {0.0f, 2.0f},
                   {{100, 0, 0, 0},
                    {0, 0, 0, 0},
                    {3, 0, 0, 0},  // a0, v0, b0
                    {-1, 0, 0, 0},
                    {1, 0, 0, 0},
                    {100, 0, 0, 0}});  // a1, v1, b1
}

TEST(AnimationSampler, CubicSplineScalesTangentsByTheKeyframeInterval) {
    const AnimationSampler s = cubicZeroToOne();
    EXPECT_NEAR(sampleVec3(s, 0.0f).x, 0.0f, 1e-6f);
    EXPECT_NEAR(sampleVec3(s, 2.0f).x, 1.0f, 1e-6f);
    // t = 1, u = 1/2: h00 = 1/2, h10 = 1/8, h01 = 1/2, h11 = -1/8, td = 2:
    // 0 + 2 * 1/8 * 3 + 1/2 * 1 + 2 * (-1/8) * (-1) = 3/4 + 1/2 + 1/4 = 1.5
    // (unscaled tangents would give 1.0).
    EXPECT_NEAR(sampleVec3(s, 1.0f).x, 1.5f, 1e-6f);
    // t = 0.5, u = 1/4: h10 = 9/64, h01 = 5/32, h11 = -3/64:
    // 2 * 9/64 * 3 + 5/32 + 2 * 3/64 = 54/64 + 10/64 + 6/64 = 70/64
    EXPECT_NEAR(sampleVec3(s, 0.5f).x, 70.0f / 64.0f, 1e-6f);
    // The tangents are time derivatives: the slope leaving t = 0 is the out-tangent, 3 / s.
    const float h = 1e-3f;
    EXPECT_NEAR((sampleVec3(s, h).x - sampleVec3(s, 0.0f).x) / h, 3.0f, 1e-2f);
    EXPECT_NEAR((sampleVec3(s, 2.0f).x - sampleVec3(s, 2.0f - h).x) / h, -1.0f, 1e-2f);
    // Held outside.
    EXPECT_NEAR(sampleVec3(s, -1.0f).x, 0.0f, 1e-6f);
    EXPECT_NEAR(sampleVec3(s, 3.0f).x, 1.0f, 1e-6f);
}

TEST(AnimationSampler, SlerpOfANinetyDegreeTurnAtHalfTimeIsFortyFiveDegrees) {
    const AnimationSampler s =
        sampler(Interpolation::kLinear, {0.0f, 1.0f}, {aboutY(0.0f), aboutY(90.0f)});
    const glm::quat half = sampleRotation(s, 0.5f);
    expectSameRotation(half, quatAboutY(45.0f));
    // +X turned 45 degrees about +Y: (cos 45, 0, -sin 45).
    expectVec3Near(half * glm::vec3(1, 0, 0), {std::sqrt(0.5f), 0.0f, -std::sqrt(0.5f)});
    // Constant angular speed: a quarter of the time is a quarter of the angle (22.5 degrees;
    // normalised lerp would give 21.6).
    expectSameRotation(sampleRotation(s, 0.25f), quatAboutY(22.5f));
    EXPECT_NEAR(glm::length(sampleRotation(s, 0.3f)), 1.0f, 1e-6f);
}

TEST(AnimationSampler, SlerpTakesTheShorterArc) {
    // -q is the same 90 degree rotation as q; the long way round would pass through 180 + 45.
    const AnimationSampler s =
        sampler(Interpolation::kLinear, {0.0f, 1.0f}, {aboutY(0.0f), -aboutY(90.0f)});
    expectSameRotation(sampleRotation(s, 0.5f), quatAboutY(45.0f));
    // Between 350 and 10 degrees the short way passes through 0, not 180.
    const AnimationSampler wrap =
        sampler(Interpolation::kLinear, {0.0f, 1.0f}, {aboutY(350.0f), aboutY(10.0f)});
    expectSameRotation(sampleRotation(wrap, 0.5f), quatAboutY(0.0f));
}

TEST(AnimationSampler, CubicSplineRotationIsNormalised) {
    // Zero tangents between 0 and 90 degrees: the blended vector is shorter than 1 midway.
    const glm::vec4 zero(0.0f);
    const AnimationSampler s = sampler(Interpolation::kCubicSpline, {0.0f, 1.0f},
                                       {zero, aboutY(0.0f), zero, zero, aboutY(90.0f), zero});
    const glm::quat q = sampleRotation(s, 0.5f);
    EXPECT_NEAR(glm::length(q), 1.0f, 1e-6f);
    // u = 1/2 with zero tangents is the plain average of the two: normalised, 45 degrees.
    expectSameRotation(q, quatAboutY(45.0f));
    expectSameRotation(sampleRotation(s, 1.0f), quatAboutY(90.0f));
}

TEST(AnimationSampler, StepRotationHoldsTheKeyframe) {
    const AnimationSampler s =
        sampler(Interpolation::kStep, {0.0f, 1.0f}, {aboutY(30.0f), aboutY(60.0f)});
    expectSameRotation(sampleRotation(s, 0.9f), quatAboutY(30.0f));
    expectSameRotation(sampleRotation(s, 1.0f), quatAboutY(60.0f));
}

TEST(AnimationClock, ClampsOrLoopsOnTheDuration) {
    Animation a;
    a.samplers.push_back(
        sampler(Interpolation::kLinear, {0.0f, 1.5f}, {{0, 0, 0, 0}, {1, 0, 0, 0}}));
    a.samplers.push_back(
        sampler(Interpolation::kLinear, {0.5f, 2.0f}, {{0, 0, 0, 0}, {1, 0, 0, 0}}));
    EXPECT_FLOAT_EQ(a.duration(), 2.0f);
    EXPECT_FLOAT_EQ(animationTime(a, 5.0, AnimationWrap::kClamp), 5.0f);
    EXPECT_FLOAT_EQ(animationTime(a, 5.0, AnimationWrap::kLoop), 1.0f);
    EXPECT_FLOAT_EQ(animationTime(a, 1.25, AnimationWrap::kLoop), 1.25f);
    EXPECT_FLOAT_EQ(animationTime(a, -0.5, AnimationWrap::kLoop), 1.5f);
    EXPECT_FLOAT_EQ(animationTime(Animation{}, 3.0, AnimationWrap::kLoop), 0.0f);
}

/// Node 0 (translation, rotation, scale animated) and node 1 (untouched, but its rest pose
/// set so that a stray write would show).
Scene twoNodes() {
    Scene s;
    s.nodes.resize(2);
    s.nodes[0].translation = {9, 9, 9};
    s.nodes[1].translation = {1, 2, 3};
    s.nodes[1].scale = {2, 2, 2};
    s.roots = {0, 1};
    return s;
}

Animation moveTurnGrow() {
    Animation a;
    a.name = "move";
    a.samplers.push_back(
        sampler(Interpolation::kLinear, {0.0f, 2.0f}, {{0, 0, 0, 0}, {4, 0, 0, 0}}));
    a.samplers.push_back(sampler(Interpolation::kLinear, {0.0f, 2.0f}, {aboutY(0), aboutY(90)}));
    a.samplers.push_back(sampler(Interpolation::kStep, {0.0f, 1.0f}, {{1, 1, 1, 0}, {3, 3, 3, 0}}));
    a.channels = {{0, 0, AnimatedProperty::kTranslation},
                  {1, 0, AnimatedProperty::kRotation},
                  {2, 0, AnimatedProperty::kScale}};
    return a;
}

TEST(ApplyAnimation, PosesTheTargetsAndNothingElse) {
    Scene s = twoNodes();
    s.animations.push_back(moveTurnGrow());
    applyAnimations(s, 1.0, AnimationWrap::kLoop);
    expectVec3Near(s.nodes[0].translation, {2, 0, 0});
    expectSameRotation(s.nodes[0].rotation, quatAboutY(45.0f));
    expectVec3Near(s.nodes[0].scale, {3, 3, 3});
    expectVec3Near(s.nodes[1].translation, {1, 2, 3});
    expectVec3Near(s.nodes[1].scale, {2, 2, 2});
    // 2.5 s loops to 0.5 s.
    applyAnimations(s, 2.5, AnimationWrap::kLoop);
    expectVec3Near(s.nodes[0].translation, {1, 0, 0});
    expectVec3Near(s.nodes[0].scale, {1, 1, 1});
    // Clamped: the last pose.
    applyAnimations(s, 2.5, AnimationWrap::kClamp);
    expectVec3Near(s.nodes[0].translation, {4, 0, 0});
}

TEST(ApplyAnimation, SkipsChannelsThatPointNowhere) {
    Scene s = twoNodes();
    Animation a = moveTurnGrow();
    a.channels = {{0, 7, AnimatedProperty::kTranslation},       // no node 7
                  {5, 0, AnimatedProperty::kTranslation},       // no sampler 5
                  {0, 1, AnimatedProperty::kTranslation}};      // fine
    a.samplers[1].values.pop_back();                            // broken sampler...
    a.channels.push_back({1, 0, AnimatedProperty::kRotation});  // ...leaves node 0 as it was
    applyAnimation(a, 1.0, AnimationWrap::kClamp, s);
    expectVec3Near(s.nodes[0].translation, {9, 9, 9});
    expectSameRotation(s.nodes[0].rotation, glm::quat(1, 0, 0, 0));
    expectVec3Near(s.nodes[1].translation, {2, 0, 0});
}

/// A unit quad at the origin facing +Z, the frame loop's camera 5 m in front of it.
TEST(FrameLoopAnimation, PlaysOnlyWhenAskedAndTimesItsOwnPhase) {
    Scene scene;
    Mesh quad;
    quad.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    scene.meshes.push_back(quad);
    scene.nodes.resize(1);
    scene.nodes[0].mesh = 0;
    scene.roots = {0};
    Animation slide;
    slide.samplers.push_back(
        sampler(Interpolation::kLinear, {0.0f, 1.0f}, {{0, 0, 0, 0}, {100, 0, 0, 0}}));
    slide.channels = {{0, 0, AnimatedProperty::kTranslation}};
    scene.animations.push_back(slide);

    JobSystem jobs(2);
    FrameLoop loop(scene, jobs);
    gnomon::Camera camera;
    camera.eye = {0, 0, 5};
    camera.target = {0, 0, 0};
    camera.width = camera.height = 8;
    std::vector<std::uint8_t> color(8 * 8 * 4);
    gnomon::FrameOutput out;
    out.color = color.data();
    FrameTimings timings;

    ASSERT_TRUE(loop.runFrame(0.5, camera, {}, out, timings).ok());
    EXPECT_EQ(loop.worldTriangles().view().positions[0], glm::vec3(-1, -1, 0));  // off: as loaded

    loop.playAnimations = true;
    std::vector<std::string> seen;
    loop.onUpdate = [&](Scene& s, double) {
        seen.push_back(std::to_string(s.nodes[0].translation.x));  // animation ran first
    };
    ASSERT_TRUE(loop.runFrame(0.25, camera, {}, out, timings).ok());
    EXPECT_EQ(seen, std::vector<std::string>{std::to_string(25.0f)});
    expectVec3Near(loop.worldTriangles().view().positions[0], {24, -1, 0});
    EXPECT_GE(timings.animateMs, 0.0);
    EXPECT_GE(timings.frameMs, timings.animateMs);
    // Looping: 1.5 s is 0.5 s into the second pass.
    ASSERT_TRUE(loop.runFrame(1.5, camera, {}, out, timings).ok());
    expectVec3Near(loop.worldTriangles().view().positions[0], {49, -1, 0});
}

// ---- loading ----

class GltfAnimationLoad : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = testing::makeTestDir(
            "gltf_animation", ::testing::UnitTest::GetInstance()->current_test_info()->name());
    }
    void TearDown() override { fs::remove_all(dir_); }

    LoadResult load(const GltfBuilder& b, const std::string& name = "anim.gltf") {
        path_ = dir_ / name;
        b.writeEmbedded(path_);
        return loadGltf(path_);
    }

    void expectFailure(const LoadResult& r, const std::string& reason) {
        EXPECT_FALSE(r.ok);
        EXPECT_NE(r.error.find(path_.filename().string()), std::string::npos) << r.error;
        EXPECT_NE(r.error.find(reason), std::string::npos) << r.error;
        EXPECT_EQ(r.error.find('\n'), std::string::npos) << r.error;
    }

    fs::path dir_, path_;
};

int addFloats(GltfBuilder& b, const std::vector<float>& values, const std::string& type,
              std::size_t components) {
    return b.addAccessor(b.addView(values.data(), values.size() * sizeof(float)), testing::kFloat,
                         values.size() / components, type);
}

bool hasWarning(const LoadResult& r, const std::string& text) {
    for (const std::string& w : r.warnings) {
        if (w.find(text) != std::string::npos) return true;
    }
    return false;
}

/// A triangle on node 0 "mover" and an empty node 1 "turner".
GltfBuilder twoNodeFile() {
    GltfBuilder b;
    const int positions = b.addVec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    b.addMesh("tri", json::array({{{"attributes", {{"POSITION", positions}}}}}));
    b.addNode({{"name", "mover"}, {"mesh", 0}});
    b.addNode({{"name", "turner"}});
    b.setScene({0, 1});
    return b;
}

json channel(int sampler, int node, const std::string& path) {
    return {{"sampler", sampler}, {"target", {{"node", node}, {"path", path}}}};
}

json samplerJson(int input, int output, const std::string& interpolation = "") {
    json s = {{"input", input}, {"output", output}};
    if (!interpolation.empty()) s["interpolation"] = interpolation;
    return s;
}

TEST_F(GltfAnimationLoad, ReadsEveryInterpolationAndPath) {
    GltfBuilder b = twoNodeFile();
    const int times2 = addFloats(b, {0.0f, 2.0f}, "SCALAR", 1);
    const int move = addFloats(b, {0, 0, 0, 4, 0, -2}, "VEC3", 3);
    const std::vector<float> cubic = {9, 9, 9, 1, 1, 1, 1.5f, 0, 0,   // a0, v0, b0
                                      0, 0, 0, 2, 2, 2, 9,    9, 9};  // a1, v1, b1
    const int grow = addFloats(b, cubic, "VEC3", 3);
    // Rotations as normalized SHORT: 0 and 90 degrees about Y (32767 * sin 45 = 23170).
    const std::vector<std::int16_t> turn = {0, 0, 0, 32767, 0, 23170, 0, 23170};
    const int turnAccessor = b.addAccessor(b.addView(turn.data(), turn.size() * 2), 5122, 2, "VEC4",
                                           /*normalized=*/true);
    b.doc["animations"] = json::array(
        {{{"name", "walk"},
          {"samplers",
           json::array({samplerJson(times2, move), samplerJson(times2, grow, "CUBICSPLINE"),
                        samplerJson(times2, turnAccessor, "STEP")})},
          {"channels", json::array({channel(0, 0, "translation"), channel(1, 0, "scale"),
                                    channel(2, 1, "rotation")})}}});
    const LoadResult r = load(b);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
    ASSERT_EQ(r.scene.animations.size(), 1u);
    const Animation& a = r.scene.animations[0];
    EXPECT_EQ(a.name, "walk");
    ASSERT_EQ(a.channels.size(), 3u);
    EXPECT_FLOAT_EQ(a.duration(), 2.0f);

    Scene scene = r.scene;
    applyAnimations(scene, 1.0, AnimationWrap::kClamp);
    expectVec3Near(scene.nodes[0].translation, {2, 0, -1});
    // Cubic from 1 to 2 over td = 2, out-tangent 1.5 in x, zero in-tangent, u = 1/2:
    // x: 1/2 + 2 * 1/8 * 1.5 + 1/2 * 2 = 1.875; y, z: 1/2 + 1 = 1.5.
    expectVec3Near(scene.nodes[0].scale, {1.875f, 1.5f, 1.5f});
    expectSameRotation(scene.nodes[1].rotation, glm::quat(1, 0, 0, 0), 1e-4f);  // STEP holds
    applyAnimations(scene, 2.0, AnimationWrap::kClamp);
    expectSameRotation(scene.nodes[1].rotation, quatAboutY(90.0f), 1e-4f);
}

TEST_F(GltfAnimationLoad, MorphWeightChannelsAreSkippedAndCounted) {
    GltfBuilder b = twoNodeFile();
    const int times = addFloats(b, {0.0f, 1.0f}, "SCALAR", 1);
    const int weights = addFloats(b, {0.0f, 1.0f}, "SCALAR", 1);
    const int move = addFloats(b, {0, 0, 0, 1, 0, 0}, "VEC3", 3);
    b.doc["animations"] = json::array(
        {{{"samplers", json::array({samplerJson(times, weights), samplerJson(times, move)})},
          {"channels", json::array({channel(0, 0, "weights"), channel(1, 0, "translation")})}}});
    const LoadResult r = load(b);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(hasWarning(r, "skipped 1 animation channels that drive morph target weights"));
    ASSERT_EQ(r.scene.animations.size(), 1u);
    ASSERT_EQ(r.scene.animations[0].channels.size(), 1u);  // the translation stays
    EXPECT_EQ(r.scene.animations[0].channels[0].property, AnimatedProperty::kTranslation);
}

/// One translation channel on node 0 with the given input times and output values.
GltfBuilder oneChannel(const std::vector<float>& times, const std::vector<float>& outputs,
                       const std::string& interpolation = "", const std::string& type = "VEC3") {
    GltfBuilder b = twoNodeFile();
    const int input = addFloats(b, times, "SCALAR", 1);
    const std::size_t components = type == "VEC4" ? 4 : 3;
    const int output = addFloats(b, outputs, type, components);
    b.doc["animations"] =
        json::array({{{"name", "walk"},
                      {"samplers", json::array({samplerJson(input, output, interpolation)})},
                      {"channels", json::array({channel(0, 0, "translation")})}}});
    return b;
}

TEST_F(GltfAnimationLoad, RejectsTimesThatDoNotIncrease) {
    const LoadResult r = load(oneChannel({0.0f, 1.0f, 1.0f}, {0, 0, 0, 1, 1, 1, 2, 2, 2}));
    expectFailure(r,
                  "animation 0 'walk' channel 0: sampler 0: input accessor 1: times are not "
                  "strictly increasing (time 2 is 1.000000 s, time 1 is 1.000000 s)");
    expectFailure(load(oneChannel({0.0f, 2.0f, 1.0f}, {0, 0, 0, 1, 1, 1, 2, 2, 2})),
                  "times are not strictly increasing");
}

TEST_F(GltfAnimationLoad, RejectsANegativeStartTime) {
    expectFailure(load(oneChannel({-1.0f, 1.0f}, {0, 0, 0, 1, 1, 1})),
                  "the first time is -1.000000 s, expected >= 0");
}

TEST_F(GltfAnimationLoad, RejectsAnOutputCountThatDoesNotMatch) {
    expectFailure(load(oneChannel({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1, 2, 2, 2})),
                  "sampler 0: output accessor 2 has 3 elements, expected 2 (one for each of 2 "
                  "keyframes)");
    // CUBICSPLINE needs in-tangent, value and out-tangent per keyframe.
    expectFailure(load(oneChannel({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "CUBICSPLINE")),
                  "output accessor 2 has 2 elements, expected 6 (in-tangent, value and "
                  "out-tangent for each of 2 keyframes)");
}

TEST_F(GltfAnimationLoad, RejectsWrongTypes) {
    expectFailure(load(oneChannel({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1, 1, 1}, "", "VEC4")),
                  "output accessor 2 has type VEC4, expected VEC3 for translation");
    GltfBuilder b = oneChannel({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1});
    b.doc["accessors"][1]["componentType"] = testing::kUnsignedInt;  // times as integers
    b.doc["accessors"][1]["count"] = 2;
    expectFailure(load(b), "input accessor 1 has UNSIGNED_INT components, expected FLOAT");
    GltfBuilder c = oneChannel({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1});
    c.doc["accessors"][1]["type"] = "VEC2";
    c.doc["accessors"][1]["count"] = 1;
    expectFailure(load(c), "input accessor 1 has type VEC2, expected SCALAR");
    // Integer outputs are only allowed (normalized) for rotations.
    GltfBuilder d = oneChannel({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1});
    d.doc["accessors"][2]["componentType"] = testing::kUnsignedByte;
    d.doc["accessors"][2]["normalized"] = true;
    expectFailure(load(d),
                  "output accessor 2 has normalized UNSIGNED_BYTE components, expected "
                  "FLOAT");
}

TEST_F(GltfAnimationLoad, RejectsAnUnknownInterpolation) {
    expectFailure(load(oneChannel({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, "SMOOTH")),
                  "animation 0 'walk' channel 0: sampler 0: interpolation 'SMOOTH' is not "
                  "LINEAR, STEP or CUBICSPLINE");
}

TEST_F(GltfAnimationLoad, RejectsMissingSamplersNodesAndDoubleTargets) {
    GltfBuilder b = oneChannel({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1});
    b.doc["animations"][0]["channels"][0]["sampler"] = 3;
    expectFailure(load(b),
                  "animation 0 'walk' channel 0: sampler 3 does not exist (the "
                  "animation has 1 samplers)");
    GltfBuilder c = oneChannel({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1});
    c.doc["animations"][0]["channels"][0]["target"]["node"] = 9;
    expectFailure(load(c), "channel 0: target node 9 does not exist (file has 2 nodes)");
    GltfBuilder d = oneChannel({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1});
    d.doc["animations"][0]["channels"].push_back(channel(0, 0, "translation"));
    expectFailure(load(d),
                  "channel 1: node 0's translation is already driven by another "
                  "channel of this animation");
}

TEST_F(GltfAnimationLoad, RejectsAnOutputPastTheEndOfItsBuffer) {
    GltfBuilder b = oneChannel({0.0f, 1.0f}, {0, 0, 0, 1, 1, 1});
    b.doc["accessors"][2]["count"] = 200;
    b.doc["accessors"][1]["count"] = 200;  // keep the counts consistent: only the bounds fail
    expectFailure(load(b), "sampler 0: input accessor 1: 200 elements");
}

TEST_F(GltfAnimationLoad, AFileWithoutAnimationsHasNone) {
    const LoadResult r = load(twoNodeFile());
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(r.scene.animations.empty());
    EXPECT_TRUE(r.warnings.empty());
}

}  // namespace
}  // namespace gnomon::engine
