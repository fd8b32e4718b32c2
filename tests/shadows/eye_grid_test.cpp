// Test 3a: the eye grid's tile lists hold every triangle any pixel ray of the tile crosses
// (not only the nearest; closed triangles only from the front), in ascending order. Grids are
// built with the widest setup kernel this CPU runs, as frames are, and every kernel width must
// produce what the one-lane kernel produces.

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "brute_force_tracer.h"
#include "grid/eye_grid.h"
#include "grid/eye_view.h"
#include "grid/grid_kernels.h"
#include "grid/receiver_bounds.h"
#include "simd/kernel_isa.h"
#include "test_scenes.h"
#include "tie_policy.h"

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
                for (std::uint32_t t = 0; t < grid.tileCount(); ++t) {
                    const auto list = grid.tileTriangles(t);
                    for (std::size_t k = 0; k < list.size(); ++k) {
                        ASSERT_LT(list[k], scene.triangleCount());
                        if (k > 0) {
                            ASSERT_LT(list[k - 1], list[k]) << "tile " << t << " not ascending";
                        }
                    }
                }
                std::size_t edgeTies = 0, missing = 0;
                for (std::uint32_t y = 0; y < kH; ++y)
                    for (std::uint32_t x = 0; x < kW; ++x) {
                        const auto list =
                            grid.tileTriangles((y / tileSize) * grid.tilesX() + x / tileSize);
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
// lists and setups, bit for bit, and the same count of unusable triangles. The views include
// eyes close to surfaces, so triangles crossing the near plane (the lanes handed to the scalar
// clip) occur; a second pass puts the eye inside the scene's first triangle's plane.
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
                for (std::uint32_t id : a)
                    ASSERT_EQ(std::memcmp(&ref.triangle(id), &got.triangle(id),
                                          sizeof(detail::EyeTriangle)),
                              0)
                        << where << " triangle " << id;
            }
        }
    }
    if (compared == 0) GTEST_SKIP() << "this CPU runs no SIMD path";
}

INSTANTIATE_TEST_SUITE_P(Generated, EyeGridInvariant, ::testing::ValuesIn(generatedSceneNames()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace gnomon::testing
