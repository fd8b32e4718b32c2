// Extreme but valid geometry against the brute-force reference: 200,000 and 1,000,000 tiny
// triangles inside one eye tile (~50 and ~250 triangles behind every pixel of the cloud; the
// O(rays x triangles) reference checks fewer rays of the million), and a scene placed around
// 1e6 from the origin, where float positions are quantised to 1/16.

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "brute_force_tracer.h"
#include "reference_compare.h"
#include "test_scenes.h"

namespace gnomon::testing {
namespace {

Camera sized(Camera c, std::uint32_t w, std::uint32_t h) {
    c.width = w;
    c.height = h;
    return c;
}

// `count` tiny triangles in the centre eye tile of a 3 x 3 tile image (tile 64); the reference
// checks the pixels `sampled` picks in that tile.
template <class Sampled>
void tinyTrianglesInOneTile(std::size_t count, const char* what, double maxTieFraction,
                            Sampled&& sampled) {
    constexpr float kSize = 0.004f;
    // The eye looks at the cloud from 8 away with a 20-degree field of view: one pixel is
    // ~0.014 across there, the cloud (0.5 wide) covers ~36 pixels in the middle of the centre
    // tile (64..127), away from its borders.
    const Camera cam = sized(view({0, 0, 8}, {0, 0, 0}, 20.0f), 192, 192);
    TestScene s;
    s.name = "tiny triangles";
    std::mt19937 rng(12345);
    std::uniform_real_distribution<float> pos(-0.25f, 0.25f), dir(-1.0f, 1.0f);
    s.positions.reserve(3 * count + 64);
    // One draw per statement: the order of evaluation of a constructor's arguments is the
    // compiler's (GCC and clang differ), and the scene must be the same under both.
    auto draw = [&](std::uniform_real_distribution<float>& d) {
        glm::vec3 v;
        v.x = d(rng);
        v.y = d(rng);
        v.z = d(rng);
        return v;
    };
    for (std::size_t i = 0; i < count; ++i) {
        const glm::vec3 c = draw(pos);
        const glm::vec3 a = draw(dir);
        const glm::vec3 b = draw(dir);
        s.positions.insert(s.positions.end(), {c, c + kSize * a, c + kSize * b});
        s.flags.push_back(0);
    }
    // A ground behind the cloud catches its shadow.
    s.add(grid({-3, -3, -1}, {6, 0, 0}, {0, 6, 0}, 2, 2), false);
    const std::vector<Light> lights = {pointLight({1.5f, 2, 3}),
                                       spotLight({-1, -1.5f, 3}, {0.3f, 0.4f, -1}, 40.0f)};
    SerialScheduler serial;
    const ModuleFrame m = renderWithModule(s.input(), cam, lights, {}, serial);
    ASSERT_TRUE(m.result.ok()) << m.result.message;
    std::printf(
        "[tiny triangles] %zu triangles: %llu eye refs, %llu light refs, %zu grid bytes, "
        "%llu skipped\n",
        s.triangleCount(), (unsigned long long)m.stats.eyeTriangleRefs,
        (unsigned long long)m.stats.lightTriangleRefs, m.stats.gridBytes,
        (unsigned long long)m.stats.skippedTriangles);
    // Random corners may be nearly collinear but not exactly: nothing is skipped, and every
    // tiny triangle sits in the centre tile alone (the ground's 8 add at most 9 tiles each).
    EXPECT_EQ(m.stats.skippedTriangles, 0u);
    EXPECT_GE(m.stats.eyeTriangleRefs, count);
    EXPECT_LE(m.stats.eyeTriangleRefs, count + 8 * 9);

    std::vector<std::uint32_t> pixels;
    for (std::uint32_t y = 64; y < 128; ++y)
        for (std::uint32_t x = 64; x < 128; ++x)
            if (sampled(x, y)) pixels.push_back(y * 192 + x);
    // Dozens of triangles behind each pixel put an edge within the tie distance of many rays:
    // ties are intrinsic to the density here (200k: measured 15% of eye rays, 5% of shadow rays).
    expectPixelsMatchReference(what, s.input(), cam, lights, m, pixels,
                               {.maxTieFraction = maxTieFraction});
}

TEST(ExtremeGeometry, TwoHundredThousandTinyTrianglesInOneTile) {
    // Every pixel of the cloud's row and column through the tile's centre and a grid of every
    // 4th pixel of the tile (~1100 rays of 200k triangles each).
    tinyTrianglesInOneTile(200000, "200k tiny triangles in one tile", 0.3,
                           [](std::uint32_t x, std::uint32_t y) {
                               return (x % 4 == 0 && y % 4 == 0) || x == 96 || y == 96;
                           });
}

TEST(ExtremeGeometry, OneMillionTinyTrianglesInOneTile) {
    // ~250 triangles behind each pixel of the cloud. The reference is O(rays x triangles), so
    // it checks fewer rays: every 8th pixel of the cloud's rows and columns through the centre
    // and a grid of every 16th pixel of the tile (20 rays of a million triangles each). With
    // five times the density of the 200k cloud, up to a third of the eye rays pass within the
    // tie distance of some edge (3 and 7 of the 20 in two clouds drawn): the tie fraction
    // allowed is wider, and there must still be no mismatch beyond ties.
    tinyTrianglesInOneTile(
        1000000, "1M tiny triangles in one tile", 0.5, [](std::uint32_t x, std::uint32_t y) {
            const bool cloud = x >= 78 && x < 114 && y >= 78 && y < 114;
            return (x % 16 == 0 && y % 16 == 0) ||
                   (cloud && ((x == 96 && y % 8 == 0) || (y == 96 && x % 8 == 0)));
        });
}

TEST(ExtremeGeometry, SceneAroundOneMillionFromTheOrigin) {
    // The boxes scene moved by ~1e6 on every axis (vertices, eye and lights), then scaled by 16
    // so that one float step there (1/16) is 1/256 of a unit box: quantised, but still boxes.
    const TestScene base = generatedScene("boxes");
    const glm::vec3 offset(1.0e6f, -1.0e6f, 0.75e6f);
    const float scale = 16.0f;
    auto move = [&](const glm::vec3& p) { return offset + scale * p; };
    TestScene s = base;
    for (glm::vec3& p : s.positions)
        p = move(p);
    for (Light& l : s.lights)
        if (l.type != LightType::kDirectional) l.position = move(l.position);
    for (std::size_t v = 0; v < base.views.size(); ++v) {
        Camera cam = sized(base.views[v], 128, 96);
        cam.eye = move(cam.eye);
        cam.target = move(cam.target);
        const std::string label = "boxes around 1e6, view " + std::to_string(v);
        // Eye rays: held to the reference's tie policy like any other scene.
        expectFrameMatchesReference(label, s.input(), cam, {});

        // Shadows: a float shading point there is only good to ~1e6 * 2^-24 = 0.06, far above
        // what the tie policy can certify (its margins saturate at 1e-3), so every mask pixel
        // is a tie to it. Counted instead, by kind: mismatches within a pixel of a reference
        // shadow boundary (a boundary moved by the point's rounding), false light next to an
        // occluder (the shadow ray starts a rounding bound, ~0.7 here, off the surface), and
        // false shadow with no occluder at all, which must not happen: the spot cone is decided
        // on the unmoved point (it was once tested again at the offset point, which shadowed the
        // band between the two). The total is held to a limit.
        SerialScheduler serial;
        const ModuleFrame m = renderWithModule(s.input(), cam, s.lights, {}, serial);
        ASSERT_TRUE(m.result.ok()) << m.result.message;
        const reference::Frame ref =
            reference::renderFrame(reference::toDouble(s.input()), cam, s.lights);
        const int w = int(cam.width), h = int(cam.height);
        for (std::size_t l = 0; l < s.lights.size(); ++l) {
            auto want = [&](std::size_t j) {
                return reference::maskValue(ref.eye[j], ref.shadows[l][j]);
            };
            std::size_t compared = 0, mismatches = 0, nearBoundary = 0, falseLight = 0,
                        falseShadow = 0;
            for (int y = 0; y < h; ++y) {
                for (int x = 0; x < w; ++x) {
                    const std::size_t i = std::size_t(y) * w + x;
                    if (m.ids[i] != ref.eye[i].triangle || !ref.eye[i].hit()) continue;
                    ++compared;
                    const std::uint8_t got = m.masks[l * m.ids.size() + i];
                    if (got == want(i)) continue;
                    ++mismatches;
                    bool near = false;
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dx = -1; dx <= 1; ++dx) {
                            const int nx = x + dx, ny = y + dy;
                            if (nx >= 0 && ny >= 0 && nx < w && ny < h)
                                near = near || want(std::size_t(ny) * w + nx) == got;
                        }
                    if (near)
                        ++nearBoundary;
                    else if (got == 255)
                        ++falseLight;
                    else
                        falseShadow += !ref.shadows[l][i].occluded;
                }
            }
            std::printf(
                "[1e6] %s light %zu: %zu compared, %zu mismatches: %zu within a pixel of "
                "a boundary, %zu false light, %zu false shadow without an occluder\n",
                label.c_str(), l, compared, mismatches, nearBoundary, falseLight, falseShadow);
            EXPECT_LE(mismatches, compared / 10) << label << " light " << l;
            EXPECT_EQ(falseShadow, 0u) << label << " light " << l;
        }
    }
}

}  // namespace
}  // namespace gnomon::testing
