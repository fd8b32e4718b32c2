// The Embree reference itself, on hand-computed cases: before it judges Gnomon, it must give
// the CONTRACT's answers for culling, the excluded own triangle, alpha holes, the facing and
// cone rules and the ray's extent, and the band bookkeeping must count what it says.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "embree_frame.h"
#include "embree_scene.h"
#include "mask_agreement.h"
#include "test_scenes.h"

namespace gnomon::reference {
namespace {

using gnomon::testing::box;
using gnomon::testing::IndexedMesh;
using gnomon::testing::TestScene;

// The square [-1, 1]^2 in the plane z = 0, two triangles, counter-clockwise seen from +z (its
// front face looks along +z). Triangle 0 covers x > y, triangle 1 covers x < y.
IndexedMesh square(float z = 0.0f) {
    IndexedMesh m;
    m.positions = {{-1, -1, z}, {1, -1, z}, {1, 1, z}, {-1, 1, z}};
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

TestScene sceneOf(const IndexedMesh& mesh, bool closed) {
    TestScene s;
    s.add(mesh, closed);
    return s;
}

TEST(EmbreeScene, EyeRaysSeeOpenSurfacesFromBothSidesAndClosedOnesFromTheFront) {
    const TestScene open = sceneOf(square(), false);
    const TestScene closed = sceneOf(square(), true);
    EmbreeScene e(open.input()), c(closed.input());
    ASSERT_EQ(e.error(), "");
    ASSERT_EQ(c.error(), "");
    const glm::vec3 front(0.5f, -0.25f, 5.0f), back(0.5f, -0.25f, -5.0f);
    EmbreeHit h = e.intersect(front, {0, 0, -1});
    EXPECT_EQ(h.triangle, 0u);
    EXPECT_FLOAT_EQ(h.distance, 5.0f);
    EXPECT_EQ(e.intersect(back, {0, 0, 1}).triangle, 0u);
    EXPECT_EQ(c.intersect(front, {0, 0, -1}).triangle, 0u);
    EXPECT_FALSE(c.intersect(back, {0, 0, 1}).hit());  // back face of a closed mesh
    EXPECT_EQ(e.intersect({-0.5f, 0.25f, 5.0f}, {0, 0, -1}).triangle, 1u);
    EXPECT_FALSE(e.intersect({1.5f, 0.0f, 5.0f}, {0, 0, -1}).hit());
}

TEST(EmbreeScene, ShadowRaysCullClosedTrianglesTheLightSeesFromTheFront) {
    // A point below the square and a light above it: the light sees the square's front face.
    const glm::vec3 p(0.5f, -0.25f, -1.0f), light(0.5f, -0.25f, 3.0f);
    const glm::vec3 d = light - p;
    EmbreeScene open(sceneOf(square(), false).input());
    EmbreeScene frontLit(sceneOf(square(), true).input());
    EmbreeScene backLit(sceneOf(gnomon::testing::flipped(square()), true).input());
    EXPECT_TRUE(open.occluded(p, d, 0.0f, 1.0f, kNoTriangle));
    EXPECT_FALSE(frontLit.occluded(p, d, 0.0f, 1.0f, kNoTriangle));
    EXPECT_TRUE(backLit.occluded(p, d, 0.0f, 1.0f, kNoTriangle));
    // The same segment cast the other way round (from above) sees the front face first.
    EXPECT_TRUE(frontLit.occluded(light, -d, 0.0f, 1.0f, kNoTriangle));
    const EmbreeHit o = backLit.nearestOccluder(p, d, 0.0f, 1.0f, kNoTriangle);
    EXPECT_EQ(o.triangle, 0u);
    EXPECT_FLOAT_EQ(o.distance, 0.25f);  // z = 0 is a quarter of the way from -1 to 3
}

TEST(EmbreeScene, ShadowRaysSkipTheirOwnTriangleAndStayWithinTheirExtent) {
    EmbreeScene e(sceneOf(square(), false).input());
    const glm::vec3 p(0.5f, -0.25f, -1.0f), d(0.0f, 0.0f, 4.0f);
    EXPECT_FALSE(e.occluded(p, d, 0.0f, 1.0f, 0u));  // the ray crosses triangle 0 only
    EXPECT_TRUE(e.occluded(p, d, 0.0f, 1.0f, 1u));
    EXPECT_FALSE(e.occluded(p, d, 0.0f, 0.2f, kNoTriangle));  // stops short of z = 0
    EXPECT_FALSE(e.occluded(p, d, 0.3f, 1.0f, kNoTriangle));  // starts beyond it
}

TEST(EmbreeScene, CrossingsListEveryTriangleWithWhyItDoesNotCount) {
    // Two parallel closed squares: at z = 0 facing -z (towards the ray's origin), at z = 1
    // facing +z (away from it).
    TestScene s;
    s.add(gnomon::testing::flipped(square(0.0f)), true);
    s.add(square(1.0f), true);
    EmbreeScene e(s.input());
    const std::vector<EmbreeCrossing> c =
        e.crossings({0.5f, -0.25f, -1.0f}, {0, 0, 1}, 0.0f, 10.0f, 0u);
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c[0].triangle, 0u);
    EXPECT_FLOAT_EQ(c[0].t, 1.0f);
    EXPECT_TRUE(c[0].excluded);
    EXPECT_FALSE(c[0].culled);  // seen from its front
    EXPECT_EQ(c[1].triangle, 2u);
    EXPECT_FLOAT_EQ(c[1].t, 2.0f);
    EXPECT_TRUE(c[1].culled);  // seen from behind
}

TEST(EmbreeScene, AlphaHolesLetRaysThroughOnBothSides) {
    TestScene s = sceneOf(square(), true);  // closed is ignored on alpha-tested triangles
    std::vector<glm::vec2> uvs;
    for (const glm::vec3& p : s.positions)
        uvs.push_back({0.5f * (p.x + 1.0f), 0.5f * (p.y + 1.0f)});
    const std::uint8_t alpha[2] = {0, 255};  // left half transparent
    const AlphaMask mask{alpha, 2, 1, 0.5f};
    const std::vector<std::uint16_t> which = {0, 0};
    TriangleInput in = s.input();
    in.uvs = uvs.data();
    in.alphaMask = which.data();
    in.alphaMasks = std::span<const AlphaMask>(&mask, 1);
    EmbreeScene e(in);
    ASSERT_EQ(e.error(), "");
    EXPECT_FALSE(e.intersect({-0.5f, -0.7f, 5.0f}, {0, 0, -1}).hit());
    EXPECT_EQ(e.intersect({0.5f, -0.7f, 5.0f}, {0, 0, -1}).triangle, 0u);
    EXPECT_EQ(e.intersect({0.5f, -0.7f, -5.0f}, {0, 0, 1}).triangle, 0u);  // two-sided
    EXPECT_FALSE(e.occluded({-0.5f, 0.7f, -1.0f}, {0, 0, 4}, 0.0f, 1.0f, kNoTriangle));
    EXPECT_TRUE(e.occluded({0.5f, 0.7f, -1.0f}, {0, 0, 4}, 0.0f, 1.0f, kNoTriangle));
    // Wrap-around addressing: u = 1.25 is texel 0 again (transparent).
    for (glm::vec2& uv : uvs)
        uv.x += 1.0f;
    EmbreeScene wrapped(in);
    EXPECT_FALSE(wrapped.intersect({-0.5f, -0.7f, 5.0f}, {0, 0, -1}).hit());
    EXPECT_TRUE(wrapped.intersect({0.5f, -0.7f, 5.0f}, {0, 0, -1}).hit());
}

// A ground square at z = 0 (facing +z) seen from above, a small closed box above it.
struct GroundAndBox {
    TestScene scene;
    GroundAndBox() {
        scene.add(gnomon::testing::grid({-4, -4, 0}, {8, 0, 0}, {0, 8, 0}, 1, 1), false);
        scene.add(gnomon::testing::transformed(box(glm::vec3(0.5f)),
                                               glm::translate(glm::mat4(1.0f), {0, 0, 2})),
                  true);  // the unit box centred at (0, 0, 2)
    }
};

TEST(ShadowQuery, FacingConeAndOcclusionFollowTheContract) {
    GroundAndBox g;
    EmbreeScene e(g.scene.input());
    const glm::dvec3 eye(0.0, -3.0, 6.0);
    const glm::dvec3 under(0.1, 0.05, 0.0), aside(3.0, 0.0, 0.0);
    const std::uint32_t ground = 0;  // both lie in triangle 0 (x > y)
    Light above = gnomon::testing::pointLight({0.0f, 0.0f, 5.0f});
    EXPECT_EQ(shadowQuery(e, above, eye, ground, under).cause, ShadowCause::kOccluded);
    EXPECT_EQ(shadowQuery(e, above, eye, ground, aside).cause, ShadowCause::kLit);
    // The eye sees the ground from above, so a light below it faces the ground's far side.
    const Light below = gnomon::testing::pointLight({0.0f, 0.0f, -5.0f});
    const ShadowAnswer away = shadowQuery(e, below, eye, ground, aside);
    EXPECT_EQ(away.cause, ShadowCause::kFacingAway);
    EXPECT_FALSE(away.rayCast);
    // Seen from below, the same light is in front: lit (nothing is under the ground).
    EXPECT_EQ(shadowQuery(e, below, {0.0, -3.0, -6.0}, ground, aside).cause, ShadowCause::kLit);
    // A spot straight down with a 60 degree cone reaches 5 tan 30 = 2.89 from its axis.
    const Light spot = gnomon::testing::spotLight({3.0f, 0.0f, 5.0f}, {0, 0, -1}, 60.0f);
    EXPECT_EQ(shadowQuery(e, spot, eye, ground, aside).cause, ShadowCause::kLit);
    EXPECT_EQ(shadowQuery(e, spot, eye, ground, {0.0, -0.5, 0.0}).cause, ShadowCause::kOutsideCone);
    // A range of 5.5 reaches (2, 0, 0) at 5.39, not (3, 0, 0) at 5.83.
    Light ranged = above;
    ranged.range = 5.5f;
    EXPECT_EQ(shadowQuery(e, ranged, eye, ground, {2.0, 0.0, 0.0}).cause, ShadowCause::kLit);
    EXPECT_EQ(shadowQuery(e, ranged, eye, ground, aside).cause, ShadowCause::kOutOfRange);
    // The sun straight down: under the box is shadowed, beside it lit.
    Light sun;
    sun.type = LightType::kDirectional;
    sun.direction = {0.0f, 0.0f, -2.0f};
    EXPECT_EQ(shadowQuery(e, sun, eye, ground, under).cause, ShadowCause::kOccluded);
    EXPECT_EQ(shadowQuery(e, sun, eye, ground, aside).cause, ShadowCause::kLit);
    // Tilted 45 degrees along +x: the box's shadow moves to x in [1, 3].
    sun.direction = {1.0f, 0.0f, -1.0f};
    EXPECT_EQ(shadowQuery(e, sun, eye, ground, {2.0, -0.2, 0.0}).cause, ShadowCause::kOccluded);
    EXPECT_EQ(shadowQuery(e, sun, eye, ground, under).cause, ShadowCause::kLit);
}

TEST(ShadowQuery, AClosedBoxAroundALightDarkensEverythingOutside) {
    GroundAndBox g;
    EmbreeScene e(g.scene.input());
    const Light inside = gnomon::testing::pointLight({0.1f, -0.2f, 2.05f});
    const glm::dvec3 eye(0.0, -3.0, 6.0);
    for (double x = -3.9; x < 4.0; x += 0.37) {
        for (double y = -3.9; y < 4.0; y += 0.41) {
            const std::uint32_t tri = x > y ? 0u : 1u;
            EXPECT_EQ(shadowQuery(e, inside, eye, tri, {x, y, 0.0}).cause, ShadowCause::kOccluded)
                << x << ", " << y;
        }
    }
}

TEST(EmbreeFrame, PixelRaysAndHitPointsFollowTheContract) {
    Camera c = gnomon::testing::view({0.1f, 0.0f, 1.0f}, {0.1f, 0.0f, 0.0f}, 90.0f);
    c.width = 4;
    c.height = 2;
    const PixelRays r = pixelRays(c);
    // Pixel (3, 0): centre 1.5 pixels right and 0.5 up of the middle; a pixel is tan 45 / 1.
    const glm::dvec3 d = r.direction(3, 0);
    const glm::dvec3 expected = glm::normalize(glm::dvec3(1.5, 0.5, -1.0));
    EXPECT_NEAR(glm::length(d - expected), 0.0, 1e-15);
    EmbreeScene e(sceneOf(square(), false).input());
    const glm::dvec3 p = hitPoint(e, r.eye, d, 0);
    EXPECT_NEAR(glm::length(p - glm::dvec3(1.6, 0.5, 0.0)), 0.0, 1e-7);  // eye is float
    const EyeImage img = [&] {
        SerialScheduler serial;
        return traceEyeImage(e, c, serial);
    }();
    // The rays meet z = 0 at x = 0.1 + (-1.5, -0.5, 0.5, 1.5), y = +-0.5: the outer columns
    // miss the square; (-0.4, 0.5) is in triangle 1 (x < y), the others in triangle 0.
    const std::vector<std::uint32_t> ids = {kNoTriangle, 1, 0, kNoTriangle,
                                            kNoTriangle, 0, 0, kNoTriangle};
    EXPECT_EQ(img.ids, ids);
    EXPECT_NEAR(img.depth[1], std::sqrt(1.5), 1e-6);
}

TEST(MaskAgreement, SplitsDifferencesByTheReferenceEdgeBand) {
    // 5 x 3: the reference is lit left of column 2 and shadowed from it on; a background pixel
    // at the bottom right.
    const std::vector<std::uint8_t> ref = {255, 255, 0, 0, 0,  //
                                           255, 255, 0, 0, 0,  //
                                           255, 255, 0, 0, 128};
    std::vector<std::uint8_t> other = ref;
    other[0] = 0;     // away from the band (column 0)
    other[6] = 0;     // in the band (column 1 touches column 2)
    other[9] = 255;   // column 4 of row 1 touches the background pixel: in the band
    other[13] = 128;  // background in `other`: not compared
    const MaskAgreement a = compareMasks(ref, other, 5, 3);
    EXPECT_EQ(a.compared, 13u);
    EXPECT_EQ(a.differ, 3u);
    EXPECT_EQ(a.awayDiffer, 1u);
    // Columns 1 and 2 of every row, and the pixels around the background one (3 and 4 of row
    // 1, 3 of row 2) minus the one not compared.
    EXPECT_EQ(a.inBand, 6u + 2u);
    EXPECT_TRUE(inEdgeBand(ref, 5, 3, 4, 1));
    EXPECT_FALSE(inEdgeBand(ref, 5, 3, 0, 0));
    const std::vector<std::uint8_t> onlyTop = {1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    EXPECT_EQ(compareMasks(ref, other, 5, 3, onlyTop).differ, 1u);
}

}  // namespace
}  // namespace gnomon::reference
