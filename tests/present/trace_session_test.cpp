// The tracing side of the walkthrough: changing the worker count between frames rebuilds the
// pool and changes nothing in the image (the module is deterministic for any worker count);
// the debug views show the module's own buffers.

#include <gtest/gtest.h>

#include <vector>

#include "camera_path.h"
#include "debug_view.h"
#include "gnomon/engine/scene_loader.h"
#include "light_rig.h"
#include "trace_session.h"

namespace gnomon::walkthrough {
namespace {

class TraceSessionTest : public ::testing::Test {
protected:
    void SetUp() override {
        engine::LoadResult loaded = engine::loadScene(GNOMON_COURTYARD_ASSET);
        ASSERT_TRUE(loaded.ok) << loaded.error;
        scene_ = std::move(loaded.scene);
        rig_.animate(3.0);
        camera_ = CameraPath(courtyardWaypoints(), kWalkSpeed).camera(3.0, 60.0f, 96, 54);
    }

    std::vector<std::uint8_t> render(TraceSession& session, DebugView view,
                                     std::size_t maskLight = 0) {
        engine::FrameTimings timings;
        const gnomon::RenderResult result =
            session.render(3.0, camera_, rig_.enabledLights(), view, maskLight, timings);
        EXPECT_TRUE(result.ok()) << result.message;
        EXPECT_EQ(session.width(), camera_.width);
        EXPECT_EQ(session.height(), camera_.height);
        return {session.image(), session.image() + std::size_t{camera_.width} * camera_.height * 4};
    }

    engine::Scene scene_;
    LightRig rig_ = LightRig::courtyard();
    gnomon::Camera camera_;
};

TEST_F(TraceSessionTest, ChangingTheWorkerCountKeepsTheImage) {
    int updates = 0;
    TraceSession session(scene_, 1, gnomon::Options{}, [&](engine::Scene&, double) { ++updates; });
    EXPECT_EQ(session.threads(), 1u);
    // Two frames each, so both compare frames whose tone-mapping range comes from a previous
    // frame of the same view.
    render(session, DebugView::kColor);
    const std::vector<std::uint8_t> one = render(session, DebugView::kColor);
    session.setThreads(3);
    EXPECT_EQ(session.threads(), 3u);
    EXPECT_EQ(updates, 2);
    render(session, DebugView::kColor);
    const std::vector<std::uint8_t> three = render(session, DebugView::kColor);
    EXPECT_EQ(updates, 4);  // the update hook survives the rebuild
    EXPECT_EQ(one, three);
}

TEST_F(TraceSessionTest, OptionsTakeEffectOnTheNextFrame) {
    TraceSession session(scene_, 2, gnomon::Options{}, {});
    const std::vector<std::uint8_t> hard = render(session, DebugView::kMask, 3);
    gnomon::Options off = session.options();
    off.shadows = gnomon::ShadowMode::kOff;
    off.cubeFaceResolution = 50;
    session.setOptions(off);
    EXPECT_EQ(session.options().shadows, gnomon::ShadowMode::kOff);
    EXPECT_EQ(session.options().cubeFaceResolution, 50u);
    const std::vector<std::uint8_t> unshadowed = render(session, DebugView::kMask, 3);
    // The main light's mask: with shadows off only surfaces facing away stay dark, so there
    // are fewer black pixels than with hard shadows.
    std::size_t blackHard = 0, blackOff = 0;
    for (std::size_t i = 0; i < hard.size(); i += 4) {
        blackHard += hard[i] == 0;
        blackOff += unshadowed[i] == 0;
    }
    EXPECT_GT(blackHard, blackOff);
}

TEST_F(TraceSessionTest, DebugViewsShowTheModuleBuffers) {
    TraceSession session(scene_, 2, gnomon::Options{}, {});
    const std::vector<std::uint8_t> ids = render(session, DebugView::kTriangleId);
    const std::vector<std::uint8_t> mask = render(session, DebugView::kMask, 0);
    const std::vector<std::uint8_t> depth = render(session, DebugView::kDepth);
    // Row 0 is the sky (the camera looks level, across the courtyard): background in all.
    for (const auto* image : {&ids, &mask, &depth}) {
        EXPECT_EQ((*image)[0], kBackground[0]);
        EXPECT_EQ((*image)[1], kBackground[1]);
        EXPECT_EQ((*image)[2], kBackground[2]);
    }
    // The bottom row is the ground: never background; the mask is black or white there.
    const std::size_t last = (std::size_t{camera_.width} * (camera_.height - 1)) * 4;
    EXPECT_NE(ids[last + 1], kBackground[1]);
    EXPECT_TRUE(mask[last] == 0 || mask[last] == 255);
    EXPECT_GE(depth[last], 40);
}

}  // namespace
}  // namespace gnomon::walkthrough
