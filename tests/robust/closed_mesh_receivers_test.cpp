// Receivers inside a closed mesh (docs/robustness.md, "Receivers inside a closed mesh"). The
// module culls closed triangles as shadow casters when the light sees their front face (Hunt
// and Mark 2008, section 5.2): exact for every point outside all closed meshes, which is all an
// eye outside them can see. Here, against the brute-force reference, a closed room (a box)
// with a floor and an occluder inside it and the ground outside:
//  (a) light inside, eye outside: everything visible is outside the room, shadowed by it;
//  (b) light and eye inside: the eye sees through the culled walls; inside, the occluder
//      shadows the floor and the rest of it is lit; outside, the walls shadow the ground;
//  (c) eye inside, light outside: the known limit. The walls between an inside receiver and
//      the light show it their front faces, so they are culled and the receiver is lit, where
//      in truth the room shadows it. The module must then agree with the reference under the
//      same culling (reference::crossings, Culling::kCasterBack), and with the truth outside.

#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "reference_compare.h"
#include "test_scenes.h"
#include "tie_policy.h"

namespace gnomon::testing {
namespace {

glm::mat4 at(const glm::vec3& p) {
    return glm::translate(glm::mat4(1.0f), p);
}

// Triangle ids of the room scene.
constexpr std::uint32_t kWalls = 12;      // 0..11: the closed box [-1, 1] x [0, 2] x [-1, 1]
constexpr std::uint32_t kInsideEnd = 22;  // 12..19 the floor at y = 0.2, 20..21 the occluder
constexpr std::uint32_t kFirstOccluder = 20;
bool insideRoom(std::uint32_t id) {
    return id >= kWalls && id < kInsideEnd;
}

TestScene room() {
    TestScene s;
    s.name = "closed room";
    s.add(transformed(box({1, 1, 1}), at({0, 1, 0})), true);
    s.add(grid({-0.9f, 0.2f, -0.9f}, {0, 0, 1.8f}, {1.8f, 0, 0}, 2, 2), false);
    s.add(grid({-0.3f, 1.0f, -0.3f}, {0, 0, 0.6f}, {0.6f, 0, 0}, 1, 1), false);
    s.add(grid({-8, -0.5f, -8}, {0, 0, 16}, {16, 0, 0}, 4, 4), false);  // the ground outside
    return s;
}

Camera sized(Camera c, std::uint32_t w, std::uint32_t h) {
    c.width = w;
    c.height = h;
    return c;
}

TEST(ClosedMeshReceivers, LightInsideEyeOutsideEverythingVisibleIsShadowed) {
    const TestScene s = room();
    const std::vector<Light> lights = {pointLight({0.3f, 1.5f, 0.2f}),
                                       spotLight({0.3f, 1.5f, 0.2f}, {0.2f, -1, 0.1f}, 160.0f)};
    for (const Camera& cam :
         {view({3, 4, 5}, {0, 1, 0}, 60.0f), view({-4, 0.5f, -3}, {0, 0.3f, 0}, 70.0f)}) {
        const ModuleFrame m = expectFrameMatchesReference("light inside, eye outside", s.input(),
                                                          sized(cam, 96, 72), lights);
        // The walls hide the inside; their outsides face away from the light; the ground is
        // behind them from the light.
        for (std::size_t i = 0; i < m.ids.size(); ++i) {
            ASSERT_FALSE(insideRoom(m.ids[i])) << "inside of a closed room seen at " << i;
            for (std::size_t l = 0; l < lights.size(); ++l)
                ASSERT_NE(m.masks[l * m.ids.size() + i], 255) << "pixel " << i << " light " << l;
        }
    }
}

TEST(ClosedMeshReceivers, LightAndEyeInsideTheOccluderShadowsTheFloorAndTheWallsTheGround) {
    const TestScene s = room();
    const std::vector<Light> lights = {pointLight({0.2f, 1.8f, 0.1f})};
    const Camera cam = sized(view({-0.7f, 1.6f, 0.8f}, {0.6f, -0.2f, -0.9f}, 100.0f), 128, 96);
    const ModuleFrame m =
        expectFrameMatchesReference("light and eye inside", s.input(), cam, lights);
    std::size_t floorLit = 0, floorShadowed = 0, ground = 0;
    for (std::size_t i = 0; i < m.ids.size(); ++i) {
        const std::uint32_t id = m.ids[i];
        ASSERT_TRUE(id == kNoTriangle || id >= kWalls) << "culled wall seen at " << i;
        if (id >= kInsideEnd && id != kNoTriangle) {
            ++ground;
            ASSERT_EQ(m.masks[i], 0) << "ground outside the room lit at " << i;
        } else if (id >= kWalls && id < kFirstOccluder) {
            (m.masks[i] == 255 ? floorLit : floorShadowed)++;
        }
    }
    std::printf("light and eye inside: floor %zu lit, %zu shadowed; ground %zu, all shadowed\n",
                floorLit, floorShadowed, ground);
    EXPECT_GT(floorLit, 0u);
    EXPECT_GT(floorShadowed, 0u);  // under the occluder
    EXPECT_GT(ground, 0u);         // seen through the culled walls
}

// The reference's answer under the module's caster culling: the facing test as the truth has
// it, then occluded iff a triangle other than the hit one, and not a closed one showing its
// front face to the light, crosses the segment. `tie` when a crossing or near miss is within
// the tie distance (facing ties are the truth's, judged by the caller).
struct CulledAnswer {
    std::uint8_t mask = 128;
    bool tie = false;
};
CulledAnswer culledAnswer(const reference::Triangles& tris, const reference::OriginView& fromLight,
                          const reference::EyeHit& h, const reference::ShadowHit& truth) {
    CulledAnswer a;
    if (!h.hit()) return a;
    if (truth.facingAway) {
        a.mask = 0;
        return a;
    }
    const glm::dvec3 q = h.point - fromLight.origin();
    bool occluded = false;
    for (const reference::Crossing& c :
         reference::crossings(fromLight, tris, q, reference::Culling::kCasterBack)) {
        if (c.triangle == h.triangle || !(c.t < 1.0)) continue;
        occluded = true;
        a.tie = a.tie || c.edge < kEyeTie || 1.0 - c.t < kEndTie;
    }
    for (std::size_t k = 0; k < fromLight.size(); ++k) {
        const reference::LineTest t = fromLight.test(k, q);
        if (k != h.triangle && t.t > 0.0 && t.t < 1.0 + kEndTie && std::abs(t.edge) < kEyeTie)
            a.tie = true;
    }
    a.mask = occluded ? 0 : 255;
    return a;
}

TEST(ClosedMeshReceivers, EyeInsideLightOutsideMatchesTheCulledReferenceNotTheTruthInside) {
    const TestScene s = room();
    const Light light = pointLight({3, 6, 2});
    const Camera cam = sized(view({-0.7f, 1.6f, 0.8f}, {0.6f, -0.2f, -0.9f}, 100.0f), 128, 96);
    SerialScheduler serial;
    const ModuleFrame m =
        renderWithModule(s.input(), cam, std::span<const Light>(&light, 1), Options{}, serial);
    ASSERT_TRUE(m.result.ok()) << m.result.message;
    const reference::Triangles tris = reference::toDouble(s.input());
    const reference::Frame ref =
        reference::renderFrame(tris, cam, std::span<const Light>(&light, 1));
    ASSERT_EQ(ref.eye.size(), m.ids.size());
    // Eye rays are not affected: the module sees what the reference sees.
    Tally eye = compareEye(ref, m);
    EXPECT_EQ(eye.beyondTies, 0u) << eye.summary();

    const reference::OriginView fromLight(tris, glm::dvec3(light.position));
    std::size_t insideLitAgainstTruth = 0, compared = 0, ties = 0;
    for (std::size_t i = 0; i < m.ids.size(); ++i) {
        const reference::EyeHit& h = ref.eye[i];
        // Background, or an eye tie (counted by compareEye).
        if (!h.hit() || m.ids[i] != h.triangle) continue;
        const reference::ShadowHit& truth = ref.shadows[0][i];
        const CulledAnswer culled = culledAnswer(tris, fromLight, h, truth);
        if (culled.tie || isShadowTie(h, truth, ref.camera.eye, light)) {
            ++ties;
            continue;
        }
        ++compared;
        ASSERT_EQ(m.masks[i], culled.mask) << "pixel " << i << " (triangle " << h.triangle
                                           << "): the module against the culled reference";
        const std::uint8_t want = reference::maskValue(h, truth);
        if (insideRoom(h.triangle)) {
            // Inside: lit through the culled walls, shadowed in truth (unless facing away).
            if (culled.mask == 255 && want == 0) ++insideLitAgainstTruth;
        } else {
            ASSERT_EQ(m.masks[i], want) << "pixel " << i << ": outside, the culling is exact";
        }
    }
    std::printf(
        "eye inside, light outside: %zu pixels compared, %zu ties; %zu inside pixels lit through "
        "the culled walls where the room shadows them in truth (docs/robustness.md)\n",
        compared, ties, insideLitAgainstTruth);
    EXPECT_LE(ties, m.ids.size() / 100);
    EXPECT_GT(insideLitAgainstTruth, 0u);  // the known limit is what this view shows
}

}  // namespace
}  // namespace gnomon::testing
