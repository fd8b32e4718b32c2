// Soft shadows (ShadowMode::kSoft) from a 2 m x 2 m square area light at (0, 5, 0), facing the
// box yard: the box (x, z in [-0.5, 0.5], y in [1, 2]) throws an umbra and a penumbra on the
// ground, checked by hand and against the brute-force reference before the golden.
//
// Hand geometry along z = 0, where the light's z extent never matters (a ray from (x, 0, 0) to
// (lx, 5, lz) is at z = t lz, |t lz| <= 0.4 inside the box's slab t = y / 5 in [0.2, 0.4]). For
// x >= 0.5 the ray clears the box iff it is beyond the box's near edge at the top face
// (t = 0.4): 0.6 x + 0.4 lx > 0.5, i.e. lx > 1.25 - 1.5 x. With lx uniform in [-1, 1] the visible
// fraction is (1 - (1.25 - 1.5 x)) / 2 = 0.75 x - 0.125 for x in [1/6, 1.5]: 0.625 at x = 1,
// 0.3875 at x = 0.683, lit from x = 1.5 on; (0, 0, 0) sees none of the light.

#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "gnomon/engine/job_system.h"
#include "gnomon/engine/world_triangles.h"
#include "reference_samples.h"
#include "soft_reference.h"
#include "yard_case.h"

namespace gnomon::screenshot {
namespace {

constexpr std::uint32_t kSamples = 64;  // 8 x 8 strata
constexpr std::uint32_t kReferenceSamples = 256;

Light squareLight() {
    Light light;
    light.type = LightType::kPoint;
    light.position = {0.0f, 5.0f, 0.0f};
    light.shape = AreaShape::kRect;
    light.edgeU = {2.0f, 0.0f, 0.0f};
    light.edgeV = {0.0f, 0.0f, 2.0f};
    light.color = {1.0f, 0.95f, 0.85f};
    return light;
}

struct HandPoint {
    const char* what;
    glm::vec3 point;
    double visible;  ///< the light's visible fraction, by hand (header)
};

TEST(Screenshot, ShadowsSoft) {
    const Yard yard = boxYard();
    engine::Scene scene = yard.scene();
    const Camera camera = yardCamera(kYardWidth, kYardHeight);
    const Light light = squareLight();
    Options options;
    options.shadows = ShadowMode::kSoft;
    options.softSamples = kSamples;
    const TracedFrame frame = traceFrame(scene, camera, {&light, 1}, options);
    ASSERT_TRUE(frame.result.ok()) << frame.result.message;
    const Image shown = present(frame);
    expectShowsTraced(shown, frame.color.data(), frame.width, frame.height);

    // The module's visible fractions against the reference over the whole frame.
    std::vector<glm::mat4> world;
    scene.computeWorldMatrices(world);
    engine::JobSystem jobs(1);
    engine::WorldTriangles flat;
    flat.flatten(scene, world, jobs);
    const testing::SoftReference ref =
        testing::softReference(flat.view(), camera, light, kReferenceSamples);
    const std::size_t pixels = std::size_t(frame.width) * frame.height;
    const testing::SoftError error = testing::compareSoft(
        ref, testing::maskFractions(frame.masks.data(), pixels, kSamples), frame.ids);
    std::printf("soft yard, %u samples against %u: %s\n", kSamples, kReferenceSamples,
                error.summary().c_str());
    EXPECT_GT(error.compared, pixels / 3);  // the upper part of the view is background
    // Measured 0.0014 (64 stratified samples; the error is all in the penumbra).
    EXPECT_LT(error.meanAbs, 0.01) << error.summary();
    EXPECT_LT(std::abs(error.meanSigned), 0.005) << error.summary();

    // Umbra, penumbra and full light by hand, where the reference sees those points.
    const reference::Triangles triangles = yard.triangles();
    const std::vector<HandPoint> points = {
        {"umbra under the box", {0.0f, 0.0f, 0.0f}, 0.0},
        {"penumbra, inner", {0.683f, 0.0f, 0.0f}, 0.3875},
        {"penumbra, outer", {1.0f, 0.0f, 0.0f}, 0.625},
        {"beyond the penumbra", {2.0f, 0.0f, 0.0f}, 1.0},
    };
    std::vector<double> seen;
    for (const HandPoint& h : points) {
        const SeenPoint at = locate(triangles, camera, {}, {h.what, h.point, {}});
        const std::size_t p = frame.index(at.pixel.x, at.pixel.y);
        // The pixel's own point is within a pixel (~2 cm here) of h.point: 0.75 * 0.02 = 0.015.
        EXPECT_NEAR(ref.visible[p], h.visible, 0.03) << h.what << " (reference)";
        const double module = frame.masks[p] / 255.0;
        EXPECT_NEAR(module, h.visible, 0.08) << h.what << " (module)";
        seen.push_back(luma(shown, at.pixel));
    }
    // The screenshot grows brighter from the umbra out through the penumbra.
    for (std::size_t i = 1; i < seen.size(); ++i)
        EXPECT_GT(seen[i], seen[i - 1]) << points[i].what << " vs " << points[i - 1].what;
    expectMatchesGolden("shadows_soft", shown);
}

}  // namespace
}  // namespace gnomon::screenshot
