// Adapted light grid resolutions (Options::adaptLightResolution, grid/light_grid.cpp): a point
// or spot light's grid is built coarser, down to half the asked resolution, when its last build
// listed its triangles in many cells each, and finer, up to twice it, when in few. Frames of one
// ShadowSystem are compared with the brute-force reference frame after frame, as the resolution
// changes under them: the masks must not depend on it.

#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/mat4x4.hpp>

#include "brute_force_tracer.h"
#include "frame_compare.h"
#include "gnomon/shadow_system.h"
#include "gnomon/task_scheduler.h"
#include "test_scenes.h"
#include "tie_policy.h"

namespace gnomon::testing {
namespace {

// Walls and a floor a few units from a point light, each one triangle pair: every triangle
// spans a good part of a cube face, hundreds of cells at 150 cells per edge. A few small
// boxes stand on the floor to cast shadows.
TestScene largePanels() {
    TestScene s;
    s.name = "large panels";
    s.add(grid({-4, 0, -4}, {8, 0, 0}, {0, 0, 8}, 1, 1), false);
    s.add(grid({-4, 0, -4}, {0, 4, 0}, {8, 0, 0}, 1, 1), false);
    s.add(grid({-4, 0, -4}, {0, 0, 8}, {0, 4, 0}, 1, 1), false);
    for (int i = 0; i < 3; ++i) {
        const float x = -1.5f + 1.5f * float(i);
        s.add(transformed(box({0.3f, 0.3f + 0.2f * float(i), 0.3f}),
                          glm::mat4(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, 0.3f + 0.2f * float(i),
                                    -0.5f * float(i), 1)),
              true);
    }
    s.lights = {pointLight({0.5f, 3.0f, 1.5f})};
    s.views = {view({3.5f, 2.5f, 3.5f}, {-1.0f, 0.5f, -1.0f}, 60.0f)};
    return s;
}

// A bumpy sphere of 20,480 triangles on an open floor, a point light ten radii away: each
// triangle spans about a cell of a 150-cell cube face (under 4 cells of its rectangle), as the
// 69k bunny's do.
TestScene smallTriangles() {
    TestScene s;
    s.name = "small triangles";
    s.add(blob(5, 0.2f, 0.0f), true);
    s.add(grid({-4.0f, -1.25f, -4.0f}, {0, 0, 8}, {8, 0, 0}, 6, 6), false);
    s.lights = {pointLight({6.0f, 8.0f, 4.0f})};
    s.views = {view({2.6f, 1.6f, 3.4f}, {0.0f, -0.3f, 0.0f}, 45.0f)};
    return s;
}

struct FrameRun {
    std::vector<std::uint32_t> resolutions;  // per frame, of light 0
    std::size_t beyondTies = 0;
};

// `frames` frames of one system, each mask compared with the reference.
FrameRun renderFrames(const TestScene& scene, const Options& options, int frames,
                      std::uint32_t width, std::uint32_t height) {
    FrameRun run;
    const reference::Triangles tris = reference::toDouble(scene.input());
    Camera cam = scene.views[0];
    cam.width = width;
    cam.height = height;
    const reference::Frame ref = reference::renderFrame(tris, cam, scene.lights);
    ShadowSystem system(options);
    SerialScheduler serial;
    for (int f = 0; f < frames; ++f) {
        const ModuleFrame m = renderWithModule(system, scene.input(), cam, scene.lights, serial);
        EXPECT_TRUE(m.result.ok()) << m.result.message;
        EXPECT_EQ(m.result.message.find("reduced"), std::string::npos)
            << "an adapted resolution is not a budget reduction: " << m.result.message;
        if (m.stats.lights.empty()) break;
        run.resolutions.push_back(m.stats.lights[0].resolution);
        for (std::size_t l = 0; l < scene.lights.size(); ++l) {
            const Tally t = compareMask(ref, m, l, scene.lights[l]);
            std::printf("%s frame %d resolution %u: %s\n", scene.name.c_str(), f,
                        m.stats.lights[l].resolution, t.summary().c_str());
            run.beyondTies += t.beyondTies;
            EXPECT_LE(t.tieFraction(), kMaxTieFraction) << t.summary();
        }
    }
    return run;
}

// Four frames of `scene` at the default 150 cells: the first at 150 (no statistics to adapt
// from), the others within [lowest, highest] and on one side of 150, every mask the reference's.
void expectAdaptedCube(const TestScene& scene, std::uint32_t width, std::uint32_t height,
                       std::uint32_t lowest, std::uint32_t highest) {
    const FrameRun run = renderFrames(scene, Options{}, 4, width, height);
    ASSERT_EQ(run.resolutions.size(), 4u);
    EXPECT_EQ(run.resolutions[0], 150u) << "the first frame has no statistics to adapt from";
    for (std::size_t f = 1; f < run.resolutions.size(); ++f) {
        EXPECT_NE(run.resolutions[f], 150u) << "frame " << f;
        EXPECT_GE(run.resolutions[f], lowest) << "frame " << f;
        EXPECT_LE(run.resolutions[f], highest) << "frame " << f;
    }
    EXPECT_EQ(run.beyondTies, 0u);
}

TEST(AdaptiveLightResolution, LargeTrianglesGetACoarserCubeWithTheReferenceMasks) {
    expectAdaptedCube(largePanels(), 160, 120, 75, 149);  // never below half
}

TEST(AdaptiveLightResolution, SmallTrianglesGetAFinerCubeWithTheReferenceMasks) {
    expectAdaptedCube(smallTriangles(), 96, 72, 151, 300);  // never above twice
}

TEST(AdaptiveLightResolution, OffBuildsExactlyTheResolutionAskedFor) {
    const TestScene scene = largePanels();
    Options options;
    options.adaptLightResolution = false;
    options.cubeFaceResolution = 130;
    const FrameRun run = renderFrames(scene, options, 3, 96, 72);
    ASSERT_EQ(run.resolutions.size(), 3u);
    for (std::uint32_t r : run.resolutions)
        EXPECT_EQ(r, 130u);
    EXPECT_EQ(run.beyondTies, 0u);
}

// Every generated scene, several frames each (most of them adapt: their triangles are large
// against the cells of a light this near): whatever resolution each settles at, spot grids
// included, the masks stay the reference's.
TEST(AdaptiveLightResolution, GeneratedScenesKeepTheirMasksFrameAfterFrame) {
    for (const std::string& name : generatedSceneNames()) {
        const TestScene scene = generatedScene(name);
        if (scene.lights.empty() || scene.lights[0].type == LightType::kDirectional) continue;
        const FrameRun run = renderFrames(scene, Options{}, 3, 96, 72);
        EXPECT_EQ(run.beyondTies, 0u) << name;
        const std::uint32_t asked = scene.lights[0].type == LightType::kSpot ? 200u : 150u;
        for (std::uint32_t r : run.resolutions) {
            EXPECT_LE(r, 2 * asked) << name;
            EXPECT_GE(r, asked / 2) << name;
        }
    }
}

}  // namespace
}  // namespace gnomon::testing
