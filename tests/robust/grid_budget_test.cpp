// Grids beyond Options::maxGridReferences (docs/robustness.md, "Memory"): references are
// counted in 64 bits before anything is allocated. A light grid over the budget is rebuilt at
// half the resolution until it fits, and says so; an eye grid over it fails the frame with
// kOutOfMemory. Before the count was 64-bit, 256 triangles filling a 4096^2 spot grid (2^32
// references) wrapped the 32-bit total to 0 and the scatter wrote past its buffers.

#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gnomon/shadow_system.h"
#include "grid/bin_sort.h"
#include "reference_compare.h"
#include "test_scenes.h"

namespace gnomon::testing {
namespace {

// `count` copies of a 2000-unit triangle stacked below y = 0, and a small open quad above.
TestScene stackedTriangles(std::size_t count) {
    TestScene s;
    s.name = "stacked triangles";
    for (std::size_t i = 0; i < count; ++i) {
        IndexedMesh t;
        const float y = -0.01f * float(i);
        t.positions = {{-1000, y, 1000}, {1000, y, 1000}, {0, y, -1000}};
        t.indices = {0, 1, 2};
        s.add(t, false);
    }
    IndexedMesh quad;
    quad.positions = {
        {-0.2f, 0.5f, -0.2f}, {0.2f, 0.5f, -0.2f}, {0.2f, 0.5f, 0.2f}, {-0.2f, 0.5f, 0.2f}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    s.add(quad, false);
    return s;
}

TEST(GridBudget, SpotGridOf2To32ReferencesIsReducedNotOverrun) {
    const TestScene s = stackedTriangles(256);
    // A 90-degree spot 1 above the stack: every triangle covers its whole footprint, so at
    // 4096^2 the grid would hold 256 x 2^24 = 2^32 references.
    const std::vector<Light> spot = {spotLight({0.05f, 1, 0.02f}, {0, -1, 0}, 90.0f)};
    Options options;
    options.spotResolution = 4096;
    Camera cam = view({0.6f, 1.6f, 0.9f}, {0, 0, 0}, 60.0f);
    cam.width = 64;
    cam.height = 48;
    // Ties: the stack's triangles are 2000 wide at ~1 from the light and 0.01 apart, so the
    // reference's end margins (scaled by each crossing's condition, ~2000 here) call about a
    // third of the pixels end ties; the rest must agree.
    const ModuleFrame m = expectFrameMatchesReference("256 stacked triangles, spot 4096", s.input(),
                                                      cam, spot, options, {.maxTieFraction = 0.5});
    ASSERT_TRUE(m.result.ok()) << m.result.message;
    // Halved until 257 triangles x res^2 fit 2^25: 4096 -> 2048 -> 1024 -> 512 -> 256.
    // (FrameStats::lights points into the system renderWithModule has destroyed: the totals.)
    EXPECT_LE(m.stats.lightTriangleRefs, options.maxGridReferences);
    EXPECT_GT(m.stats.lightTriangleRefs, 256u * 256u * 256u / 2) << "the stack is binned";
    EXPECT_NE(m.result.message.find("lights[0]: shadow grid resolution reduced from 4096 to 256"),
              std::string::npos)
        << m.result.message;
    std::printf("[grid budget] %s\n", m.result.message.c_str());
}

TEST(GridBudget, LightStatsGiveTheResolutionUsed) {
    const TestScene s = stackedTriangles(16);
    const std::vector<Light> lights = {spotLight({0.05f, 1, 0.02f}, {0, -1, 0}, 90.0f),
                                       pointLight({0.05f, 1, 0.02f})};
    Options options;
    options.maxGridReferences = 65536;
    options.spotResolution = 512;      // 17 x 512^2 references: halved to 32 (17 x 1024 fit)
    options.cubeFaceResolution = 200;  // the stack fills the -y face: 200 -> 100 -> 50
    ShadowSystem system(options);
    SerialScheduler serial;
    Camera cam = view({0.6f, 1.6f, 0.9f}, {0, 0, 0}, 60.0f);
    cam.width = 32;
    cam.height = 24;
    std::vector<std::uint8_t> masks(lights.size() * 32 * 24);
    FrameOutput out;
    out.masks = masks.data();
    FrameInput in;
    in.triangles = s.input();
    in.lights = lights;
    in.camera = cam;
    FrameStats st;
    const RenderResult r = system.renderFrame(in, serial, out, &st);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_EQ(st.lights.size(), 2u);
    EXPECT_EQ(st.lights[0].resolution, 32u);
    EXPECT_LE(st.lights[0].triangleRefs, 65536u);
    EXPECT_LT(st.lights[1].resolution, 200u);
    EXPECT_LE(st.lights[1].triangleRefs, 65536u);
    EXPECT_NE(r.message.find("lights[0]: shadow grid resolution reduced from 512 to 32"),
              std::string::npos)
        << r.message;
    EXPECT_NE(r.message.find("lights[1]: shadow grid resolution reduced from 200 to "),
              std::string::npos)
        << r.message;
}

TEST(GridBudget, EyeGridOverTheBudgetFailsTheFrameWithANamedError) {
    const TestScene s = stackedTriangles(64);
    Options options;
    options.maxGridReferences = 65536;  // the smallest allowed
    options.eyeTileSize = 4;
    Camera cam = view({0.6f, 1.6f, 0.9f}, {0, 0, 0}, 60.0f);
    cam.width = 512;
    cam.height = 512;  // 16384 tiles, each under all 64 triangles: 2^20 references
    SerialScheduler serial;
    const ModuleFrame m = renderWithModule(
        s.input(), cam, std::vector<Light>{pointLight({0, 1, 0})}, options, serial);
    EXPECT_EQ(m.result.status, Status::kOutOfMemory);
    EXPECT_NE(m.result.message.find("eye grid"), std::string::npos) << m.result.message;
    EXPECT_NE(m.result.message.find("options.maxGridReferences (65536)"), std::string::npos)
        << m.result.message;
}

TEST(GridBudget, BinSortCountsPast2To32WithoutAllocating) {
    // 65537 triangles of 65536 cells each: 2^32 + 2^16 references, 65536 after a 32-bit wrap.
    const std::vector<std::uint32_t> counts(65537, 65536);
    detail::BinSort bins;
    SerialScheduler serial;
    const bool built = bins.build(counts, 65536, detail::BinSort::kMaxReferences, serial,
                                  [](std::size_t, auto&& sink) { sink(0u, 65536u); });
    EXPECT_FALSE(built);
    EXPECT_EQ(bins.references(), (std::uint64_t(1) << 32) + 65536u);
    EXPECT_LT(bins.memoryBytes(), std::size_t(1) << 20) << "nothing sized by the references";
}

}  // namespace
}  // namespace gnomon::testing
