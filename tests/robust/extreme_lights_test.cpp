// Extreme but valid lights against the brute-force reference: a light in the plane of the
// ground, at a vertex, on the face and at the corner of a closed box, inside a closed and an
// open sphere, and one triangle that covers the whole screen and every cell of a spot light's
// grid (a plane cannot cover a whole cube map: it covers one face and half of four others,
// which a light just above it does).

#include <algorithm>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "reference_compare.h"
#include "test_scenes.h"

namespace gnomon::testing {
namespace {

Camera sized(Camera c, std::uint32_t w, std::uint32_t h) {
    c.width = w;
    c.height = h;
    return c;
}

glm::mat4 at(const glm::vec3& p) {
    return glm::translate(glm::mat4(1.0f), p);
}

// Ground y = 0 with exact vertices (multiples of 2), two closed boxes standing on it.
constexpr std::uint32_t kGroundTriangles = 32;
TestScene groundAndBoxes() {
    TestScene s;
    s.name = "ground and boxes";
    s.add(grid({-4, 0, -4}, {0, 0, 8}, {8, 0, 0}, 4, 4), false);
    s.add(transformed(box({0.5f, 0.5f, 0.5f}), at({1, 0.5f, -2})), true);
    s.add(transformed(box({0.25f, 1.0f, 0.25f}), at({-1.5f, 1.0f, 0.5f})), true);
    s.views = {view({3, 4, 5}, {0, 0, -1}, 60.0f), view({-4, 2.5f, -4}, {0, 0.5f, 0}, 70.0f)};
    return s;
}

TEST(ExtremeLights, LightInTheGroundPlaneLeavesTheGroundEdgeOnAndShadowed) {
    const TestScene s = groundAndBoxes();
    // In a ground triangle, on a ground edge, at a ground vertex.
    for (const glm::vec3 p : {glm::vec3(0.5f, 0, 0.25f), glm::vec3(1, 0, 0), glm::vec3(2, 0, -2)}) {
        const std::vector<Light> lights = {pointLight(p), spotLight(p, {0.3f, 1, -0.2f}, 120.0f)};
        for (std::size_t v = 0; v < s.views.size(); ++v) {
            // The whole ground is edge-on to the light: every ground pixel is a facing tie by
            // construction, so the tie fraction is not limited here; the answer still has to
            // be the CONTRACT's (edge-on counts as facing away: shadowed), checked below.
            const ModuleFrame m = expectFrameMatchesReference(
                "light in the ground plane view " + std::to_string(v), s.input(),
                sized(s.views[v], 96, 72), lights, {}, {.maxTieFraction = 1.0});
            for (std::size_t i = 0; i < m.ids.size(); ++i) {
                if (m.ids[i] >= kGroundTriangles) continue;
                for (std::size_t l = 0; l < lights.size(); ++l)
                    ASSERT_EQ(m.masks[l * m.ids.size() + i], 0) << "pixel " << i << " light " << l;
            }
        }
    }
}

TEST(ExtremeLights, LightOnTheFaceAndAtTheCornerOfAClosedBox) {
    const TestScene s = groundAndBoxes();
    // Centre of the top face of box 1 (on the diagonal its two triangles share), its corner,
    // the middle of a side face.
    for (const glm::vec3 p :
         {glm::vec3(1, 1, -2), glm::vec3(1.5f, 1, -1.5f), glm::vec3(0.5f, 0.5f, -2)}) {
        const std::vector<Light> lights = {pointLight(p), spotLight(p, {-1, -0.5f, 1}, 100.0f)};
        for (std::size_t v = 0; v < s.views.size(); ++v) {
            // The faces through the light are edge-on to it: ties by construction.
            expectFrameMatchesReference("light on a box view " + std::to_string(v), s.input(),
                                        sized(s.views[v], 96, 72), lights, {},
                                        {.maxTieFraction = 0.25});
        }
    }
}

TEST(ExtremeLights, LightInsideAClosedSphereShadowsEverythingOutside) {
    TestScene s = groundAndBoxes();
    s.add(transformed(icosphere(2), at({0, 1.2f, 0})), true);
    const std::vector<Light> lights = {pointLight({0.1f, 1.3f, 0.05f}),
                                       spotLight({0.1f, 1.3f, 0.05f}, {0, -1, 0.2f}, 150.0f)};
    Camera inside = view({-0.2f, 1.0f, 0.3f}, {1, 0.2f, -2}, 80.0f);
    for (const Camera& cam : {s.views[0], s.views[1], inside}) {
        const ModuleFrame m = expectFrameMatchesReference("light inside a closed sphere", s.input(),
                                                          sized(cam, 96, 72), lights);
        // Outside, everything is behind the sphere from the light, and the sphere's outside
        // faces away from it; from inside, its walls are culled (closed) and the eye sees out.
        for (std::uint8_t v : m.masks)
            ASSERT_NE(v, 255);
    }
    // Two-sided, the same sphere shows its inside walls, lit, to an eye inside it.
    TestScene open = s;
    std::fill(open.flags.begin(), open.flags.end(), std::uint8_t(0));
    const ModuleFrame m = expectFrameMatchesReference("light inside an open sphere", open.input(),
                                                      sized(inside, 96, 72), lights);
    const std::size_t lit = std::count(m.masks.begin(), m.masks.end(), std::uint8_t(255));
    EXPECT_GT(lit, m.masks.size() / 2);
}

TEST(ExtremeLights, OneTriangleCoversTheScreenAndEverySpotCell) {
    TestScene s;
    s.name = "one huge triangle";
    // +-30: larger still works, but the module interpolates hit points from world-space
    // vertices, so its point error (and shadow-ray offset) grows with them: at +-3000 a shadow
    // edge moves by ~1e-3, beyond the reference's tie bound (docs/robustness.md).
    IndexedMesh huge;
    huge.positions = {{-30, 0, 10}, {30, 0, 10}, {0, 0, -30}};
    huge.indices = {0, 1, 2};
    s.add(huge, false);
    const Camera cam = sized(view({0, 2, 0}, {0.3f, 0, -0.2f}, 90.0f), 128, 96);
    // A 150-degree spot 1 above it: the cone's footprint (radius 3.7) is all triangle.
    const std::vector<Light> spot = {spotLight({0.2f, 1, 0.1f}, {0, -1, 0}, 150.0f)};
    Options options;
    options.spotResolution = 64;
    const ModuleFrame alone =
        expectFrameMatchesReference("one huge triangle, spot", s.input(), cam, spot, options);
    // Every spot cell holds the triangle, unless the grid is fitted to the visible receivers.
    EXPECT_LE(alone.stats.lightTriangleRefs, 64u * 64u);
    std::printf("[huge triangle] spot grid references: %llu of %u cells\n",
                (unsigned long long)alone.stats.lightTriangleRefs, 64u * 64u);
    EXPECT_EQ(alone.stats.eyeTriangleRefs, 2u * 2u) << "and in every eye tile";
    for (std::size_t i = 0; i < alone.ids.size(); ++i)
        ASSERT_EQ(alone.ids[i], 0u) << "pixel " << i << " misses the triangle";

    // A point light 1e-3 above it: the triangle fills the -y face and half of four others.
    const std::vector<Light> point = {pointLight({0.2f, 1e-3f, 0.1f})};
    options.cubeFaceResolution = 32;
    const ModuleFrame p = expectFrameMatchesReference("one huge triangle, point light 1e-3 above",
                                                      s.input(), cam, point, options);
    EXPECT_LE(p.stats.lightTriangleRefs, 32u * 32u + 4u * 32u * 17u);

    // With occluders between the lights and it, shadows on a triangle that fills every cell.
    s.add(grid({-0.5f, 0.5f, -0.5f}, {1, 0, 0}, {0, 0, 1}, 3, 3), false);
    s.add(transformed(box({0.2f, 0.2f, 0.2f}), at({0.8f, 0.3f, -0.6f})), true);
    const std::vector<Light> both = {spot[0], pointLight({0.2f, 1.5f, 0.1f})};
    const ModuleFrame o = expectFrameMatchesReference("one huge triangle with occluders", s.input(),
                                                      cam, both, options);
    const std::size_t shadowed = std::count(o.masks.begin(), o.masks.end(), std::uint8_t(0));
    EXPECT_GT(shadowed, o.masks.size() / 20);
}

}  // namespace
}  // namespace gnomon::testing
