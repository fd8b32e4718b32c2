// Test 3a: the eye grid's tile lists hold every triangle any pixel ray of the tile crosses
// (not only the nearest; closed triangles only from the front), in ascending order.

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "brute_force_tracer.h"
#include "grid/eye_grid.h"
#include "grid/eye_view.h"
#include "test_scenes.h"
#include "tie_policy.h"

namespace gnomon::testing {
namespace {

class EyeGridInvariant : public ::testing::TestWithParam<std::string> {};

TEST_P(EyeGridInvariant, EveryCrossedTriangleIsListedInItsTile) {
    const TestScene scene = generatedScene(GetParam());
    const reference::Triangles tris = reference::toDouble(scene.input());
    SerialScheduler serial;
    constexpr std::uint32_t kW = 150, kH = 110;
    for (std::size_t v = 0; v < scene.views.size(); ++v) {
        Camera cam = scene.views[v];
        cam.width = kW;
        cam.height = kH;
        detail::EyeView eyeView;
        ASSERT_TRUE(detail::makeEyeView(cam, eyeView));
        const auto pc = reference::makePixelCamera(cam);
        ASSERT_TRUE(pc);
        const reference::OriginView fromEye(tris, pc->eye);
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
            grid.build(scene.input(), eyeView, tileSize, serial);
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
    }
}

INSTANTIATE_TEST_SUITE_P(Generated, EyeGridInvariant, ::testing::ValuesIn(generatedSceneNames()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace gnomon::testing
