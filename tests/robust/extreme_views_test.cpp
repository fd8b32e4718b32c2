// Extreme but valid cameras against the brute-force reference: inside a closed and an open
// box, standing on a surface and on a vertex, nearly along `up` (exactly along it is a clear
// error), fields of view from 1 to 179 degrees, 1-pixel images and a 4096 x 4096 image.

#include <chrono>
#include <cmath>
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

TEST(ExtremeViews, CameraInsideAClosedBoxSeesThroughItsCulledInsideAndAnOpenOneSeesWalls) {
    // The eye inside a closed box (ids 0..11) with the ground and a second box outside it.
    // Closed, its walls are back faces from inside: culled, the eye sees out. Nothing that
    // can be seen lies inside the box (docs/robustness.md: a receiver inside a closed mesh is
    // not shadowed by it, as its front faces are culled as casters).
    TestScene closed;
    closed.add(box({1, 1, 1}), true);
    closed.add(grid({-8, -3, -8}, {0, 0, 16}, {16, 0, 0}, 4, 4), false);
    closed.add(transformed(box({0.5f, 0.5f, 0.5f}), glm::translate(glm::mat4(1.0f), {4, -2.5f, 1})),
               true);
    closed.lights = {pointLight({3, 5, 2}), spotLight({-2, 4, -1.5f}, {2, -3, 1.5f}, 60.0f)};
    TestScene open = closed;
    std::fill(open.flags.begin(), open.flags.end(), std::uint8_t(0));
    for (const glm::vec3 target : {glm::vec3(3, -1.5f, 0.5f), glm::vec3(-2, -3, -3)}) {
        const Camera cam = sized(view({0.2f, 0.1f, 0.1f}, target, 70.0f), 128, 96);
        const ModuleFrame c =
            expectFrameMatchesReference("inside closed box", closed.input(), cam, closed.lights);
        const ModuleFrame o =
            expectFrameMatchesReference("inside open box", open.input(), cam, open.lights);
        for (std::size_t i = 0; i < c.ids.size(); ++i) {
            ASSERT_TRUE(c.ids[i] == kNoTriangle || c.ids[i] >= 12) << "culled wall seen at " << i;
            ASSERT_LT(o.ids[i], 12u) << "open walls surround the eye: pixel " << i;
        }
    }
}

TEST(ExtremeViews, EyeOnAPlaneAndOnAVertex) {
    // A ground whose vertices are exact (multiples of 2), a box on it, and the eye at a ground
    // vertex, then in the middle of a ground triangle: the ground is edge-on (invisible).
    TestScene s;
    s.add(grid({-4, 0, -4}, {0, 0, 8}, {8, 0, 0}, 4, 4), false);
    s.add(transformed(box({0.5f, 0.5f, 0.5f}), glm::translate(glm::mat4(1.0f), {1, 0.5f, -2})),
          true);
    s.lights = {pointLight({-1, 3, 1}), spotLight({2, 2, 1}, {-0.5f, -1, -1}, 70.0f)};
    for (const glm::vec3 eye : {glm::vec3(0, 0, 0), glm::vec3(0.5f, 0, 0.25f)}) {
        const Camera cam = sized(view(eye, {1, 0.3f, -2}, 60.0f), 96, 64);
        const ModuleFrame m =
            expectFrameMatchesReference("eye on the ground", s.input(), cam, s.lights);
        for (std::uint32_t id : m.ids)
            ASSERT_TRUE(id == kNoTriangle || id >= 32) << "the edge-on ground is visible";
    }
}

TEST(ExtremeViews, LookingExactlyAlongUpIsAClearErrorAndNearlyAlongItRenders) {
    const TestScene s = generatedScene("boxes");
    SerialScheduler serial;
    for (const glm::vec3 up : {glm::vec3(0, 1, 0), glm::vec3(0, -3, 0)}) {
        const Camera cam = sized(view({0, 5, 0}, {0, 0, 0}, 60.0f, up), 32, 32);
        const ModuleFrame m = renderWithModule(s.input(), cam, s.lights, {}, serial);
        EXPECT_EQ(m.result.status, Status::kInvalidArgument);
        EXPECT_NE(m.result.message.find("up parallel"), std::string::npos) << m.result.message;
    }
    // Up tilted off the view axis by 1e-2 and 1e-4 radians: a valid basis, built in float by
    // the module and in double by the reference.
    for (const float tilt : {1e-2f, 1e-4f}) {
        const Camera cam =
            sized(view({0, 5, 0}, {0, 0, 0}, 60.0f, {std::sin(tilt), std::cos(tilt), 0}), 96, 96);
        expectFrameMatchesReference("up tilted " + std::to_string(tilt), s.input(), cam, s.lights);
    }
}

TEST(ExtremeViews, FieldsOfViewFromOneTo179Degrees) {
    const TestScene s = generatedScene("boxes");
    // 1 degree aimed at a box edge and its shadow on the ground; wide ones from view 0.
    expectFrameMatchesReference("fov 1", s.input(),
                                sized(view({3.5f, 2.5f, 4.0f}, {0.9f, 0.4f, 0.3f}, 1.0f), 96, 96),
                                s.lights);
    for (const float fov : {170.0f, 179.0f}) {
        Camera cam = s.views[0];
        cam.fovYDegrees = fov;
        expectFrameMatchesReference("fov " + std::to_string(int(fov)), s.input(),
                                    sized(cam, 128, 96), s.lights);
    }
}

TEST(ExtremeViews, OnePixelAndOnePixelWideImages) {
    const TestScene s = generatedScene("boxes");
    for (std::size_t v = 0; v < s.views.size(); ++v) {
        for (const auto& [w, h] : {std::pair{1u, 1u}, std::pair{1u, 37u}, std::pair{53u, 1u}}) {
            const std::string label =
                "view " + std::to_string(v) + " " + std::to_string(w) + "x" + std::to_string(h);
            // One pixel is no sample to count ties in: any tie at all is allowed there.
            expectFrameMatchesReference(label, s.input(), sized(s.views[v], w, h), s.lights, {},
                                        {.maxTieFraction = 1.0});
        }
    }
}

TEST(ExtremeViews, LargeImage4096SquaredAtSampledPixels) {
    // 4096, not 8192: a serial 8192^2 frame of this scene takes ~12 s in Release (more under
    // the sanitizers); tests/robust/cli_test.cpp renders 8192^2 through gnomon-render.
    const TestScene s = generatedScene("boxes");
    const Camera cam = sized(s.views[0], 4096, 4096);
    SerialScheduler serial;
    const auto t0 = std::chrono::steady_clock::now();
    const ModuleFrame m = renderWithModule(s.input(), cam, s.lights, {}, serial);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(m.result.ok()) << m.result.message;
    std::printf(
        "[large image] 4096 x 4096, %zu triangles, %zu lights: %.0f ms (serial), grids "
        "%zu bytes\n",
        s.triangleCount(), s.lights.size(), ms, m.stats.gridBytes);
    EXPECT_EQ(m.stats.eyeRays, 4096ull * 4096ull);
    const std::vector<std::uint32_t> pixels = samplePixels(cam.width, cam.height, 64, 20000);
    expectPixelsMatchReference("4096 x 4096", s.input(), cam, s.lights, m, pixels);
}

}  // namespace
}  // namespace gnomon::testing
