// Test 2b (issue 4): shadows that are exact where shadow maps are not, each against an
// expectation that does not come from the module: geometry (a closed shell around a light lets
// no light out), a flat lit surface (no self-shadowing, "acne", far from the origin), the
// brute-force reference (many lights with ranges, a light budget, culled lights), and a
// counterfactual (alpha holes show what is behind them).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "frame_compare.h"
#include "test_scenes.h"
#include "tie_policy.h"

namespace gnomon::testing {
namespace {

constexpr std::uint8_t kLit = 255, kShadowed = 0, kBackground = 128;

IndexedMesh scaledAndMoved(IndexedMesh m, float scale, const glm::vec3& at) {
    for (glm::vec3& p : m.positions)
        p = at + scale * p;
    return m;
}

// A closed shell around a point light: every surface pixel outside it is shadowed, at every
// cube resolution and tile size, and for the spot and point lights alike. Shells are an
// icosphere (many shared edges meeting at odd angles, cube edges crossing them) and a box split
// into many coplanar triangles (T-junction free; rays through its shared edges and vertices).
TEST(Exactness, ClosedShellAroundALightLetsNoLightOut) {
    const glm::vec3 light(0.3f, 1.2f, -0.2f);
    std::vector<TestScene> scenes(2);
    scenes[0].name = "icosphere shell";
    scenes[0].add(scaledAndMoved(icosphere(3), 0.6f, light), true);
    scenes[1].name = "box shell";
    scenes[1].add(transformed(grid({-0.5f, -0.5f, 0.5f}, {1, 0, 0}, {0, 1, 0}, 9, 7),
                              glm::translate(glm::mat4(1.0f), light)),
                  true);
    // The other five faces of the box, each a 9 x 7 grid with consistent outward winding.
    const glm::vec3 faces[5][3] = {{{0.5f, -0.5f, -0.5f}, {-1, 0, 0}, {0, 1, 0}},
                                   {{0.5f, -0.5f, 0.5f}, {0, 0, -1}, {0, 1, 0}},
                                   {{-0.5f, -0.5f, -0.5f}, {0, 0, 1}, {0, 1, 0}},
                                   {{-0.5f, 0.5f, 0.5f}, {1, 0, 0}, {0, 0, -1}},
                                   {{-0.5f, -0.5f, -0.5f}, {1, 0, 0}, {0, 0, 1}}};
    for (const auto& f : faces)
        scenes[1].add(
            transformed(grid(f[0], f[1], f[2], 9, 7), glm::translate(glm::mat4(1.0f), light)),
            true);
    for (TestScene& s : scenes) {
        s.add(grid({-4.0f, 0.0f, -4.0f}, {0, 0, 8}, {8, 0, 0}, 5, 5), false);
        s.add(transformed(box({0.3f, 0.3f, 0.3f}),
                          glm::translate(glm::mat4(1.0f), {1.5f, 0.3f, 0.5f})),
              true);
    }
    const std::vector<Light> lights = {pointLight(light),
                                       spotLight(light, {0.2f, -1.0f, 0.1f}, 150.0f)};
    SerialScheduler serial;
    for (const TestScene& s : scenes) {
        Camera cam = view({3.0f, 3.0f, 4.0f}, light, 55.0f);
        cam.width = 120;
        cam.height = 90;
        for (std::uint32_t res : {1u, 2u, 3u, 7u, 64u, 200u}) {
            for (std::uint32_t tile : {7u, 64u}) {
                Options o;
                o.cubeFaceResolution = o.spotResolution = res;
                o.eyeTileSize = tile;
                const ModuleFrame m = renderWithModule(s.input(), cam, lights, o, serial);
                ASSERT_TRUE(m.result.ok()) << m.result.message;
                const std::size_t n = std::size_t(cam.width) * cam.height;
                std::size_t surface = 0, leaks = 0;
                for (std::size_t l = 0; l < lights.size(); ++l)
                    for (std::size_t i = 0; i < n; ++i) {
                        const std::uint8_t v = m.masks[l * n + i];
                        if (v == kBackground) continue;
                        ++surface;
                        leaks += v != kShadowed;
                    }
                EXPECT_GT(surface, n / 2);
                EXPECT_EQ(leaks, 0u) << s.name << " resolution " << res << " tile " << tile;
            }
        }
    }
}

// A flat open surface facing the lights, made of many triangles, far from the origin: every
// visible point is lit. A bias-free tracer without a sound offset shadows itself here
// ("acne"), worst at grazing light; so does one whose offset ignores the coordinates' size.
TEST(Exactness, FlatSurfaceNeverShadowsItself) {
    for (float offset : {0.0f, 1e3f, 1e5f}) {
        TestScene s;
        const glm::vec3 o(offset, 0.5f * offset, -offset);
        // A gently folded sheet: two planes meeting at a convex crease, both facing up.
        s.add(grid(o + glm::vec3(-3, 0, -3), {3, 0.02f, 0}, {0, 0, 6}, 17, 23), false);
        s.add(grid(o + glm::vec3(0, 0.02f, -3), {3, 0, 0}, {0, 0, 6}, 13, 19), false);
        const std::vector<Light> lights = {pointLight(o + glm::vec3(0.5f, 0.4f, 0.2f)),
                                           pointLight(o + glm::vec3(-6.0f, 0.05f, 0.0f)),
                                           spotLight(o + glm::vec3(0, 2, 0), {0, -1, 0}, 165.0f),
                                           sunLight({1.0f, -0.01f, 0.3f}),
                                           sunLight({-0.2f, -1.0f, 0.1f})};
        Camera cam = view(o + glm::vec3(0.5f, 2.5f, 4.0f), o, 60.0f);
        cam.width = 128;
        cam.height = 96;
        SerialScheduler serial;
        const ModuleFrame m = renderWithModule(s.input(), cam, lights, Options{}, serial);
        ASSERT_TRUE(m.result.ok()) << m.result.message;
        const std::size_t n = std::size_t(cam.width) * cam.height;
        for (std::size_t l = 0; l < lights.size(); ++l) {
            std::size_t surface = 0, shadowed = 0;
            for (std::size_t i = 0; i < n; ++i) {
                const std::uint8_t v = m.masks[l * n + i];
                if (v == kBackground) continue;
                ++surface;
                shadowed += v != kLit;
            }
            EXPECT_GT(surface, n / 3);
            EXPECT_EQ(shadowed, 0u) << "light " << l << " at offset " << offset;
        }
    }
}

// An occluder whose plane passes 2^-10 from a point light (docs/robustness.md, "Occluders whose
// plane passes near a point light"): the light at the origin, a right triangle with 2048-unit
// legs in the plane y = h = 2^-10, and a wall in the plane x = -1 standing on it, facing the
// light, seen from just above the occluder's plane. Every coordinate and every product of the plane
// test is exact in float here. By hand: the segment from a wall point P (|P.z| <= 1/2) to the
// light crosses the occluder's plane at t = h / P.y, at (-t, h, t P.z), inside the triangle
// (x + z = t (P.z - 1) <= 0) whenever P.y > h: every wall point above the plane is shadowed.
// The same for a sun low over +x, whose ray from P runs down to the plane at x ~ -1. The module
// may leave lit only the band of its shading points' own rounding (~2^-19 of their ~1 unit
// distance from the light or of the receivers' extent, plus their depth error); an allowance
// scaled with the occluder's size (2^-19 x 1024 = 2^-9 beyond the plane) left the rows up to
// P.y = 3 h lit.
TEST(Exactness, OccluderPlaneNearTheLightShadowsEverythingBeyondIt) {
    const float h = 0x1p-10f;
    TestScene s;
    s.positions = {{-1024.0f, h, -1024.0f}, {1024.0f, h, -1024.0f}, {-1024.0f, h, 1024.0f}};
    s.flags = {0};
    s.add(grid({-1.0f, h, -0.5f}, {0.0f, 0.0f, 1.0f}, {0.0f, 0x1p-6f - h, 0.0f}, 4, 1), false);
    const std::vector<Light> lights = {pointLight({0.0f, 0.0f, 0.0f}),
                                       sunLight({-0.5f, 1.0f, 0.0f})};
    // Pitched up by 0.6 degrees, so that the view frustum (whose contents bound a sun's
    // receivers, and so its offset) holds the wall and not the far reaches of the occluder.
    Camera cam = view({-0.5f, 0.001f, 0.0f}, {-1.0f, 0.001f + 0.0052360f, 0.0f}, 1.0f);
    cam.width = 24;
    cam.height = 96;
    SerialScheduler serial;
    const ModuleFrame m = renderWithModule(s.input(), cam, lights, Options{}, serial);
    ASSERT_TRUE(m.result.ok()) << m.result.message;
    const std::optional<reference::PixelCamera> pc = reference::makePixelCamera(cam);
    ASSERT_TRUE(pc);
    // Well beyond the module's own rounding (~1e-6 here), well inside the old band (2^-9).
    const double band = 0x1p-16;
    const std::size_t n = std::size_t(cam.width) * cam.height;
    for (std::size_t l = 0; l < lights.size(); ++l) {
        std::size_t decided = 0, inOldBand = 0, leaks = 0;
        for (std::uint32_t y = 0; y < cam.height; ++y)
            for (std::uint32_t x = 0; x < cam.width; ++x) {
                const std::size_t i = std::size_t(y) * cam.width + x;
                if (m.ids[i] == 0 || m.ids[i] == kNoTriangle) continue;  // not the wall
                const glm::dvec3 d = pc->direction(x, y);
                const glm::dvec3 p = pc->eye + ((-1.0 - pc->eye.x) / d.x) * d;  // on x = -1
                if (!(p.y > double(h) + band) || std::abs(p.z) > 0.5) continue;
                ++decided;
                inOldBand += p.y < 3.0 * double(h);
                if (m.masks[l * n + i] != kShadowed && ++leaks <= 5) {
                    ADD_FAILURE() << "light " << l << ": pixel (" << x << ", " << y
                                  << ") sees the wall " << p.y - double(h)
                                  << " beyond the occluder's plane and is not shadowed";
                }
            }
        EXPECT_GT(inOldBand, 100u) << "light " << l << ": the view misses the band it tests";
        EXPECT_GT(decided, n / 2) << "light " << l;
        EXPECT_EQ(leaks, 0u) << "light " << l << " of " << decided << " wall pixels";
    }
    // The reference agrees for the point light, and now sees this case: its crossing condition
    // for the occluder is 1 (a plane of constant y), not its width over 2^-10, which made every
    // crossing an end tie. (Under the sun every pixel is still an end tie to it: a parallel
    // view measures the crossing's distance from P in units of the scene's size, ~2900 here.)
    const reference::Frame ref =
        reference::renderFrame(reference::toDouble(s.input()), cam, lights, 1);
    const Tally t = compareMask(ref, m, 0, lights[0]);
    std::printf("[near-light plane] point light: %s\n", t.summary().c_str());
    EXPECT_EQ(t.beyondTies, 0u) << t.summary();
    EXPECT_LE(t.tieFraction(), kMaxTieFraction) << t.summary();
}

// The grids of fuzz_grid_trace's small frames (4-pixel tiles, cube faces of 12 cells), which
// the hand-checked cases it found keep.
Options fuzzFrameOptions() {
    Options o;
    o.eyeTileSize = 4;
    o.cubeFaceResolution = 12;
    return o;
}

// Vertex k of triangle tri, in double.
glm::dvec3 vertexOf(const TestScene& s, int tri, int k) {
    return glm::dvec3(s.positions[3 * std::size_t(tri) + std::size_t(k)]);
}

// Triangle tri's plane normal (v1 - v0) x (v2 - v0), unnormalised, in double.
glm::dvec3 planeOf(const TestScene& s, int tri) {
    const glm::dvec3 v0 = vertexOf(s, tri, 0);
    return glm::cross(vertexOf(s, tri, 1) - v0, vertexOf(s, tri, 2) - v0);
}

// Where pixel (x, y)'s ray (CONTRACT.md) meets triangle tri's plane, in double.
glm::dvec3 pixelOnPlane(const reference::PixelCamera& pc, const TestScene& s, int tri, int x,
                        int y) {
    const glm::dvec3 n = planeOf(s, tri), d = pc.direction(x, y);
    return pc.eye + (glm::dot(vertexOf(s, tri, 0) - pc.eye, n) / glm::dot(d, n)) * d;
}

// The module's frame at pixel (x, y) sees triangle `tri`, with this mask value for light 0.
void expectModulePixel(const TestScene& s, const Camera& cam, const std::vector<Light>& lights,
                       std::uint32_t x, std::uint32_t y, std::uint32_t tri, std::uint8_t mask) {
    SerialScheduler serial;
    const ModuleFrame m = renderWithModule(s.input(), cam, lights, fuzzFrameOptions(), serial);
    ASSERT_TRUE(m.result.ok()) << m.result.message;
    const std::size_t i = std::size_t(y) * cam.width + x;
    ASSERT_EQ(m.ids[i], tri);
    EXPECT_EQ(m.masks[i], mask);
}

// A grazing shadow ray and an occluder just above the surface (fuzz_grid_trace found it:
// tests/fuzz_corpus/grid_trace/false_light_near_shared_vertex). Pixel (2, 5) sees triangle 1
// at P ~ (-0.1136, -0.1135, -0.1248), 0.016 from the vertex (-1/8, -1/8, -1/8) it shares with
// triangle 2; the light is 1.5 degrees above triangle 1's plane (cos 0.027). By hand (the
// numbers below are recomputed in double): the segment from P to the light crosses triangle 2
// at 2.05e-5 of its length (2.2e-4 from P), well inside it (barycentrics
// 0.088, 0.910, 0.0017), and P lies 1.8e-4 beyond triangle 2's plane, ten times the shading
// point's offset, so float decides it: shadowed. The module used to move the ray's start 16
// offset distances (2.9e-4) along the ray at grazing light, past that crossing, and said lit.
TEST(Exactness, GrazingShadowRayFindsAnOccluderJustAboveItsSurface) {
    TestScene s;
    s.positions = {{0.125f, 0.0f, 0.0f},  {0.0f, -8.0f, 8.0f},         {0.0f, 14.25f, -9.0f},
                   {3.75f, 6.625f, 0.0f}, {11.125f, -0.125f, -0.125f}, {-0.125f, -0.125f, -0.125f},
                   {0.0f, 0.0f, -0.125f}, {-0.125f, -0.125f, -0.125f}, {0.125f, 0.0f, 0.0f},
                   {0.0f, -8.0f, 8.0f},   {0.0f, 0.0f, 7.875f},        {2.0f, -1.0f, 0.0f}};
    s.flags = {0, 0, 0, 0};
    const std::vector<Light> lights = {pointLight({5.75f, -9.375f, 0.0f})};
    Camera cam = view({-0.125f, -0.125f, 0.0f}, {0.0f, -0.125f, -0.125f}, 110.0f);
    cam.width = cam.height = 12;

    // The expectation, from the pixel ray (CONTRACT.md) and the two triangles only.
    const std::optional<reference::PixelCamera> pc = reference::makePixelCamera(cam);
    ASSERT_TRUE(pc);
    auto vertex = [&](int tri, int k) { return vertexOf(s, tri, k); };
    const glm::dvec3 n1 = planeOf(s, 1), n2 = glm::normalize(planeOf(s, 2));
    const glm::dvec3 p = pixelOnPlane(*pc, s, 1, 2, 5);  // on triangle 1
    const glm::dvec3 toLight = glm::dvec3(lights[0].position) - p;
    const double along = glm::dot(vertex(2, 0) - p, n2) / glm::dot(toLight, n2);
    const glm::dvec3 x = p + along * toLight;  // where the segment crosses triangle 2's plane
    const glm::dvec3 a = vertex(2, 0), b = vertex(2, 1), c = vertex(2, 2);
    const double area = glm::dot(glm::cross(b - a, c - a), n2);
    const glm::dvec3 w(glm::dot(glm::cross(b - x, c - x), n2) / area,
                       glm::dot(glm::cross(c - x, a - x), n2) / area,
                       glm::dot(glm::cross(a - x, b - x), n2) / area);
    EXPECT_GT(along, 1.5e-5);                            // between P and the light,
    EXPECT_LT(along, 1.0);                               // beyond kEndTie from P,
    EXPECT_GT(std::min(w.x, std::min(w.y, w.z)), 1e-3);  // inside triangle 2,
    EXPECT_GT(std::abs(glm::dot(p - a, n2)), 1e-4);      // and P far beyond its plane
    EXPECT_LT(std::abs(glm::dot(glm::normalize(n1), glm::normalize(toLight))), 0.03);  // grazing

    expectModulePixel(s, cam, lights, 2, 5, 1, kShadowed);
}

// A huge receiver seen near its small vertex (fuzz_grid_trace found it:
// tests/fuzz_corpus/grid_trace/huge_receiver_point_in_plane). Pixel (4, 11) of a 12x12 frame
// from the origin sees triangle 1, (12, 5, 7), (0, 0, -1/8), (-1/8, -1/8, 109/8), 0.0014 away,
// with weight 0.99 on its small vertex (0, 0, -1/8); the light is at (0, 1/8, 0). Triangle 0,
// (0, 0, 0), (89/8, -1/8, -1/8), (-1/8, -1/8, -1/8), lies across the segment 3.3e-4 of its length
// from the point, and the segment misses its edge from (0, 0, 0) to (89/8, -1/8, -1/8) by 6.5e-7
// (0.68 ulp of 11.125; rationals on the float inputs): lit. The resolve's point was
// b0 v0 + b1 v1 + b2 v2 with b0 = 1 - b1 - b2, 1.7e-6 off the exact point within the plane (b1's
// rounding times the 14.8-long edge), on the occluder's side of that edge: shadowed. Below, the
// miss is recomputed in double: the point from the pixel ray, the crossing of triangle 0's plane,
// and the sign of the edge function there.
TEST(Exactness, HugeReceiverSeenNearItsSmallVertexKeepsItsPoint) {
    TestScene s;
    s.positions = {{0.0f, 0.0f, 0.0f},  {11.125f, -0.125f, -0.125f}, {-0.125f, -0.125f, -0.125f},
                   {12.0f, 5.0f, 7.0f}, {0.0f, 0.0f, -0.125f},       {-0.125f, -0.125f, 13.625f}};
    s.flags = {0, 0};
    const std::vector<Light> lights = {pointLight({0.0f, 0.125f, 0.0f})};
    Camera cam = view({0.0f, 0.0f, 0.0f}, {0.25f, 0.0f, 0.0f}, 5.0f);
    cam.width = cam.height = 12;

    const std::optional<reference::PixelCamera> pc = reference::makePixelCamera(cam);
    ASSERT_TRUE(pc);
    auto vertex = [&](int tri, int k) { return vertexOf(s, tri, k); };
    const glm::dvec3 p = pixelOnPlane(*pc, s, 1, 4, 11);
    const glm::dvec3 a = vertex(0, 0), b = vertex(0, 1), c = vertex(0, 2);
    const glm::dvec3 n0 = glm::cross(b - a, c - a);
    const glm::dvec3 toLight = glm::dvec3(lights[0].position) - p;
    const double along = glm::dot(a - p, n0) / glm::dot(toLight, n0);
    const glm::dvec3 x = p + along * toLight;
    // Signed distance from the edge's line within the plane, positive on the triangle's side.
    const double miss =
        glm::dot(glm::cross(b - a, x - a), n0) / glm::length(n0) / glm::length(b - a);
    const double inside =
        glm::dot(glm::cross(c - b, x - b), n0) * glm::dot(glm::cross(a - c, x - c), n0);
    EXPECT_GT(along, 1e-4);  // well between the point and the light,
    EXPECT_LT(along, 1e-3);
    EXPECT_GT(inside, 0.0);  // inside the two other edges,
    EXPECT_LT(miss, -5e-7);  // and outside this one by 6.5e-7
    EXPECT_GT(miss, -8e-7);

    expectModulePixel(s, cam, lights, 4, 11, 1, kLit);
}

// A sun grazing the receiver, and an occluder edge its ray passes 5.8e-6 from (fuzz_grid_trace
// found it: tests/fuzz_corpus/grid_trace/sun_grazing_false_light and sun_grazing_false_shadow).
// Pixel (4, 10) of a 12x12 frame from the origin sees triangle 1, (-1/8, -5/4, -1/8),
// (-1/8, -1/8, -1/8), (1/8, 0, 0), at P ~ (0.1223, -0.0040, -0.0013); the sun travels along
// (0, 89/8, -1/8), 0.58 degrees above triangle 1's plane. Two occluders lie on either side of
// the edge from (-8, 8, 0) to (8, -8, 0): (-8, 8, 0), (8, -8, 0), (2, -1, -8) below it and
// (-8, 8, 2), (-8, 8, 0), (8, -8, 0) above it. The ray from P towards the sun crosses their
// planes 0.118 from P and passes inside the first, outside the second, 5.8e-6 from the edge
// (rationals on the float inputs; recomputed below in double): shadowed by the first, lit with
// the second. Triangle 0 makes the receivers 12 wide, so the shading point's offset is 1.1e-5;
// the sun kernel took its move along the normal (0.92 of it, the light being that low) into the
// ray's projection too, shifting the ray across the edge: lit with the first, shadowed with the
// second. The ray is now the line through P, the move along the normal only a second start the
// occluder must be upstream of.
TEST(Exactness, SunGrazingASurfaceKeepsItsRayOnTheExactSideOfAnEdge) {
    const std::vector<glm::vec3> receivers = {
        {0.0f, 8.125f, 4.875f},     {10.875f, 0.0f, 4.0f},       {12.125f, 0.0f, 0.0f},
        {-0.125f, -1.25f, -0.125f}, {-0.125f, -0.125f, -0.125f}, {0.125f, 0.0f, 0.0f}};
    const std::vector<glm::vec3> occluders[2] = {
        {{-8.0f, 8.0f, 0.0f}, {8.0f, -8.0f, 0.0f}, {2.0f, -1.0f, -8.0f}},
        {{-8.0f, 8.0f, 2.0f}, {-8.0f, 8.0f, 0.0f}, {8.0f, -8.0f, 0.0f}}};
    const std::vector<Light> lights = {sunLight({0.0f, 11.125f, -0.125f})};
    Camera cam = view({0.0f, 0.0f, 0.0f}, {0.25f, 0.0f, 0.0f}, 5.0f);
    cam.width = cam.height = 12;
    const std::optional<reference::PixelCamera> pc = reference::makePixelCamera(cam);
    ASSERT_TRUE(pc);
    for (int k = 0; k < 2; ++k) {
        SCOPED_TRACE(k == 0 ? "occluder below the edge" : "occluder above the edge");
        TestScene s;
        s.positions = receivers;
        s.positions.insert(s.positions.end(), occluders[k].begin(), occluders[k].end());
        s.flags = {0, 0, 0};
        auto vertex = [&](int tri, int i) { return vertexOf(s, tri, i); };
        const glm::dvec3 n1 = planeOf(s, 1);
        const glm::dvec3 p = pixelOnPlane(*pc, s, 1, 4, 10);
        const glm::dvec3 toSun = -glm::normalize(glm::dvec3(lights[0].direction));
        // The edge from (-8, 8, 0) to (8, -8, 0) and the occluder's third vertex.
        const glm::dvec3 a(-8.0, 8.0, 0.0), b(8.0, -8.0, 0.0), c = vertex(2, k == 0 ? 2 : 0);
        const glm::dvec3 n2 = planeOf(s, 2);
        const double along = glm::dot(a - p, n2) / glm::dot(toSun, n2);
        const glm::dvec3 x = p + along * toSun;  // where the ray crosses the occluder's plane
        // The ray's distance from the plane through the edge along the sun (the reference's
        // margin), positive on the occluder's side; and the crossing inside the other two edges.
        const glm::dvec3 m = glm::normalize(glm::cross(b - a, toSun));
        const double side = glm::dot(m, c - a) > 0.0 ? 1.0 : -1.0;
        const double miss = side * glm::dot(m, p - a);
        const double area = glm::dot(glm::cross(b - a, c - a), n2);
        EXPECT_GT(along, 0.1);  // between P and the sun, well beyond kEndTie,
        EXPECT_LT(along, 0.2);
        EXPECT_GT(glm::dot(glm::cross(c - b, x - b), n2) * area, 0.0);  // inside the others,
        EXPECT_GT(glm::dot(glm::cross(a - c, x - c), n2) * area, 0.0);
        EXPECT_GT(std::abs(miss), 5.5e-6);  // 5.8e-6 from the edge
        EXPECT_LT(std::abs(miss), 6e-6);
        EXPECT_EQ(miss > 0.0, k == 0);  // inside the first occluder, outside the second
        EXPECT_LT(std::abs(glm::dot(glm::normalize(n1), toSun)), 0.011);  // grazing

        expectModulePixel(s, cam, lights, 4, 10, 1, k == 0 ? kShadowed : kLit);
    }
}

// A huge receiver under a spot light half a unit away, and an occluder crossing the segment
// 2.7e-5 from the point (fuzz_grid_trace found it:
// tests/fuzz_corpus/grid_trace/spot_huge_receiver_skipped_occluder). Pixel (5, 6) of a 12x12
// frame from (0, 3, 5) sees triangle 0, (0, 85/8, 0), (-8, -7/8, 63/8), (8, 0, -8), at
// P ~ (0.0490, 0.4811, -0.1059), weights 0.08, 0.46, 0.46; the spot at the origin is 4.9
// degrees above its plane (cos 0.086). Triangle 1, (-1/8, 0, 8), (-1, 0, -1), (1, 1, -1), lies
// across the segment 5.4e-5 of its length (2.7e-5) from P, well inside (weights 0.10, 0.42,
// 0.48), and P lies 2.2e-5 beyond its plane (rationals on the float inputs; recomputed below in
// double): shadowed. The receiver's vertices make the point's error bound 4.3e-6 (its actual
// error is 8.6e-7), so its offset d is 4.9e-6, and at that angle the start moved kMaxAlongRay d
// = 3.9e-5 along the ray, past the crossing: the module said lit. The move along the ray is
// now at most kStartSkip (7.6e-6) of the segment, the rest along the normal.
TEST(Exactness, SpotOverAHugeReceiverFindsAnOccluderItsOffsetSkipped) {
    TestScene s;
    s.positions = {{0.0f, 10.625f, 0.0f}, {-8.0f, -0.875f, 7.875f}, {8.0f, 0.0f, -8.0f},
                   {-0.125f, 0.0f, 8.0f}, {-1.0f, 0.0f, -1.0f},     {1.0f, 1.0f, -1.0f}};
    s.flags = {0, 0};
    const std::vector<Light> lights = {spotLight({0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, 170.0f)};
    Camera cam = view({0.0f, 3.0f, 5.0f}, {0.25f, 0.75f, 0.0f}, 47.0f);
    cam.width = cam.height = 12;

    const std::optional<reference::PixelCamera> pc = reference::makePixelCamera(cam);
    ASSERT_TRUE(pc);
    auto vertex = [&](int tri, int k) { return vertexOf(s, tri, k); };
    const glm::dvec3 n0 = planeOf(s, 0);
    const glm::dvec3 p = pixelOnPlane(*pc, s, 0, 5, 6);
    const glm::dvec3 a = vertex(1, 0), b = vertex(1, 1), c = vertex(1, 2);
    const glm::dvec3 n1 = glm::normalize(glm::cross(b - a, c - a));
    const glm::dvec3 toLight = glm::dvec3(lights[0].position) - p;
    const double along = glm::dot(a - p, n1) / glm::dot(toLight, n1);  // fraction of the segment
    const glm::dvec3 x = p + along * toLight;
    const double area = glm::dot(glm::cross(b - a, c - a), n1);
    const glm::dvec3 w(glm::dot(glm::cross(b - x, c - x), n1) / area,
                       glm::dot(glm::cross(c - x, a - x), n1) / area,
                       glm::dot(glm::cross(a - x, b - x), n1) / area);
    EXPECT_GT(along * glm::length(toLight), 2.5e-5);  // between P and the light, 2.7e-5 from P,
    EXPECT_LT(along * glm::length(toLight), 2.8e-5);
    EXPECT_GT(along, 5e-5);                              // beyond kEndTie,
    EXPECT_GT(std::min(w.x, std::min(w.y, w.z)), 0.05);  // inside triangle 1,
    EXPECT_GT(std::abs(glm::dot(p - a, n1)), 2e-5);      // P beyond its plane by 2.2e-5,
    EXPECT_GT(p.x / glm::length(p), 0.0871558);          // inside the cone (cos 85 degrees),
    EXPECT_LT(std::abs(glm::dot(glm::normalize(n0), glm::normalize(toLight))), 0.09);  // grazing

    expectModulePixel(s, cam, lights, 5, 6, 0, kShadowed);
}

// Many lights at once, each with its own grid: ranged point lights (some reaching nothing
// visible), spots and a sun, against the reference; then a budget of two shadowed lights.
TEST(Exactness, ManyLightsWithRangesAndABudget) {
    TestScene s = generatedScene("boxes");
    s.lights.clear();
    for (int k = 0; k < 8; ++k) {
        const float a = 0.785f * float(k);
        Light l = pointLight({2.2f * std::cos(a), 1.2f + 0.2f * float(k), 2.2f * std::sin(a)});
        l.range = 2.0f + 0.4f * float(k);
        l.color = glm::vec3(0.2f + 0.1f * float(k));
        s.lights.push_back(l);
    }
    Light far = pointLight({40.0f, 1.0f, 40.0f});
    far.range = 5.0f;  // reaches nothing in view: culled
    s.lights.push_back(far);
    Light away = spotLight({0.0f, 3.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, 40.0f);  // aims at the sky
    s.lights.push_back(away);
    s.lights.push_back(spotLight({-3.0f, 4.0f, 2.0f}, {3.0f, -4.0f, -2.0f}, 45.0f));
    s.lights.push_back(sunLight({-0.5f, -1.0f, 0.2f}));
    expectMasksMatchReference(s, 96, 72);

    Camera cam = s.views[0];
    cam.width = 96;
    cam.height = 72;
    SerialScheduler serial;
    const ModuleFrame all = renderWithModule(s.input(), cam, s.lights, Options{}, serial);
    EXPECT_EQ(all.stats.lightsCulled, 2u);
    EXPECT_EQ(all.stats.lightsTraced, s.lights.size() - 2);

    // Budget: the two brightest (the sun and the spot, colour 1, in light order) keep their
    // shadows; the others light what they face and reach, as with shadows off.
    Options budget;
    budget.maxShadowedLights = 2;
    const ModuleFrame b = renderWithModule(s.input(), cam, s.lights, budget, serial);
    Options off;
    off.shadows = ShadowMode::kOff;
    const ModuleFrame o = renderWithModule(s.input(), cam, s.lights, off, serial);
    EXPECT_EQ(b.stats.lightsTraced, 2u);
    EXPECT_EQ(b.stats.lightsUnshadowed, s.lights.size() - 4);
    const std::size_t n = std::size_t(cam.width) * cam.height;
    for (std::size_t l = 0; l < s.lights.size(); ++l) {
        const bool shadowed = l >= s.lights.size() - 2;
        const ModuleFrame& want = shadowed ? all : o;
        std::size_t differ = 0;
        for (std::size_t i = 0; i < n; ++i)
            differ += b.masks[l * n + i] != want.masks[l * n + i];
        EXPECT_EQ(differ, 0u) << "light " << l << (shadowed ? " (shadowed)" : " (unshadowed)");
    }
}

// Alpha holes must show what is behind them: without the masks the cards hide more.
TEST(Exactness, AlphaHolesShowWhatIsBehindThem) {
    const TestScene cut = generatedScene("foliage");
    TestScene solid = cut;
    for (MaskImage& m : solid.masks)
        m.cutoff = 0.0f;  // every texel opaque
    Camera cam = cut.views[0];
    cam.width = 160;
    cam.height = 120;
    SerialScheduler serial;
    const ModuleFrame a = renderWithModule(cut.input(), cam, cut.lights, Options{}, serial);
    const ModuleFrame b = renderWithModule(solid.input(), cam, solid.lights, Options{}, serial);
    auto cardPixels = [&](const ModuleFrame& f) {
        std::size_t c = 0;
        for (std::uint32_t id : f.ids)
            c += id != kNoTriangle && cut.alphaIndex[id] != kOpaque;
        return c;
    };
    const std::size_t holes = cardPixels(b) - cardPixels(a);
    std::printf("[alpha] card pixels opaque %zu, cut out %zu; alpha lookups %llu\n", cardPixels(b),
                cardPixels(a), static_cast<unsigned long long>(a.stats.alphaTests));
    EXPECT_GT(holes, cardPixels(b) / 5) << "the masks should cut a good share of the cards away";
    EXPECT_GT(a.stats.alphaTests, 0u);
    // And the ground under the cards gets more light through the holes.
    const std::size_t n = std::size_t(cam.width) * cam.height;
    std::size_t litA = 0, litB = 0;
    for (std::size_t i = 0; i < cut.lights.size() * n; ++i) {
        litA += a.masks[i] == kLit;
        litB += b.masks[i] == kLit;
    }
    EXPECT_GT(litA, litB);
}

}  // namespace
}  // namespace gnomon::testing
