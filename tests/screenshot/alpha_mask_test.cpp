// An alpha-tested mesh: a 2 x 2 m sheet at y = 1.5 cut out by a 4 x 4 checkerboard, over the
// yard's ground, under the lamp at (0, 5, 0). Traced straight through a ShadowSystem: the host
// engine does not carry alpha masks into FrameLoop yet.
//
// Texel (i, j) covers x in [-1 + i/2, -0.5 + i/2], z in [-1 + j/2, -0.5 + j/2] (u = (x + 1)/2,
// v = (z + 1)/2) and is solid when i + j is even. From the lamp the sheet lands on the
// ground scaled by 5 / 3.5 = 1.43, each texel's shadow 0.71 m wide; a texel's centre c
// lands at 1.43 c. Ground points with z > -1 are seen directly, not through the sheet.

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "reference_samples.h"
#include "test_scenes.h"
#include "yard_case.h"

namespace gnomon::screenshot {
namespace {

constexpr float kLand = 5.0f / 3.5f;
constexpr std::size_t kGroundTriangles = 8 * 8 * 2;

testing::TestScene cutOutSheet() {
    testing::TestScene s;
    s.add(testing::grid({-4.0f, 0.0f, -4.0f}, {0.0f, 0.0f, 8.0f}, {8.0f, 0.0f, 0.0f}, 8, 8), false);
    testing::MaskImage checker;
    checker.width = checker.height = 4;
    for (std::uint32_t j = 0; j < 4; ++j)
        for (std::uint32_t i = 0; i < 4; ++i)
            checker.alpha.push_back((i + j) % 2 == 0 ? 255 : 0);
    s.masks.push_back(checker);
    s.addAlpha(
        testing::grid({-1.0f, 1.5f, -1.0f}, {0.0f, 0.0f, 2.0f}, {2.0f, 0.0f, 0.0f}, 2, 2), 0,
        [](const glm::vec3& p) { return glm::vec2(0.5f * (p.x + 1.0f), 0.5f * (p.z + 1.0f)); });
    return s;
}

// The centre of texel (i, j) on the sheet.
glm::vec3 texelCentre(int i, int j) {
    return {-0.75f + 0.5f * float(i), 1.5f, -0.75f + 0.5f * float(j)};
}

glm::vec3 landed(const glm::vec3& c) {
    return {kLand * c.x, 0.0f, kLand * c.z};
}

TEST(Screenshot, AlphaTestedMesh) {
    Light lamp;
    lamp.position = {0.0f, 5.0f, 0.0f};
    lamp.color = {1.0f, 0.95f, 0.85f};
    const std::vector<Light> lights = {lamp};
    const testing::TestScene scene = cutOutSheet();
    TriangleInput input = scene.input();  // once: the reference keeps its mask pointers
    // The yard's grey ground (the first 128 triangles) and a blue sheet, so both read.
    std::vector<glm::vec3> colors(3 * input.count, glm::vec3(0.30f, 0.55f, 0.75f));
    std::fill_n(colors.begin(), 3 * kGroundTriangles, glm::vec3(0.72f, 0.72f, 0.70f));
    input.colors = colors.data();
    const Camera camera = yardCamera(kYardWidth, kYardHeight);
    const TracedFrame frame = traceTriangles(input, camera, lights, Options{});
    const Image shown = present(frame);
    expectShowsTraced(shown, frame.color.data(), kYardWidth, kYardHeight);

    const reference::Triangles triangles = reference::toDouble(input);
    expectTraceMatches(referenceSamples(triangles, camera, lights,
                                        samplePixels(kYardWidth, kYardHeight, kSampleStride)),
                       frame);
    const std::vector<KnownPoint> known = {
        {"ground under solid texel (1, 3)", landed(texelCentre(1, 3)), {false}},
        {"ground under hole texel (0, 3)", landed(texelCentre(0, 3)), {true}},
        {"ground under solid texel (2, 2)", landed(texelCentre(2, 2)), {false}},
        {"ground under hole texel (3, 2)", landed(texelCentre(3, 2)), {true}},
        {"solid texel (0, 0) of the sheet", texelCentre(0, 0), {true}},
    };
    std::vector<SeenPoint> seen;
    for (const KnownPoint& k : known) {
        seen.push_back(locate(triangles, camera, lights, k));
        expectKnownMasks(frame, seen.back(), k);
    }
    // Through the hole texel (1, 0) the eye sees the ground 3.3 m behind the sheet.
    const std::optional<Pixel> hole = pixelOf(camera, texelCentre(1, 0));
    ASSERT_TRUE(hole.has_value());
    const float sheet = glm::length(texelCentre(1, 0) - camera.eye);
    EXPECT_GT(frame.depth[frame.index(hole->x, hole->y)], sheet + 2.0f)
        << "the eye ray stopped at a hole of the sheet";

    for (std::size_t lit : {1u, 3u}) {
        for (std::size_t dark : {0u, 2u}) {
            EXPECT_GT(luma(shown, seen[lit].pixel), 2.0 * luma(shown, seen[dark].pixel))
                << known[lit].what << " against " << known[dark].what;
        }
    }
    expectMatchesGolden("alpha_tested_mesh", shown);
}

}  // namespace
}  // namespace gnomon::screenshot
