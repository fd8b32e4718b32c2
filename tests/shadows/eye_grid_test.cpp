// Test 3a: the eye grid's tile lists hold every triangle any pixel ray of the tile crosses
// (not only the nearest; closed triangles only from the front), in ascending order or, in a
// depth-ordered grid, by ascending key of their depth bounds. Grids are built with the widest
// setup kernel this CPU runs, as frames are, and every kernel width must produce what the
// one-lane kernel produces. The depth bounds the tile pass culls with are checked against
// every depth the eye kernel computes.

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "brute_force_tracer.h"
#include "grid/distance_order.h"
#include "grid/eye_grid.h"
#include "grid/eye_rect_bounds.h"
#include "grid/eye_view.h"
#include "grid/grid_kernels.h"
#include "grid/receiver_bounds.h"
#include "simd/kernel_isa.h"
#include "test_scenes.h"
#include "tie_policy.h"
#include "trace/tile_kernels.h"

namespace gnomon::testing {
namespace {

class EyeGridInvariant : public ::testing::TestWithParam<std::string> {};

// A scene view at w x h as the module (EyeView) and the reference (PixelCamera) see it.
struct TestView {
    detail::EyeView eye;
    reference::PixelCamera pixels;
};
std::optional<TestView> testView(Camera cam, std::uint32_t w, std::uint32_t h) {
    cam.width = w;
    cam.height = h;
    TestView view;
    if (!detail::makeEyeView(cam, view.eye)) return std::nullopt;
    const auto pixels = reference::makePixelCamera(cam);
    if (!pixels) return std::nullopt;
    view.pixels = *pixels;
    return view;
}

// Calls body(v, eye view, pixel camera, reference view from the eye) for every view of the
// scene at w x h; a fatal failure inside body ends that view.
template <class Body>
void forEachView(const TestScene& scene, const reference::Triangles& tris, std::uint32_t w,
                 std::uint32_t h, Body&& body) {
    for (std::size_t v = 0; v < scene.views.size(); ++v) {
        const std::optional<TestView> view = testView(scene.views[v], w, h);
        ASSERT_TRUE(view) << scene.name << " view " << v;
        const reference::OriginView fromEye(tris, view->pixels.eye);
        body(v, view->eye, &view->pixels, fromEye);
    }
}

TEST_P(EyeGridInvariant, EveryCrossedTriangleIsListedInItsTile) {
    const TestScene scene = generatedScene(GetParam());
    const reference::Triangles tris = reference::toDouble(scene.input());
    SerialScheduler serial;
    constexpr std::uint32_t kW = 150, kH = 110;
    forEachView(
        scene, tris, kW, kH,
        [&](std::size_t v, const detail::EyeView& eyeView, const reference::PixelCamera* pc,
            const reference::OriginView& fromEye) {
            std::vector<std::vector<reference::Crossing>> crossed(std::size_t(kW) * kH);
            std::size_t crossings = 0;
            for (std::uint32_t y = 0; y < kH; ++y)
                for (std::uint32_t x = 0; x < kW; ++x) {
                    auto& c = crossed[std::size_t(y) * kW + x];
                    c = reference::crossings(fromEye, tris, pc->direction(x, y),
                                             reference::Culling::kEye);
                    crossings += c.size();
                }
            ASSERT_GT(crossings, std::size_t(kW) * kH / 4) << "the view should see the scene";

            for (std::uint32_t tileSize : {64u, 16u, 7u, 1u}) {
                detail::EyeGrid grid;
                const detail::GridKernels kernels =
                    detail::gridKernelsFor(detail::detectKernelIsa());
                grid.build(scene.input(), eyeView, tileSize, serial,
                           detail::BinSort::kMaxReferences, &kernels);
                ASSERT_EQ(grid.tileSize(), tileSize);
                ASSERT_EQ(grid.tilesX(), (kW + tileSize - 1) / tileSize);
                ASSERT_EQ(grid.tilesY(), (kH + tileSize - 1) / tileSize);
                std::vector<std::vector<std::uint32_t>> sorted(grid.tileCount());
                for (std::uint32_t t = 0; t < grid.tileCount(); ++t) {
                    const auto list = grid.tileTriangles(t);
                    for (std::size_t k = 0; k < list.size(); ++k) {
                        ASSERT_LT(list[k], scene.triangleCount());
                        if (k == 0) continue;
                        const std::uint32_t a = list[k - 1], b = list[k];
                        if (!grid.depthOrdered()) {
                            ASSERT_LT(a, b) << "tile " << t << " not ascending";
                            continue;
                        }
                        const std::uint32_t ka = detail::distanceKey(grid.depthBound(a));
                        const std::uint32_t kb = detail::distanceKey(grid.depthBound(b));
                        ASSERT_TRUE(ka < kb || (ka == kb && a < b))
                            << "tile " << t << " not in depth order at " << k;
                    }
                    sorted[t].assign(list.begin(), list.end());
                    std::sort(sorted[t].begin(), sorted[t].end());
                }
                std::size_t edgeTies = 0, missing = 0;
                for (std::uint32_t y = 0; y < kH; ++y)
                    for (std::uint32_t x = 0; x < kW; ++x) {
                        const auto& list = sorted[(y / tileSize) * grid.tilesX() + x / tileSize];
                        for (const reference::Crossing& c : crossed[std::size_t(y) * kW + x]) {
                            if (std::binary_search(list.begin(), list.end(), c.triangle)) continue;
                            if (c.edge < kGridTie) {
                                ++edgeTies;
                                continue;
                            }
                            if (++missing <= 10)
                                ADD_FAILURE()
                                    << scene.name << " view " << v << " tile size " << tileSize
                                    << ": pixel (" << x << ", " << y << ") crosses triangle "
                                    << c.triangle << " at t " << c.t << " (edge margin " << c.edge
                                    << ") but its tile does not list it";
                        }
                    }
                std::printf(
                    "[eye grid] %s view %zu tile %u: %zu crossings, %zu missing at edge ties, "
                    "%zu missing beyond\n",
                    scene.name.c_str(), v, tileSize, crossings, edgeTies, missing);
                EXPECT_EQ(missing, 0u);
            }
        });
}

// Every depth the eye kernel computes for a listed triangle at a pixel centre of its
// rectangle, where its plane function is positive, is at least the triangle's depth bound
// (grid/eye_rect_bounds.h): the condition under which culling by the bound is exact. The
// depths are the kernel's expression evaluated at every pixel centre of the rectangle (inside
// the triangle or not, so many more than its hits), and the depths the widest raster kernel
// writes for its hits; with the eye also inside the first triangle's plane (planes near zero:
// depths far from the geometry's).
TEST_P(EyeGridInvariant, NoComputedDepthLiesBelowTheDepthBound) {
    const TestScene scene = generatedScene(GetParam());
    SerialScheduler serial;
    std::vector<Camera> views = scene.views;
    Camera inPlane = scene.views[0];
    inPlane.eye = scene.positions[0] * 0.5f + scene.positions[1] * 0.5f;
    inPlane.target = scene.positions[2];
    views.push_back(inPlane);
    std::size_t checked = 0, tight = 0, rasterised = 0;
    const detail::TileKernels tiles = detail::tileKernelsFor(detail::detectKernelIsa());
    for (Camera cam : views) {
        cam.width = 161;
        cam.height = 97;
        detail::EyeView eyeView;
        if (!detail::makeEyeView(cam, eyeView)) continue;
        const detail::GridKernels kernels = detail::gridKernelsFor(detail::detectKernelIsa());
        detail::EyeGrid grid;
        grid.build(scene.input(), eyeView, 16, serial, detail::BinSort::kMaxReferences, &kernels);
        // The whole image as one tile, rows padded to whole vectors, for the raster kernel.
        const detail::TileRect whole{0, 0, 0, cam.width, cam.height};
        const std::uint32_t stride = (cam.width + 15u) & ~15u;
        std::vector<float> depth(std::size_t(stride) * cam.height, INFINITY);
        std::vector<std::uint32_t> hitIds(depth.size(), kNoTriangle);
        for (std::uint32_t id = 0; id < scene.triangleCount(); ++id) {
            if (!grid.listed(id)) continue;
            const detail::EyeTriangle& et = grid.triangle(id);
            const float bound = grid.depthBound(id);
            ASSERT_FALSE(bound != bound) << scene.name << " triangle " << id << ": NaN bound";
            float nearest = INFINITY;
            for (std::int32_t y = et.y0; y <= et.y1; ++y)
                for (std::int32_t x = et.x0; x <= et.x1; ++x) {
                    const float px = float(x) + 0.5f, py = float(y) + 0.5f;
                    const float plane = detail::eyePlaneAt(et, px, py);
                    if (!(plane > 0.0f)) continue;
                    const float t = et.det / plane;
                    ++checked;
                    nearest = std::min(nearest, t);
                    ASSERT_GE(t, bound) << scene.name << " triangle " << id << " pixel (" << x
                                        << ", " << y << "): depth " << t << " below the bound";
                }
            // And the depths the eye kernel itself writes, this CPU's widest, for its hits.
            for (std::int32_t y = et.y0; y <= et.y1; ++y)
                std::fill_n(depth.data() + std::size_t(y) * stride + std::size_t(et.x0),
                            et.x1 - et.x0 + 1, INFINITY);
            tiles.eyeRaster(et, id, whole, stride, depth.data(), hitIds.data());
            for (std::int32_t y = et.y0; y <= et.y1; ++y)
                for (std::int32_t x = et.x0; x <= et.x1; ++x) {
                    const float t = depth[std::size_t(y) * stride + std::size_t(x)];
                    if (t == INFINITY) continue;
                    ++rasterised;
                    ASSERT_GE(t, bound) << scene.name << " triangle " << id << " pixel (" << x
                                        << ", " << y << "): kernel depth below the bound";
                }
            // The bound is of use only when it is close: within 1e-3 of the nearest depth for
            // triangles not seen nearly edge-on.
            if (nearest < INFINITY && bound >= 0.999f * nearest) ++tight;
        }
    }
    std::printf(
        "[eye depth bound] %s: %zu depths checked, %zu of the kernel's hits, %zu triangles "
        "with a bound within 1e-3\n",
        scene.name.c_str(), checked, rasterised, tight);
    EXPECT_GT(checked, 0u);
    EXPECT_GT(rasterised, 0u);
    EXPECT_GT(tight, 0u);
}

// The same for plane functions of random coefficients: constant terms of either sign from
// 1e-3 to 1e3, slopes from a fraction of an ulp of it per pixel (nearly constant planes, where
// rounding is all there is) to many times it (planes that cross zero inside the rectangle),
// rectangles anywhere in a 1920 x 1200 image. Edge functions of the same kind check the edge
// test: an edge excludes the rectangle exactly when no pixel centre passes it. Where no term
// cancels (the plane is at least half the terms' magnitude), the bound must also be within a few
// ulps of the nearest depth (a loose bound would be exact but cull nothing).
TEST(EyeRectBounds, HoldForAnyCoefficients) {
    std::uint32_t state = 12345;
    auto next = [&] {
        state = state * 1664525u + 1013904223u;
        return float(state >> 8) / float(1u << 24);  // [0, 1)
    };
    auto signedMagnitude = [&](float lo, float hi) {
        const float m = lo * std::pow(hi / lo, next());
        return next() < 0.5f ? -m : m;
    };
    std::size_t checked = 0, tight = 0, exclusions = 0;
    for (int trial = 0; trial < 600; ++trial) {
        detail::EyeTriangle et{};
        et.c0[3] = signedMagnitude(1e-3f, 1e3f);
        const float perPixel = std::fabs(et.c0[3]) * signedMagnitude(1e-9f, 1e-1f);
        et.cx[3] = perPixel * (next() - 0.5f);
        et.cy[3] = perPixel * (next() - 0.5f);
        et.det = signedMagnitude(1e-3f, 1e3f);
        et.det = std::fabs(et.det);
        const std::int32_t x0 = std::int32_t(next() * 1840.0f), y0 = std::int32_t(next() * 1120.0f);
        const std::int32_t x1 = x0 + std::int32_t(next() * 80.0f);
        const std::int32_t y1 = y0 + std::int32_t(next() * 80.0f);
        for (int k = 0; k < 3; ++k) {  // edges of the same kind
            // Mostly positive, so that rectangles where every edge passes somewhere occur too.
            et.c0[k] = std::fabs(signedMagnitude(1e-3f, 1e3f)) * (next() < 0.8f ? 1.0f : -1.0f);
            const float edgeSlope = std::fabs(et.c0[k]) * signedMagnitude(1e-9f, 1e-1f);
            et.cx[k] = edgeSlope * (next() - 0.5f);
            et.cy[k] = edgeSlope * (next() - 0.5f);
        }
        const float bound = detail::eyeDepthBound(et, x0, y0, x1, y1);
        ASSERT_FALSE(bound != bound) << "trial " << trial;
        // An excluding edge is negative at every pixel centre (checked below), and one that
        // does not exclude is not: its largest value is at the corner its slopes pick.
        const bool excluded = detail::eyeEdgeExcludes(et, x0, y0, x1, y1);
        bool someEdgePasses[3] = {false, false, false};
        bool anyPixelPasses = false;
        float nearest = INFINITY, smallestPlane = INFINITY;
        for (std::int32_t y = y0; y <= y1; ++y)
            for (std::int32_t x = x0; x <= x1; ++x) {
                bool passes = true;
                for (int k = 0; k < 3; ++k) {
                    const bool edge =
                        detail::eyeLinearAt(et, k, float(x) + 0.5f, float(y) + 0.5f) >= 0.0f;
                    someEdgePasses[k] |= edge;
                    passes &= edge;
                }
                anyPixelPasses |= passes;
                const float plane = detail::eyePlaneAt(et, float(x) + 0.5f, float(y) + 0.5f);
                smallestPlane = std::min(smallestPlane, plane);
                if (!(plane > 0.0f)) continue;
                const float t = et.det / plane;
                ++checked;
                nearest = std::min(nearest, t);
                ASSERT_GE(t, bound) << "trial " << trial << " pixel (" << x << ", " << y << ")";
            }
        ASSERT_FALSE(excluded && anyPixelPasses) << "trial " << trial << ": a pixel passes";
        ASSERT_EQ(excluded, !(someEdgePasses[0] && someEdgePasses[1] && someEdgePasses[2]))
            << "trial " << trial;
        exclusions += excluded;
        // No cancellation: the plane is at least half the terms' magnitude everywhere.
        const float magnitude = std::fabs(et.c0[3]) + (float(y1) + 0.5f) * std::fabs(et.cy[3]) +
                                (float(x1) + 0.5f) * std::fabs(et.cx[3]);
        if (smallestPlane >= 0.5f * magnitude) {
            EXPECT_GE(bound, (1.0f - 4e-6f) * nearest) << "trial " << trial << ": loose bound";
            ++tight;
        }
    }
    std::printf(
        "[eye rect bounds] random planes: %zu depths, %zu rectangles checked for a "
        "close bound, %zu excluded by an edge\n",
        checked, tight, exclusions);
    EXPECT_GT(checked, 100000u);
    EXPECT_GT(tight, 100u);
    EXPECT_GT(exclusions, 100u);
    EXPECT_LT(exclusions, 500u);  // 600 rectangles
}

// Hand-computed: an edge through the pixel centres of column 40 (e0 = px - 40.5, exact) passes
// there and nowhere left of it (e >= 0 passes, as in the kernel), so it excludes columns 10-39
// and not 10-40.
TEST(EyeRectBounds, AnEdgeThroughAPixelCentreDoesNotExcludeIt) {
    detail::EyeTriangle et{};
    et.c0[0] = -40.5f;
    et.cx[0] = 1.0f;
    et.c0[1] = et.c0[2] = 1.0f;
    EXPECT_EQ(detail::eyeLinearAt(et, 0, 40.5f, 7.5f), 0.0f);
    EXPECT_FALSE(detail::eyeEdgeExcludes(et, 10, 5, 40, 9));
    EXPECT_TRUE(detail::eyeEdgeExcludes(et, 10, 5, 39, 9));
    et.cx[0] = -1.0f;  // the mirror image: passes at column 40 and to its left
    et.c0[0] = 40.5f;
    EXPECT_FALSE(detail::eyeEdgeExcludes(et, 40, 5, 60, 9));
    EXPECT_TRUE(detail::eyeEdgeExcludes(et, 41, 5, 60, 9));
}

// The scene with deep overdraw is built in depth order at the test resolutions (so the
// exactness tests of every output run the culling tile pass on it, eye_visibility_test and
// hard_shadow_test), and the scenes without it keep id order.
TEST(EyeGridOrder, DeepOverdrawListsNearestFirst) {
    SerialScheduler serial;
    for (const std::string& name : generatedSceneNames()) {
        const TestScene scene = generatedScene(name);
        Camera cam = scene.views[0];
        cam.width = 160;
        cam.height = 120;
        detail::EyeView eyeView;
        ASSERT_TRUE(detail::makeEyeView(cam, eyeView));
        detail::EyeGrid grid;
        grid.build(scene.input(), eyeView, 64, serial);
        EXPECT_EQ(grid.depthOrdered(), name == "layers") << name;
    }
}

// The receiver box (gathered by the setup step, grown by ReceiverBounds) holds every visible
// point: the brute-force tracer's nearest hit of each pixel ray, in double; and it lies within
// the scene's own bounds (grown by the box's rounding margin).
TEST_P(EyeGridInvariant, TheReceiverBoxHoldsEveryVisibleHit) {
    const TestScene scene = generatedScene(GetParam());
    const reference::Triangles tris = reference::toDouble(scene.input());
    SerialScheduler serial;
    constexpr std::uint32_t kW = 120, kH = 90;
    forEachView(scene, tris, kW, kH,
                [&](std::size_t v, const detail::EyeView& eyeView, const reference::PixelCamera* pc,
                    const reference::OriginView& fromEye) {
                    detail::EyeGrid grid;
                    const detail::GridKernels kernels =
                        detail::gridKernelsFor(detail::detectKernelIsa());
                    grid.build(scene.input(), eyeView, 16, serial, detail::BinSort::kMaxReferences,
                               &kernels);
                    detail::ReceiverBounds receivers;
                    receivers.build(grid, eyeView);
                    const detail::Box& box = receivers.box();
                    std::size_t hits = 0;
                    for (std::uint32_t y = 0; y < kH; ++y)
                        for (std::uint32_t x = 0; x < kW; ++x) {
                            const reference::EyeHit h =
                                reference::traceEye(fromEye, tris, pc->direction(x, y));
                            if (!h.hit()) continue;
                            ++hits;
                            for (int c = 0; c < 3; ++c)
                                ASSERT_TRUE(h.point[c] >= box.min[c] && h.point[c] <= box.max[c])
                                    << scene.name << " view " << v << " pixel " << x << "," << y
                                    << " axis " << c << ": " << h.point[c] << " outside ["
                                    << box.min[c] << ", " << box.max[c] << "]";
                        }
                    if (hits == 0) return;
                    ASSERT_FALSE(box.empty()) << scene.name << " view " << v;
                    glm::dvec3 lo(INFINITY), hi(-INFINITY);
                    for (const glm::vec3& p : scene.positions) {
                        lo = glm::min(lo, glm::dvec3(p));
                        hi = glm::max(hi, glm::dvec3(p));
                    }
                    const glm::dvec3 slack =
                        1e-3 * (hi - lo + glm::max(glm::abs(lo), glm::abs(hi)) + glm::abs(pc->eye));
                    for (int c = 0; c < 3; ++c) {
                        EXPECT_GE(box.min[c], lo[c] - slack[c])
                            << scene.name << " view " << v << " axis " << c;
                        EXPECT_LE(box.max[c], hi[c] + slack[c])
                            << scene.name << " view " << v << " axis " << c;
                    }
                });
}

// The SIMD setup (grid/eye_setup_kernel.inl) against its one-lane instance: the same tile
// lists, setups and depth bounds, bit for bit, and the same count of unusable triangles. The views
// include eyes close to surfaces, so triangles crossing the near plane (the lanes handed to the
// scalar clip) occur; a second pass puts the eye inside the scene's first triangle's plane.
TEST_P(EyeGridInvariant, EveryKernelWidthBuildsTheSameGrid) {
    const TestScene scene = generatedScene(GetParam());
    SerialScheduler serial;
    const detail::KernelIsa widest = detail::detectKernelIsa();
    int compared = 0;
    std::vector<Camera> views = scene.views;
    Camera inPlane = scene.views[0];
    inPlane.eye = scene.positions[0] * 0.5f + scene.positions[1] * 0.5f;
    inPlane.target = scene.positions[2];
    views.push_back(inPlane);
    for (Camera cam : views) {
        cam.width = 203;
        cam.height = 117;
        detail::EyeView eyeView;
        if (!detail::makeEyeView(cam, eyeView)) continue;
        detail::EyeGrid ref;
        ref.build(scene.input(), eyeView, 16, serial);  // the one-lane kernel
        for (detail::KernelIsa isa :
             {detail::KernelIsa::kSse2, detail::KernelIsa::kAvx2, detail::KernelIsa::kAvx512}) {
            if (isa > widest) continue;
            const detail::GridKernels kernels = detail::gridKernelsFor(isa);
            detail::EyeGrid got;
            got.build(scene.input(), eyeView, 16, serial, detail::BinSort::kMaxReferences,
                      &kernels);
            ++compared;
            const std::string where = scene.name + " " + detail::kernelIsaName(isa);
            ASSERT_EQ(got.references(), ref.references()) << where;
            ASSERT_EQ(got.skippedTriangles(), ref.skippedTriangles()) << where;
            ASSERT_EQ(got.listedBox().empty(), ref.listedBox().empty()) << where;
            for (int c = 0; c < 3 && !ref.listedBox().empty(); ++c) {
                // A minimum or maximum is one of the same candidate values in any order.
                ASSERT_EQ(got.listedBox().min[c], ref.listedBox().min[c]) << where;
                ASSERT_EQ(got.listedBox().max[c], ref.listedBox().max[c]) << where;
            }
            for (std::uint32_t t = 0; t < ref.tileCount(); ++t) {
                const auto a = ref.tileTriangles(t), b = got.tileTriangles(t);
                ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end()))
                    << where << " tile " << t;
                for (std::uint32_t id : a) {
                    ASSERT_EQ(std::memcmp(&ref.triangle(id), &got.triangle(id),
                                          sizeof(detail::EyeTriangle)),
                              0)
                        << where << " triangle " << id;
                    // The culling bound too: it orders the lists of a depth-ordered grid.
                    const float rb = ref.depthBound(id), gb = got.depthBound(id);
                    ASSERT_EQ(std::memcmp(&rb, &gb, sizeof rb), 0) << where << " bound " << id;
                }
            }
        }
    }
    if (compared == 0) GTEST_SKIP() << "this CPU runs no SIMD path";
}

INSTANTIATE_TEST_SUITE_P(Generated, EyeGridInvariant, ::testing::ValuesIn(generatedSceneNames()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace gnomon::testing
