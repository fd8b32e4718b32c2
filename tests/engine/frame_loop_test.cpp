// FrameLoop: the phases run in order (update -> flatten -> module -> output), the module sees
// the scene as the update hook left it, and every phase gets a timing.

#include "gnomon/engine/frame_loop.h"

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace gnomon::engine {
namespace {

/// A 2 x 2 quad in the z = 0 plane facing +Z, one node.
Scene quadScene() {
    Scene s;
    Mesh quad;
    quad.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    s.meshes = {quad};
    s.nodes.resize(1);
    s.nodes[0].mesh = 0;
    s.roots = {0};
    return s;
}

struct Frame {
    static constexpr std::uint32_t kSize = 16;
    std::vector<std::uint32_t> ids = std::vector<std::uint32_t>(kSize * kSize, 0);
    gnomon::FrameOutput output() {
        gnomon::FrameOutput o;
        o.triangleIds = ids.data();
        return o;
    }
    std::uint32_t centre() const { return ids[(kSize / 2) * kSize + kSize / 2]; }
};

gnomon::Camera lookingAtQuad() {
    gnomon::Camera c;
    c.eye = {0, 0, 5};
    c.target = {0, 0, 0};
    c.width = Frame::kSize;
    c.height = Frame::kSize;
    return c;
}

TEST(FrameLoopTest, PhasesRunInOrderOnTheUpdatedScene) {
    Scene scene = quadScene();
    JobSystem jobs(2);
    FrameLoop loop(scene, jobs);
    std::vector<std::string> calls;
    loop.onUpdate = [&](Scene& s, double seconds) {
        calls.push_back("update " + std::to_string(seconds));
        // From t = 1 on, the quad is moved out of view.
        s.nodes[0].translation = seconds >= 1.0 ? glm::vec3(100, 0, 0) : glm::vec3(0.0f);
    };
    Frame frame;
    loop.onOutput = [&](const gnomon::FrameOutput& out) {
        EXPECT_EQ(out.triangleIds, frame.ids.data());
        calls.push_back("output");
    };
    const gnomon::Light light;  // a point light above the quad
    FrameTimings timings;

    gnomon::RenderResult r =
        loop.runFrame(0.0, lookingAtQuad(), {&light, 1}, frame.output(), timings);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(loop.triangleCount(), 2u);
    EXPECT_NE(frame.centre(), gnomon::kNoTriangle);  // the quad fills the middle of the view
    EXPECT_GE(timings.updateMs, 0.0);
    EXPECT_GE(timings.flattenMs, 0.0);
    EXPECT_GE(timings.shadowsMs, 0.0);
    EXPECT_GE(timings.outputMs, 0.0);
    EXPECT_GE(timings.frameMs, timings.shadowsMs);
    EXPECT_GE(timings.frameMs, timings.flattenMs);
    EXPECT_GT(timings.module.eyeRays, 0u);

    r = loop.runFrame(1.0, lookingAtQuad(), {&light, 1}, frame.output(), timings);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(frame.centre(), gnomon::kNoTriangle);  // the module traced the moved quad
    EXPECT_EQ(calls, (std::vector<std::string>{"update " + std::to_string(0.0), "output",
                                               "update " + std::to_string(1.0), "output"}));
    EXPECT_EQ(loop.worldTriangles().view().positions[0], glm::vec3(99, -1, 0));
}

TEST(FrameLoopTest, RejectedFrameSkipsOutput) {
    Scene scene = quadScene();
    JobSystem jobs(1);
    FrameLoop loop(scene, jobs);
    bool output = false;
    loop.onOutput = [&](const gnomon::FrameOutput&) { output = true; };
    gnomon::Camera camera = lookingAtQuad();
    camera.fovYDegrees = 0.0f;  // invalid: outside (0, 180)
    Frame frame;
    FrameTimings timings;
    const gnomon::RenderResult r = loop.runFrame(0.0, camera, {}, frame.output(), timings);
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(output);
}

}  // namespace
}  // namespace gnomon::engine
