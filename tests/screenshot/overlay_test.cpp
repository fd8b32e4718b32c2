// The walkthrough's Dear ImGui panel (demo/courtyard/demo_panel.h) drawn over a traced frame
// by the headless presenter. The panel normally shows measured times and the Mesa version,
// which differ run to run, so here it is fed a fixed model: fixed frame records, a fixed
// presenter line.

#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "demo_panel.h"
#include "frame_record.h"
#include "light_rig.h"
#include "yard_case.h"

namespace gnomon::screenshot {
namespace {

constexpr std::uint32_t kWidth = 480, kHeight = 300;

walkthrough::FrameHistory fixedHistory() {
    walkthrough::FrameHistory history;
    for (int i = 0; i < 40; ++i) {
        walkthrough::FrameRecord r;
        r.trace.updateMs = 0.02;
        r.trace.flattenMs = 0.3;
        r.trace.module.buildMs = 2.5;
        r.trace.module.eyeMs = 1.2;
        r.trace.module.shadowMs = 1.6 + 0.4 * std::sin(0.5 * i);
        r.trace.module.shadeMs = 0.4;
        r.trace.module.eyeRays = kWidth * kHeight;
        r.trace.module.shadowQueries = kWidth * kHeight / 2;
        r.uploadMs = 0.1;
        r.uiMs = 0.9;
        r.frameMs = 7.0 + 0.4 * std::sin(0.5 * i);
        r.width = kWidth;
        r.height = kHeight;
        r.lights = 1;
        history.push(r);
    }
    return history;
}

TEST(Screenshot, ImGuiOverlay) {
    Light lamp;
    lamp.position = {0.0f, 5.0f, 0.0f};
    const std::vector<Light> lights = {lamp};
    const Yard yard = boxYard();
    engine::Scene scene = yard.scene();
    const Camera camera = yardCamera(kWidth, kHeight);
    const TracedFrame traced = traceFrame(scene, camera, lights, Options{});

    walkthrough::Settings settings;
    settings.threads = 2;
    walkthrough::LightRig rig = walkthrough::LightRig::courtyard();
    rig.lights().resize(1);
    rig.lights()[0].name = "lamp above the box";
    rig.lights()[0].kind = walkthrough::RigLightKind::kLamp;
    rig.lights()[0].base = rig.lights()[0].current = lamp;
    walkthrough::CameraMode mode = walkthrough::CameraMode::kPath;
    const walkthrough::FrameHistory history = fixedHistory();
    const Options options;
    std::array<char, 256> scenePath{};
    std::optional<std::string> sceneRequest;
    const walkthrough::SceneLoadStatus sceneStatus;  // nothing loaded while running
    const auto panel = [&] {
        walkthrough::PanelModel model{.settings = settings,
                                      .rig = rig,
                                      .mode = mode,
                                      .history = history,
                                      .options = options,
                                      .threadsInUse = 2,
                                      .triangles = yard.triangles().size(),
                                      .animatedProps = 0,
                                      .camera = camera,
                                      .walkSeconds = 12.5,
                                      .walkPeriod = 95.0,
                                      .scene = "box yard",
                                      .presenter = "headless (OSMesa)",
                                      .moduleMessage = "",
                                      .window = false,
                                      .frameRigIndex = {},
                                      .lightErrors = {},
                                      .heatTop = 0,
                                      .scenePath = scenePath,
                                      .sceneRequest = sceneRequest,
                                      .sceneStatus = sceneStatus};
        walkthrough::drawPanel(model);
    };

    std::unique_ptr<engine::Presenter> presenter = headlessPresenter(kWidth, kHeight, true);
    ASSERT_TRUE(presenter);
    // Dear ImGui lays tables and windows out over the first frames; from the second on, a
    // frame with the same model is drawn the same.
    std::vector<Image> frames;
    for (int i = 0; i < 3; ++i)
        frames.push_back(compose(*presenter, traced.color.data(), kWidth, kHeight, panel));
    EXPECT_TRUE(frames[1].rgba == frames[2].rgba) << "the panel changes from frame to frame";
    const Image& shown = frames[2];
    ASSERT_EQ(shown.width, kWidth);
    ASSERT_EQ(shown.height, kHeight);

    // The panel covers its rectangle at the top left and nothing else.
    const int x0 = int(walkthrough::kPanelMargin);
    const int x1 = int(walkthrough::kPanelMargin + walkthrough::kPanelWidth);
    const int y0 = int(walkthrough::kPanelMargin), y1 = int(kHeight - walkthrough::kPanelMargin);
    std::size_t inside = 0, outside = 0;
    for (int y = 0; y < int(kHeight); ++y) {
        for (int x = 0; x < int(kWidth); ++x) {
            const std::size_t i = (std::size_t(y) * kWidth + x) * 4;
            const bool differs = std::memcmp(&shown.rgba[i], &traced.color[i], 4) != 0;
            const bool inPanel = x >= x0 && x < x1 && y >= y0 && y < y1;
            (inPanel ? inside : outside) += differs;
        }
    }
    EXPECT_EQ(outside, 0u) << "the overlay changed pixels outside the panel";
    EXPECT_GT(inside, std::size_t((x1 - x0) * (y1 - y0)) * 9 / 10)
        << "the panel's background (alpha 0.82) should change nearly all of its pixels";
    expectMatchesGolden("imgui_overlay", shown);
}

}  // namespace
}  // namespace gnomon::screenshot
