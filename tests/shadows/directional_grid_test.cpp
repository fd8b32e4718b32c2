// Test 3c: directional grid invariants. For points sampled all over the receiver box, every
// triangle the ray towards the light crosses upstream of the point (both sides for open
// meshes, only back faces for closed ones, per the reference's parallel view) is listed in the
// cell `locate` returns, and no listed triangle reaches above the cell's depth bound. Rays
// within kGridTie of a triangle's edge may be missing (float footprint) and are counted.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "brute_force_tracer.h"
#include "grid/directional_grid.h"
#include "grid/grid_kernels.h"
#include "grid_compare.h"
#include "simd/kernel_isa.h"
#include "test_scenes.h"
#include "tie_policy.h"

namespace gnomon::testing {
namespace {

class DirectionalGridInvariant : public ::testing::TestWithParam<std::string> {};

TEST_P(DirectionalGridInvariant, ListsCoverRaysAndBoundDepths) {
    const TestScene scene = generatedScene(GetParam());
    const reference::Triangles tris = reference::toDouble(scene.input());
    detail::Box box;
    for (const glm::vec3& p : scene.positions)
        box.extend(p);
    SerialScheduler serial;
    std::size_t checkedLights = 0;
    for (const Light& light : scene.lights) {
        if (light.type != LightType::kDirectional) continue;
        ++checkedLights;
        const reference::ParallelView fromLight(tris, glm::dvec3(light.direction),
                                                reference::sceneScale(tris));
        for (std::uint32_t res : {1u, 7u, 64u, 512u}) {
            detail::DirectionalGrid grid;
            // With the widest kernels this CPU runs, as frames are (its rows of large rectangles,
            // grid/row_cells.inl).
            const detail::GridKernels kernels = detail::gridKernelsFor(detail::detectKernelIsa());
            grid.build(scene.input(), light, box, res, serial, detail::BinSort::kMaxReferences,
                       &kernels);
            ASSERT_FALSE(grid.empty());
            std::size_t rays = 0, crossings = 0, ties = 0, failures = 0;
            std::mt19937 rng(res);
            std::uniform_real_distribution<float> unit(0.0f, 1.0f);
            auto check = [&](const glm::vec3& p) {
                const float pu = grid.projectU(p), pv = grid.projectV(p);
                const std::uint32_t cell = grid.locate(pu, pv);
                const auto list = grid.cellTriangles(cell);
                ++rays;
                for (std::size_t k = 0; k < list.size(); ++k) {
                    const std::uint32_t id = list[k];
                    const detail::SunTriangle& t = grid.triangle(id);
                    for (int v = 0; v < 3; ++v)
                        if (glm::dot(grid.direction(), scene.positions[3 * id + v]) < t.listDepth)
                            ++failures;
                    // Upstream first by (listDepth, id) in a distance-ordered grid (the shadow
                    // batch stops on it), else ascending ids.
                    if (k > 0) {
                        const float before = grid.triangle(list[k - 1]).listDepth;
                        const bool inOrder = grid.distanceOrdered()
                                                 ? before < t.listDepth ||
                                                       (before == t.listDepth && list[k - 1] < id)
                                                 : list[k - 1] < id;
                        if (!inOrder && ++failures <= 10)
                            ADD_FAILURE() << scene.name << " resolution " << res << ": cell "
                                          << cell << " out of order at " << k;
                    }
                    if (glm::dot(grid.direction(), scene.positions[3 * id]) <
                        grid.cellMinDepth(cell))
                        ++failures;
                }
                for (std::size_t i = 0; i < tris.size(); ++i) {
                    const reference::LineTest lt = fromLight.test(i, glm::dvec3(p));
                    if (!lt.hits() || !(lt.t < 1.0)) continue;
                    if (tris.closed[i] && !(lt.cosine > 0.0)) continue;  // front-face culled
                    ++crossings;
                    if (std::find(list.begin(), list.end(), std::uint32_t(i)) != list.end())
                        continue;
                    if (lt.edge < kGridTie) {
                        ++ties;
                        continue;
                    }
                    if (++failures <= 10)
                        ADD_FAILURE() << scene.name << " resolution " << res << ": triangle " << i
                                      << " crosses the ray from (" << p.x << ", " << p.y << ", "
                                      << p.z << ") but is not listed in cell " << cell;
                }
            };
            for (int k = 0; k < 4000; ++k)
                check(box.min + glm::vec3(unit(rng), unit(rng), unit(rng)) * (box.max - box.min));
            // Points downstream of spots 1e-4 inside every triangle edge, where the cells a
            // triangle must be listed in end.
            const glm::vec3 along = glm::normalize(light.direction);
            for (std::size_t i = 0; i < tris.size(); ++i)
                for (int e = 0; e < 3; ++e) {
                    const float a = unit(rng), inside = 1e-4f;
                    const glm::vec3& p0 = scene.positions[3 * i + std::size_t((e + 1) % 3)];
                    const glm::vec3& p1 = scene.positions[3 * i + std::size_t((e + 2) % 3)];
                    const glm::vec3& opposite = scene.positions[3 * i + std::size_t(e)];
                    const glm::vec3 q =
                        (1.0f - inside) * (a * p0 + (1.0f - a) * p1) + inside * opposite;
                    check(q + 0.25f * along);
                }
            std::printf(
                "[directional grid] %s resolution %u (%s): %zu rays, %zu crossings, %zu "
                "missing at edge ties, %zu failures\n",
                scene.name.c_str(), res, grid.distanceOrdered() ? "distance order" : "id order",
                rays, crossings, ties, failures);
            EXPECT_EQ(failures, 0u);
            EXPECT_GT(crossings, 40u) << "the samples should see occluders";
        }
    }
    EXPECT_GT(checkedLights, 0u);
}

// A cell boundary through a vertex: the edge tests (the kernel's expression, per SunTriangle)
// accept points a few ulps outside a triangle where an edge is long against the ulp that
// separates the point from the vertex, and such a point beyond the vertex's side of the
// rectangle lies in the next cell, which must list the triangle too. A sun straight down makes
// the plane coordinates the world's (pu = -z, pv = x, exactly), and 16 cells over a 16-wide
// receiver box put the cell boundaries on the integers, where every vertex lies.
TEST(DirectionalGridRounding, ListsThePointsTheEdgeTestsAcceptAroundVertices) {
    TestScene scene;
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> coordinate(1, 15);
    IndexedMesh mesh;
    for (int i = 0; i < 300; ++i) {
        const float y = 2.0f + 0.01f * float(i);
        glm::vec3 v[3];
        do {  // not edge-on to the sun (the grid does not list those)
            for (glm::vec3& p : v)
                p = {float(coordinate(rng)), y, -float(coordinate(rng))};  // pv = x, pu = -z
        } while ((v[1].x - v[0].x) * (v[2].z - v[0].z) == (v[1].z - v[0].z) * (v[2].x - v[0].x));
        for (const glm::vec3& p : v) {
            mesh.positions.push_back(p);
            mesh.indices.push_back(std::uint32_t(mesh.positions.size() - 1));
        }
    }
    scene.add(mesh, false);
    Light sun;
    sun.type = LightType::kDirectional;
    sun.direction = {0.0f, -1.0f, 0.0f};
    detail::Box receivers;
    receivers.extend({0.0f, 0.0f, -16.0f});
    receivers.extend({16.0f, 1.0f, 0.0f});
    SerialScheduler serial;
    const detail::GridKernels kernels = detail::gridKernelsFor(detail::detectKernelIsa());
    detail::DirectionalGrid grid;
    ASSERT_TRUE(grid.build(scene.input(), sun, receivers, 16, serial,
                           detail::BinSort::kMaxReferences, &kernels));
    ASSERT_EQ(grid.resolution(), 16u);
    ASSERT_EQ(grid.scaleU(), 1.0f);
    ASSERT_EQ(grid.scaleV(), 1.0f);

    std::size_t accepted = 0, outside = 0, missing = 0;
    for (std::uint32_t id = 0; id < scene.triangleCount(); ++id) {
        const detail::SunTriangle& t = grid.triangle(id);
        float lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
        for (int v = 0; v < 3; ++v) {
            const glm::vec3& p = scene.positions[3 * id + v];
            const float c[2] = {grid.projectU(p), grid.projectV(p)};
            for (int a = 0; a < 2; ++a) {
                lo[a] = std::min(lo[a], c[a]);
                hi[a] = std::max(hi[a], c[a]);
            }
        }
        for (int v = 0; v < 3; ++v) {
            const glm::vec3& corner = scene.positions[3 * id + v];
            for (int du = -3; du <= 3; ++du)
                for (int dv = -3; dv <= 3; ++dv) {
                    // A point below the triangle, its plane coordinates |du|, |dv| ulps away.
                    glm::vec3 p(corner.x, 0.5f, corner.z);
                    for (int k = 0; k < std::abs(dv); ++k)
                        p.x = std::nextafter(p.x, dv > 0 ? INFINITY : -INFINITY);
                    for (int k = 0; k < std::abs(du); ++k)
                        p.z = std::nextafter(p.z, du > 0 ? -INFINITY : INFINITY);
                    const float pu = grid.projectU(p), pv = grid.projectV(p);
                    bool inside = true;
                    for (int e = 0; e < 3; ++e)
                        inside &= t.du[e] * (pv - t.bv[e]) - t.dv[e] * (pu - t.bu[e]) >= 0.0f;
                    if (!inside) continue;
                    ++accepted;
                    outside += pu < lo[0] || pu > hi[0] || pv < lo[1] || pv > hi[1];
                    const auto list = grid.cellTriangles(grid.locate(pu, pv));
                    if (std::find(list.begin(), list.end(), id) != list.end()) continue;
                    if (++missing <= 5)
                        ADD_FAILURE() << "triangle " << id << " vertex " << v << " offset (" << du
                                      << ", " << dv << ") ulps: accepted at (" << pu << ", " << pv
                                      << ") but not listed in cell " << grid.locate(pu, pv);
                }
        }
    }
    std::printf(
        "[directional grid] rounding at vertices: %zu points accepted, %zu of them "
        "outside their triangle's rectangle of vertices, %zu missing\n",
        accepted, outside, missing);
    EXPECT_GT(outside, 0u) << "the edge tests should accept points beyond a vertex";
    EXPECT_EQ(missing, 0u);
}

// The SIMD setup (grid/sun_setup_kernel.inl) against its one-lane instance, which is the scalar
// build: the same cells, lists, depth bounds and setups, bit for bit, at resolutions with and
// without narrowed rows, and over a receiver box that leaves part of the scene outside.
TEST_P(DirectionalGridInvariant, EveryKernelWidthListsTheSameCells) {
    const TestScene scene = generatedScene(GetParam());
    const detail::KernelIsa widest = detail::detectKernelIsa();
    detail::Box all, part;
    for (const glm::vec3& p : scene.positions)
        all.extend(p);
    part.extend(all.min);
    part.extend(0.5f * (all.min + all.max));
    SerialScheduler serial;
    int compared = 0;
    for (const Light& light : scene.lights) {
        if (light.type != LightType::kDirectional) continue;
        for (const detail::Box& receivers : {all, part}) {
            for (std::uint32_t res : {7u, 256u}) {
                detail::DirectionalGrid ref;
                ref.build(scene.input(), light, receivers, res, serial);  // the one-lane kernel
                for (detail::KernelIsa isa : {detail::KernelIsa::kSse2, detail::KernelIsa::kAvx2,
                                              detail::KernelIsa::kAvx512}) {
                    if (isa > widest) continue;
                    const detail::GridKernels kernels = detail::gridKernelsFor(isa);
                    detail::DirectionalGrid got;
                    got.build(scene.input(), light, receivers, res, serial,
                              detail::BinSort::kMaxReferences, &kernels);
                    ++compared;
                    const std::string where = scene.name + " " + detail::kernelIsaName(isa) +
                                              " resolution " + std::to_string(res);
                    ASSERT_EQ(got.references(), ref.references()) << where;
                    ASSERT_GT(ref.references(), 0u) << where;
                    ASSERT_EQ(got.cellCount(), ref.cellCount()) << where;
                    ASSERT_EQ(
                        firstGridDifference(ref, got, ref.cellCount(),
                                            [](const detail::DirectionalGrid& g, std::uint32_t c) {
                                                return g.cellTriangles(c);
                                            }),
                        "")
                        << where;
                }
            }
        }
    }
    if (compared == 0) GTEST_SKIP() << "this CPU runs no SIMD path or the scene has no sun";
}

INSTANTIATE_TEST_SUITE_P(Generated, DirectionalGridInvariant,
                         ::testing::ValuesIn(generatedSceneNames()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace gnomon::testing
