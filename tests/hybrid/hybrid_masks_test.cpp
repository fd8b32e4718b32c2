// Hybrid mode without a GPU: Gnomon's own depth output (kRayDistance) and the geometric normals
// of its visible triangles fed back into renderShadowMasks give the masks renderFrame gave.
// They may differ only where the reconstructed point (eye + depth * ray) and renderFrame's
// barycentric hit point, a few ulps apart, fall on two sides of a shadow boundary: at the test
// sizes that is expected at no pixel at all, and kMaxMismatches allows a handful over the whole
// set. The same depth encoded as OpenGL window depth, and normals derived from the depth alone,
// have their own stated bounds, and the hybrid masks also meet the brute-force reference under
// its tie policy.

#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "brute_force_tracer.h"
#include "frame_compare.h"
#include "gnomon/shadow_system.h"
#include "hybrid_frames.h"
#include "mask_agreement.h"
#include "test_scenes.h"

namespace gnomon::testing {
namespace {

constexpr std::uint32_t kWidth = 96, kHeight = 64;

struct Case {
    std::string name;
    TestScene scene;
    Camera camera;
    FullFrame full;
    std::vector<glm::vec3> normals;
};

// Every generated scene from each of its views, rendered once in full.
std::vector<Case> cases() {
    std::vector<Case> out;
    SerialScheduler serial;
    for (const std::string& name : generatedSceneNames()) {
        const TestScene scene = generatedScene(name);
        for (std::size_t v = 0; v < scene.views.size(); ++v) {
            Case c;
            c.name = name + " view " + std::to_string(v);
            c.scene = scene;
            c.camera = scene.views[v];
            c.camera.width = kWidth;
            c.camera.height = kHeight;
            ShadowSystem system;
            c.full = renderFull(system, c.scene.input(), c.camera, c.scene.lights, serial);
            EXPECT_TRUE(c.full.result.ok()) << c.name << ": " << c.full.result.message;
            c.normals = geometricNormals(c.scene.input(), c.full.ids);
            out.push_back(std::move(c));
        }
    }
    return out;
}

const std::vector<Case>& allCases() {
    static const std::vector<Case> c = cases();
    return c;
}

struct Count {
    std::size_t surface = 0, mismatches = 0, background = 0;
    /// Of the mismatches: lit in the full frame but shadowed here (the point's reconstruction
    /// error not covered by its offset, the surface shadowing itself), and the other way round
    /// (a larger offset lifting the point past an occluder it touches).
    std::size_t acne = 0, leaks = 0;
    void add(const Count& n) {
        surface += n.surface;
        mismatches += n.mismatches;
        background += n.background;
        acne += n.acne;
        leaks += n.leaks;
    }
};

// Masks against the full frame's: mismatches on surface pixels; a background pixel must be
// 128 in both, exactly.
Count compare(const std::string& name, const FullFrame& full, std::size_t lights,
              std::uint32_t width, std::uint32_t height, const std::vector<std::uint8_t>& masks) {
    Count n;
    const std::size_t pixels = std::size_t(width) * height;
    for (std::size_t l = 0; l < lights; ++l) {
        for (std::size_t i = 0; i < pixels; ++i) {
            const std::uint8_t want = full.masks[l * pixels + i], got = masks[l * pixels + i];
            if (full.ids[i] == kNoTriangle) {
                n.background += got != 128;
                continue;
            }
            ++n.surface;
            if (got == want) continue;
            ++n.mismatches;
            n.acne += want == 255 && got == 0;
            n.leaks += want == 0 && got == 255;
            if (n.mismatches <= 4)
                std::printf("  %s light %zu pixel (%zu, %zu): full %d, hybrid %d\n", name.c_str(),
                            l, i % width, i / width, int(want), int(got));
        }
    }
    return n;
}
Count compare(const Case& c, const std::vector<std::uint8_t>& masks) {
    return compare(c.name, c.full, c.scene.lights.size(), kWidth, kHeight, masks);
}

// At most this many mismatches over every scene, view and light (about 100k pixel-light
// pairs). Measured: 0.
constexpr std::size_t kMaxMismatches = 4;

TEST(HybridMasks, OwnDepthAndNormalsGiveTheFullFramesMasks) {
    SerialScheduler serial;
    Count total;
    for (const Case& c : allCases()) {
        const HybridInput in =
            hybridInput(c.scene.input(), c.camera, c.scene.lights, c.full.depth, &c.normals);
        ShadowSystem system;
        RenderResult r;
        FrameStats stats;
        const std::vector<std::uint8_t> masks = renderMasks(system, in, serial, &r, &stats);
        ASSERT_TRUE(r.ok()) << c.name << ": " << r.message;
        EXPECT_TRUE(r.message.empty()) << c.name << ": " << r.message;
        const Count n = compare(c, masks);
        EXPECT_EQ(n.background, 0u) << c.name;
        EXPECT_EQ(stats.shadowQueries, n.surface) << c.name;
        EXPECT_EQ(stats.eyeRays, 0u) << c.name;
        total.add(n);
    }
    std::printf("own depth + normals: %zu mismatches in %zu surface pixel-light pairs\n",
                total.mismatches, total.surface);
    EXPECT_GT(total.surface, 50000u);
    EXPECT_LE(total.mismatches, kMaxMismatches);
}

// Seen from 1000 units away, a depth carries an error of about 1000 * 4.5 ulps, far more than the
// offset's other terms when the light is close to the surface (or the receivers small): the
// bound on the reconstruction error is what keeps the sheet from shadowing itself. (Measured
// with the point error left out of the offset: 1731 of 6512 pairs shadowed by their own sheet.)
TEST(HybridMasks, AFarEyeAndACloseLightNeverMakeTheSurfaceShadowItself) {
    TestScene scene;
    scene.name = "far sheet";
    scene.add(grid({-1.0f, 0.0f, 1.0f}, {2, 0, 0}, {0, 0, -2}, 8, 8), false);  // two-sided
    scene.add(
        transformed(box({0.2f, 0.2f, 0.2f}), glm::translate(glm::mat4(1.0f), {-0.3f, 0.3f, 0.0f})),
        true);
    scene.lights = {pointLight({0.3f, 0.3f, 0.35f}), sunLight({0.3f, -1.0f, 0.2f})};
    Camera camera = view({0.0f, 600.0f, 800.0f}, {0.0f, 0.0f, 0.0f}, 0.1f);
    camera.width = kWidth;
    camera.height = kHeight;
    SerialScheduler serial;
    ShadowSystem system;
    const FullFrame full = renderFull(system, scene.input(), camera, scene.lights, serial);
    ASSERT_TRUE(full.result.ok()) << full.result.message;
    const std::vector<glm::vec3> normals = geometricNormals(scene.input(), full.ids);
    const HybridInput in = hybridInput(scene.input(), camera, scene.lights, full.depth, &normals);
    const Count n = compare(scene.name, full, scene.lights.size(), kWidth, kHeight,
                            renderMasks(system, in, serial));
    std::printf("far sheet: %zu mismatches (%zu acne, %zu leaks) in %zu surface pairs\n",
                n.mismatches, n.acne, n.leaks, n.surface);
    std::size_t lit = 0, shadowed = 0;
    for (std::uint8_t m : full.masks) {
        lit += m == 255;
        shadowed += m == 0;
    }
    EXPECT_GT(lit, n.surface / 2);
    EXPECT_GT(shadowed, 100u);
    EXPECT_EQ(n.acne, 0u);
    EXPECT_LE(n.mismatches, 2u);
}

// The full frame's depth as OpenGL's window depth of a standard perspective projection, in
// double, rounded to float once: what an exact rasterizer with a GL_DEPTH_COMPONENT32F
// attachment would store. Near is a hundredth of the nearest surface's distance along the
// view (so depth precision is poor, as in engines with a close near plane), far ten times the
// farthest.
struct GlDepth {
    std::vector<float> z;
    float nearPlane = 0.0f, farPlane = 0.0f;
};
GlDepth glWindowDepth(const Case& c) {
    const std::optional<reference::PixelCamera> cam = reference::makePixelCamera(c.camera);
    std::vector<double> s(c.full.depth.size(), INFINITY);
    double lo = INFINITY, hi = 0.0;
    for (std::uint32_t y = 0; y < kHeight; ++y)
        for (std::uint32_t x = 0; x < kWidth; ++x) {
            const std::size_t i = std::size_t(y) * kWidth + x;
            if (!std::isfinite(c.full.depth[i])) continue;
            s[i] = double(c.full.depth[i]) * glm::dot(cam->direction(x, y), cam->forward);
            lo = std::fmin(lo, s[i]);
            hi = std::fmax(hi, s[i]);
        }
    GlDepth g;
    g.nearPlane = float(0.01 * lo);
    g.farPlane = float(10.0 * hi);
    const double n = g.nearPlane, f = g.farPlane;
    g.z.resize(s.size());
    for (std::size_t i = 0; i < s.size(); ++i)
        g.z[i] = std::isfinite(s[i]) ? float(f / (f - n) * (1.0 - n / s[i])) : 1.0f;
    return g;
}

// OpenGL's standard depth keeps only the ulps of numbers near 1, so the reconstructed point is
// far less precise (the bound grows with depth^2 / near) and the shadow ray starts farther off
// its surface. No surface may shadow itself (acne: what the bound is for; with the point error
// left out of the offset, 5659 pairs did), but a point that close to an occluder it touches
// may come out lit: at most this share of surface pairs (measured: 10 of 171972, all leaks).
constexpr double kMaxGlWindowShare = 2e-4;

TEST(HybridMasks, OpenGlWindowDepthGivesNearlyTheFullFramesMasks) {
    SerialScheduler serial;
    Count total;
    for (const Case& c : allCases()) {
        const GlDepth g = glWindowDepth(c);
        HybridInput in =
            hybridInput(c.scene.input(), c.camera, c.scene.lights, c.full.depth, &c.normals);
        in.depth.pixels.data = g.z.data();
        in.depth.encoding = DepthEncoding::kGlWindow;
        in.depth.nearPlane = g.nearPlane;
        in.depth.farPlane = g.farPlane;
        ShadowSystem system;
        RenderResult r;
        const std::vector<std::uint8_t> masks = renderMasks(system, in, serial, &r);
        ASSERT_TRUE(r.ok()) << c.name << ": " << r.message;
        const Count n = compare(c, masks);
        EXPECT_EQ(n.background, 0u) << c.name;
        total.add(n);
    }
    std::printf(
        "OpenGL window depth + normals: %zu mismatches (%zu acne, %zu leaks) in %zu "
        "surface pairs\n",
        total.mismatches, total.acne, total.leaks, total.surface);
    EXPECT_EQ(total.acne, 0u);
    EXPECT_LE(double(total.mismatches), kMaxGlWindowShare * double(total.surface));
}

// Normals from the depth neighbourhood are the true plane's wherever the pixel and its chosen
// neighbours lie on one plane; at creases, silhouettes and across the facets of tessellated
// curves they are tilted, which moves the facing decision near grazing light. Bounds
// (measured: 0.38% overall, none away from mask edges, depth discontinuities and creases):
constexpr double kMaxDerivedShare = 0.01, kMaxDerivedShareAway = 0.001;

TEST(HybridMasks, NormalsDerivedFromDepthAgreeAwayFromCreases) {
    SerialScheduler serial;
    example::MaskAgreement total;
    for (const Case& c : allCases()) {
        const HybridInput in =
            hybridInput(c.scene.input(), c.camera, c.scene.lights, c.full.depth, nullptr);
        ShadowSystem system;
        RenderResult r;
        const std::vector<std::uint8_t> masks = renderMasks(system, in, serial, &r);
        ASSERT_TRUE(r.ok()) << c.name << ": " << r.message;
        const example::MaskAgreement a =
            example::compareMasks(c.full.masks.data(), masks.data(), c.full.depth.data(), kWidth,
                                  kHeight, c.scene.lights.size());
        EXPECT_EQ(a.coverage, 0u) << c.name;
        total.surfacePairs += a.surfacePairs;
        total.disagree += a.disagree;
        total.awayPairs += a.awayPairs;
        total.disagreeAway += a.disagreeAway;
    }
    std::printf("derived normals: %.3f%% of %llu pairs disagree, %.3f%% of %llu away\n",
                100.0 * total.share(), static_cast<unsigned long long>(total.surfacePairs),
                100.0 * total.shareAway(), static_cast<unsigned long long>(total.awayPairs));
    EXPECT_LE(total.share(), kMaxDerivedShare);
    EXPECT_LE(total.shareAway(), kMaxDerivedShareAway);
}

// Strides, padding and row order change where the pixels are read and written, never a value.
TEST(HybridMasks, RowOrderStridesAndPaddingDoNotChangeTheMasks) {
    SerialScheduler serial;
    for (const std::size_t k : {std::size_t(0), std::size_t(5)}) {
        const Case& c = allCases()[k];
        const HybridInput plain =
            hybridInput(c.scene.input(), c.camera, c.scene.lights, c.full.depth, &c.normals);
        ShadowSystem system;
        const std::vector<std::uint8_t> want = renderMasks(system, plain, serial);

        // Depth rows bottom first, padded to 7 extra floats; normals as RGBA (16-byte pixels),
        // bottom first; masks written bottom first.
        const std::size_t depthRow = kWidth + 7;
        std::vector<float> depth(depthRow * kHeight, -1.0f);
        std::vector<float> rgba(4 * std::size_t(kWidth) * kHeight, 0.0f);
        for (std::uint32_t y = 0; y < kHeight; ++y)
            for (std::uint32_t x = 0; x < kWidth; ++x) {
                const std::size_t src = std::size_t(y) * kWidth + x;
                const std::size_t row = kHeight - 1 - y;
                depth[row * depthRow + x] = c.full.depth[src];
                for (int i = 0; i < 3; ++i)
                    rgba[4 * (row * kWidth + x) + std::size_t(i)] = c.normals[src][i];
            }
        HybridInput in = plain;
        in.depth.pixels = {
            .data = depth.data(), .rowStride = depthRow * sizeof(float), .bottomRowFirst = true};
        in.normals = {
            .data = rgba.data(), .pixelStride = 4 * sizeof(float), .bottomRowFirst = true};
        std::vector<std::uint8_t> flipped(want.size(), 0x5a);
        const RenderResult r =
            system.renderShadowMasks(in, serial, {.masks = flipped.data(), .bottomRowFirst = true});
        ASSERT_TRUE(r.ok()) << r.message;
        const std::size_t pixels = std::size_t(kWidth) * kHeight;
        for (std::size_t l = 0; l < c.scene.lights.size(); ++l)
            for (std::uint32_t y = 0; y < kHeight; ++y)
                ASSERT_EQ(std::memcmp(&want[l * pixels + std::size_t(y) * kWidth],
                                      &flipped[l * pixels + std::size_t(kHeight - 1 - y) * kWidth],
                                      kWidth),
                          0)
                    << c.name << " light " << l << " row " << y;
    }
}

// The brute-force reference (tests/reference), independent of the module: the hybrid masks
// meet it under the same tie policy as renderFrame's.
TEST(HybridMasks, MatchTheReferenceUnderItsTiePolicy) {
    SerialScheduler serial;
    std::size_t compared = 0, beyond = 0;
    for (const char* name : {"boxes", "room", "foliage"}) {
        const TestScene scene = generatedScene(name);
        Camera camera = scene.views.front();
        camera.width = 48;
        camera.height = 32;
        ShadowSystem system;
        const FullFrame full = renderFull(system, scene.input(), camera, scene.lights, serial);
        const std::vector<glm::vec3> normals = geometricNormals(scene.input(), full.ids);
        const HybridInput in =
            hybridInput(scene.input(), camera, scene.lights, full.depth, &normals);
        ModuleFrame hybrid;
        hybrid.ids = full.ids;
        hybrid.masks = renderMasks(system, in, serial);
        const reference::Triangles triangles = reference::toDouble(scene.input());
        const reference::Frame ref = reference::renderFrame(triangles, camera, scene.lights);
        for (std::size_t l = 0; l < scene.lights.size(); ++l) {
            Tally t = compareMask(ref, hybrid, l, scene.lights[l]);
            t.label = std::string("[hybrid] ") + name + " light " + std::to_string(l);
            std::printf("%s\n", t.summary().c_str());
            for (const std::string& line : t.beyond)
                std::printf("  %s\n", line.c_str());
            compared += t.compared;
            beyond += t.beyondTies;
        }
    }
    EXPECT_GT(compared, 3000u);
    EXPECT_EQ(beyond, 0u);
}

// HybridInput takes the casters as engine meshes too (FrameInput's MeshInput): the scene's
// runs of equally flagged triangles as unindexed meshes give the masks of the soup.
TEST(HybridMasks, EngineMeshesGiveTheSameMasksAsTheTriangleSoup) {
    SerialScheduler serial;
    const Case& c = allCases()[4];  // "boxes": closed boxes and an open floor
    ASSERT_EQ(c.name.rfind("boxes", 0), 0u) << c.name;
    const HybridInput soup =
        hybridInput(c.scene.input(), c.camera, c.scene.lights, c.full.depth, &c.normals);
    std::vector<MeshInput> meshes;
    for (std::size_t first = 0; first < c.scene.triangleCount();) {
        std::size_t end = first;
        while (end < c.scene.triangleCount() && c.scene.flags[end] == c.scene.flags[first])
            ++end;
        MeshInput m;
        m.positions = {c.scene.positions.data() + 3 * first, sizeof(glm::vec3)};
        m.vertexCount = 3 * (end - first);
        m.closed = (c.scene.flags[first] & kTriangleClosed) != 0;
        meshes.push_back(m);
        first = end;
    }
    ASSERT_GT(meshes.size(), 1u);
    HybridInput fromMeshes = soup;
    fromMeshes.triangles = {};
    fromMeshes.meshes = meshes;
    ShadowSystem system;
    RenderResult r;
    const std::vector<std::uint8_t> want = renderMasks(system, soup, serial);
    const std::vector<std::uint8_t> got = renderMasks(system, fromMeshes, serial, &r);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(want, got);
}

TEST(HybridMasks, BadInputIsRejectedWithTheFieldNamed) {
    SerialScheduler serial;
    const Case& c = allCases().front();
    ShadowSystem system;
    const auto expectInvalid = [&](const HybridInput& in, const char* field) {
        std::vector<std::uint8_t> masks(c.scene.lights.size() * kWidth * kHeight);
        const RenderResult r = system.renderShadowMasks(in, serial, {.masks = masks.data()});
        EXPECT_EQ(r.status, Status::kInvalidArgument) << field;
        EXPECT_NE(r.message.find(field), std::string::npos) << r.message;
    };
    const HybridInput good =
        hybridInput(c.scene.input(), c.camera, c.scene.lights, c.full.depth, &c.normals);
    HybridInput in = good;
    in.depth.pixels.data = nullptr;
    expectInvalid(in, "depth.pixels.data");
    in = good;
    in.depth.pixels.rowStride = sizeof(float) * (kWidth - 1);
    expectInvalid(in, "depth.pixels.rowStride");
    in = good;
    in.normals.pixelStride = 8;
    expectInvalid(in, "normals.pixelStride");
    in = good;
    in.depth.encoding = DepthEncoding::kGlWindow;
    in.depth.nearPlane = 5.0f;
    in.depth.farPlane = 5.0f;
    expectInvalid(in, "depth.nearPlane");
    in = good;
    in.camera.target = in.camera.eye;
    expectInvalid(in, "camera");

    // Values that are neither surface nor background are counted and shaded as background.
    std::vector<float> depth = c.full.depth;
    std::vector<std::size_t> spoiled;
    for (std::size_t i = 0; i < depth.size() && spoiled.size() < 3; ++i)
        if (std::isfinite(depth[i])) {
            depth[i] = spoiled.size() == 0 ? NAN : spoiled.size() == 1 ? -1.0f : 0.0f;
            spoiled.push_back(i);
        }
    in = good;
    in.depth.pixels.data = depth.data();
    RenderResult r;
    const std::vector<std::uint8_t> masks = renderMasks(system, in, serial, &r);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_NE(r.message.find("3 depth values"), std::string::npos) << r.message;
    for (const std::size_t i : spoiled)
        EXPECT_EQ(masks[i], 128) << "pixel " << i;

    // A zero normal is derived from the depth instead, and said so.
    std::vector<glm::vec3> normals = c.normals;
    for (std::size_t i = 0, n = 0; i < normals.size() && n < 2; ++i)
        if (c.full.ids[i] != kNoTriangle) {
            normals[i] = glm::vec3(0.0f);
            ++n;
        }
    in = good;
    in.normals.data = normals.data();
    renderMasks(system, in, serial, &r);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_NE(r.message.find("2 surface pixels have a zero or non-finite normal"),
              std::string::npos)
        << r.message;
}

}  // namespace
}  // namespace gnomon::testing
