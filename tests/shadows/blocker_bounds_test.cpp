// The point and spot grids leave out the triangles that cannot block a shadow ray to anything
// the view sees (grid/receiver_bounds.h: blockerBounds). Held against the brute-force
// reference where an occluder lies outside the view but between the light and what it sees
// (a box of the receivers alone would drop it), and against a scene without the triangles
// that can block nothing (they must add no reference to any grid).

#include <cstddef>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "frame_compare.h"
#include "test_scenes.h"

namespace gnomon::testing {
namespace {

constexpr std::uint8_t kShadowed = 0;

// An open floor seen from above at a slant; a box well above the part in view, outside the
// view frustum (63 degrees off the view axis; its half-angles are 15 and 20), under a point and
// a spot light higher still.
TestScene floorUnderAnOccluderOutOfView() {
    TestScene s;
    s.name = "occluder_out_of_view";
    s.add(grid({-4.0f, 0.0f, -2.0f}, {0.0f, 0.0f, 8.0f}, {8.0f, 0.0f, 0.0f}, 8, 8), false);
    s.add(transformed(box({0.6f, 0.3f, 0.6f}),
                      glm::translate(glm::mat4(1.0f), glm::vec3(0.2f, 5.0f, 2.0f))),
          true);
    s.views = {view({0.0f, 3.0f, 6.0f}, {0.0f, 0.0f, 2.0f}, 30.0f)};
    s.lights = {pointLight({0.0f, 10.0f, 2.0f}),
                spotLight({0.5f, 9.0f, 1.5f}, {0.0f, -1.0f, 0.05f}, 50.0f)};
    return s;
}

TEST(BlockerBounds, AnOccluderOutsideTheViewStillShadowsWhatItSees) {
    const TestScene s = floorUnderAnOccluderOutOfView();
    expectMasksMatchReference(s, 80, 60);

    // The box's shadow falls in view for both lights: without it no mask pixel would be dark.
    Camera cam = s.views[0];
    cam.width = 80;
    cam.height = 60;
    SerialScheduler serial;
    const ModuleFrame m = renderWithModule(s.input(), cam, s.lights, Options{}, serial);
    ASSERT_TRUE(m.result.ok()) << m.result.message;
    const std::size_t n = std::size_t(cam.width) * cam.height;
    for (std::size_t l = 0; l < s.lights.size(); ++l) {
        std::size_t shadowed = 0;
        for (std::size_t i = 0; i < n; ++i)
            shadowed += m.ids[i] != kNoTriangle && m.masks[l * n + i] == kShadowed;
        EXPECT_GT(shadowed, 50u) << "light " << l;
    }
    // And the box is out of view: every visible triangle is the floor's.
    const std::uint32_t floorTriangles = 8 * 8 * 2;
    std::size_t boxSeen = 0;
    for (std::size_t i = 0; i < n; ++i)
        boxSeen += m.ids[i] != kNoTriangle && m.ids[i] >= floorTriangles;
    EXPECT_EQ(boxSeen, 0u);
}

TEST(BlockerBounds, TrianglesThatCanBlockNoVisibleRayAddNoReferences) {
    const TestScene s = floorUnderAnOccluderOutOfView();
    // Behind the camera and beside the lights, far outside the box around them and what the
    // view sees: a blob of 1280 triangles (closed, but some face away from each light).
    TestScene more = s;
    more.add(transformed(blob(3, 0.2f, 0.5f),
                         glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 2.0f, 30.0f))),
             true);
    Camera cam = s.views[0];
    cam.width = 80;
    cam.height = 60;
    SerialScheduler serial;
    Options fixed;
    fixed.adaptLightResolution = false;  // the same grids in both, whatever their counts
    ShadowSystem a(fixed), b(fixed);
    const ModuleFrame without = renderWithModule(a, s.input(), cam, s.lights, serial);
    const ModuleFrame with = renderWithModule(b, more.input(), cam, more.lights, serial);
    ASSERT_TRUE(without.result.ok()) << without.result.message;
    ASSERT_TRUE(with.result.ok()) << with.result.message;
    ASSERT_EQ(with.stats.lights.size(), s.lights.size());
    for (std::size_t l = 0; l < s.lights.size(); ++l)
        EXPECT_EQ(with.stats.lights[l].triangleRefs, without.stats.lights[l].triangleRefs)
            << "light " << l;
    EXPECT_GT(without.stats.lightTriangleRefs, 0u);
    EXPECT_EQ(with.masks, without.masks);
}

}  // namespace
}  // namespace gnomon::testing
