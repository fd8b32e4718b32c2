// Test 3b: light grid invariants. For sampled directions in every cell (interior points and
// corners), every triangle the ray from the light crosses (both sides for open meshes, only
// back faces for closed ones) is listed in the cell `locate` returns, and no crossing is nearer
// than the cell's minimum distance; every listed triangle is at least that far from the light.
// The grids are built with the widest setup kernel this CPU runs (as frames are), and every
// kernel width must list exactly what the one-lane kernel lists.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "brute_force_tracer.h"
#include "grid/grid_kernels.h"
#include "grid/light_grid.h"
#include "grid_compare.h"
#include "simd/kernel_isa.h"
#include "test_scenes.h"
#include "tie_policy.h"

namespace gnomon::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Counts {
    std::size_t rays = 0, crossings = 0, edgeTies = 0, failures = 0;
};

// Reports the first few failures of a grid in full, counts all of them.
#define GNOMON_GRID_FAILURE(counts, what)                     \
    do {                                                      \
        if (++(counts).failures <= 10) ADD_FAILURE() << what; \
    } while (0)

Counts checkGrid(const TestScene& scene, std::size_t lightIndex, std::uint32_t resolution,
                 std::uint32_t sampledCellsPerFace) {
    const Light& light = scene.lights[lightIndex];
    const reference::Triangles tris = reference::toDouble(scene.input());
    SerialScheduler serial;
    detail::LightGrid grid;
    const detail::GridKernels kernels = detail::gridKernelsFor(detail::detectKernelIsa());
    grid.build(scene.input(), light, resolution, serial, detail::BinSort::kMaxReferences, &kernels);
    const bool spot = light.type == LightType::kSpot;
    Counts n;
    EXPECT_EQ(grid.faceCount(), spot ? 1u : 6u);
    EXPECT_EQ(grid.resolution(), resolution);
    if (grid.faceCount() != (spot ? 1u : 6u) || grid.resolution() != resolution) return n;
    const glm::dvec3 l(light.position);
    const reference::OriginView fromLight(tris, l);
    const std::string where = scene.name + " light " + std::to_string(lightIndex) + " resolution " +
                              std::to_string(resolution);

    std::vector<double> distance(tris.size());
    for (std::size_t i = 0; i < tris.size(); ++i)
        distance[i] = reference::pointTriangleDistance(l, tris.vertex(i, 0), tris.vertex(i, 1),
                                                       tris.vertex(i, 2));
    // Every list: nearest first by its key (listDistance, then id) in a distance-ordered grid,
    // else ascending ids, and its triangles no nearer than the cell's bound or their own key.
    for (std::uint32_t f = 0; f < grid.faceCount(); ++f)
        for (std::uint32_t c = 0; c < grid.cellsPerFace(); ++c) {
            const auto list = grid.cellTriangles(f, c);
            const double bound = grid.cellMinDistance(f, c);
            for (std::size_t k = 0; k < list.size(); ++k) {
                const std::uint32_t id = list[k];
                if (id >= tris.size()) {
                    GNOMON_GRID_FAILURE(n, where << ": face " << f << " cell " << c
                                                 << " lists triangle " << id << " of "
                                                 << tris.size());
                    return n;
                }
                if (k > 0 && grid.distanceOrdered()) {
                    const float before = grid.triangle(list[k - 1]).listDistance,
                                key = grid.triangle(id).listDistance;
                    if (!(before < key || (before == key && list[k - 1] < id)))
                        GNOMON_GRID_FAILURE(n, where << ": face " << f << " cell " << c
                                                     << " not in (distance, id) order at " << k);
                } else if (k > 0 && !(list[k - 1] < id)) {
                    GNOMON_GRID_FAILURE(
                        n, where << ": face " << f << " cell " << c << " not ascending");
                }
                // In id order the bound is the nearest-point one; in distance order a plane bound
                // may exceed a triangle's nearest point outside the cell (the rays check it).
                if (!grid.distanceOrdered() && distance[id] < bound)
                    GNOMON_GRID_FAILURE(n, where << ": face " << f << " cell " << c
                                                 << " lists triangle " << id << " at distance "
                                                 << distance[id] << " below the cell minimum "
                                                 << bound);
                if (distance[id] < grid.triangle(id).listDistance)
                    GNOMON_GRID_FAILURE(n, where << ": triangle " << id << " listDistance "
                                                 << grid.triangle(id).listDistance
                                                 << " exceeds its true distance " << distance[id]);
            }
        }

    // Every crossing of the ray must be listed in its cell, and no nearer than the cell bound.
    auto checkRay = [&](const glm::dvec3& dd, std::uint32_t face, std::uint32_t located) {
        ++n.rays;
        const auto list = grid.cellTriangles(face, located);
        const double bound = grid.cellMinDistance(face, located);
        const std::uint32_t nearest = grid.cellNearestTriangle(face, located);
        const double others = grid.cellOtherMinDistance(face, located);
        if (!(bound <= others) || (nearest != detail::kNoNearestTriangle &&
                                   std::find(list.begin(), list.end(), nearest) == list.end()))
            GNOMON_GRID_FAILURE(n, where << ": face " << face << " cell " << located
                                         << " keeps nearest triangle " << nearest << " with bound "
                                         << bound << " and " << others << " for the others");
        for (const reference::Crossing& c :
             reference::crossings(fromLight, tris, dd, reference::Culling::kCasterBack)) {
            ++n.crossings;
            const double at = c.t * glm::length(dd);
            if (std::find(list.begin(), list.end(), c.triangle) == list.end()) {
                if (c.edge < kGridTie) {
                    ++n.edgeTies;
                    continue;
                }
                GNOMON_GRID_FAILURE(n, where << ": the ray (" << dd.x << ", " << dd.y << ", "
                                             << dd.z << ") crosses triangle " << c.triangle
                                             << " at distance " << at << " (edge margin " << c.edge
                                             << ") but face " << face << " cell " << located
                                             << " does not list it");
            } else if (at < bound || (c.triangle != nearest && at < others)) {
                GNOMON_GRID_FAILURE(
                    n, where << ": crossing of triangle " << c.triangle << " at distance " << at
                             << " is nearer than the cell minimum " << bound << " (others "
                             << others << ", nearest " << nearest << ")");
            }
        }
    };
    std::mt19937 rng(1234u + resolution * 7u + std::uint32_t(lightIndex));
    std::uniform_real_distribution<float> unit(0.02f, 0.98f);
    std::uniform_int_distribution<std::uint32_t> pick(0, grid.cellsPerFace() - 1);
    const double half = 0.5 * double(light.coneAngleDegrees) * kPi / 180.0;
    const glm::dvec3 axis = glm::normalize(glm::dvec3(light.direction));
    for (std::uint32_t f = 0; f < grid.faceCount(); ++f) {
        const bool all = sampledCellsPerFace >= grid.cellsPerFace();
        const std::uint32_t cells = all ? grid.cellsPerFace() : sampledCellsPerFace;
        for (std::uint32_t k = 0; k < cells; ++k) {
            const std::uint32_t cell = all ? k : pick(rng);
            const float cx = float(cell % resolution), cy = float(cell / resolution);
            const float samples[7][2] = {{cx, cy},
                                         {cx + 1, cy},
                                         {cx, cy + 1},
                                         {cx + 1, cy + 1},
                                         {cx + unit(rng), cy + unit(rng)},
                                         {cx + unit(rng), cy + unit(rng)},
                                         {cx + unit(rng), cy + unit(rng)}};
            for (int s = 0; s < 7; ++s) {
                const bool interior = s >= 4;
                const glm::vec3 d = grid.cellDirection(f, samples[s][0], samples[s][1]);
                std::uint32_t face = 0, located = 0;
                const bool ok = grid.locate(d, face, located);
                const glm::dvec3 dd(d);
                if (spot) {
                    const double angle =
                        std::acos(std::clamp(glm::dot(axis, glm::normalize(dd)), -1.0, 1.0));
                    if (std::abs(angle - half) < 1e-6) continue;  // on the cone: either answer
                    if (ok != (angle < half))
                        GNOMON_GRID_FAILURE(n, where << ": locate says "
                                                     << (ok ? "inside" : "outside")
                                                     << " the cone for a direction " << angle - half
                                                     << " rad from its boundary");
                }
                if (!ok) continue;
                if (interior && (face != f || located != cell))
                    GNOMON_GRID_FAILURE(n, where << ": cellDirection(" << f << ", " << samples[s][0]
                                                 << ", " << samples[s][1] << ") locates to face "
                                                 << face << " cell " << located << ", not " << f
                                                 << "/" << cell);
                checkRay(dd, face, located);
            }
        }
    }
    // Rays aimed at points of every triangle the grid must hold: random interior points, the
    // corners (a corner ray touches its own triangle only at the boundary: an edge tie), and
    // points 1e-4 inside each edge, where the cells a triangle must be listed in end.
    for (std::size_t i = 0; i < tris.size(); ++i) {
        const glm::dvec3 a = tris.vertex(i, 0), b = tris.vertex(i, 1), c = tris.vertex(i, 2);
        for (int k = 0; k < 12; ++k) {
            glm::dvec3 w;
            if (k < 3) {
                w = glm::dvec3(0.0);
                w[k] = 1.0;
            } else if (k >= 6) {
                const int e = k % 3;  // the edge opposite vertex e
                const double along = unit(rng), inside = 1e-4;
                w = glm::dvec3(0.0);
                w[(e + 1) % 3] = (1.0 - inside) * along;
                w[(e + 2) % 3] = (1.0 - inside) * (1.0 - along);
                w[e] = inside;
            } else {
                w = glm::dvec3(unit(rng), unit(rng), unit(rng));
                w /= w.x + w.y + w.z;
            }
            const glm::vec3 d(w.x * a + w.y * b + w.z * c - l);
            std::uint32_t face = 0, located = 0;
            if (!grid.locate(d, face, located)) continue;
            checkRay(glm::dvec3(d), face, located);
        }
    }
    std::printf(
        "[light grid] %s (%s): %zu rays, %zu crossings, %zu missing at edge ties, %zu "
        "failures\n",
        where.c_str(),
        grid.keepsNearest() ? "distance order, nearest kept"
                            : (grid.distanceOrdered() ? "distance order" : "id order"),
        n.rays, n.crossings, n.edgeTies, n.failures);
    EXPECT_EQ(n.failures, 0u) << where;
    return n;
}

class LightGridInvariant : public ::testing::TestWithParam<std::string> {};

TEST_P(LightGridInvariant, ListsCoverRaysAndBoundDistances) {
    const TestScene scene = generatedScene(GetParam());
    for (std::size_t l = 0; l < scene.lights.size(); ++l) {
        // Directional grids have their own invariant test (directional_grid_test.cpp).
        if (scene.lights[l].type == LightType::kDirectional) continue;
        std::size_t crossings = 0;
        for (std::uint32_t res : {1u, 7u, 32u, 200u})  // 200: the default, cells sampled
            crossings += checkGrid(scene, l, res, res == 200 ? 600 : res * res).crossings;
        EXPECT_GT(crossings, 1000u) << "light " << l << " should see the scene";
    }
}

// The SIMD setup (grid/light_rect_kernel.inl, grid/light_setup_kernel.inl) against its one-lane
// instance, which runs the scalar build's operations: the same cells, lists and setups, bit for
// bit. The scenes put lights in planes, on edges and inside rooms, so triangles crossing a face's
// near plane (the lanes the kernel hands to the scalar clip) and directions on cube edges both
// occur.
TEST_P(LightGridInvariant, EveryKernelWidthListsTheSameCells) {
    const TestScene scene = generatedScene(GetParam());
    const detail::KernelIsa widest = detail::detectKernelIsa();
    int compared = 0;
    for (const Light& light : scene.lights) {
        if (light.type == LightType::kDirectional) continue;
        for (std::uint32_t res : {7u, 200u}) {
            SerialScheduler serial;
            detail::LightGrid ref;
            ref.build(scene.input(), light, res, serial);  // the one-lane kernel
            for (detail::KernelIsa isa :
                 {detail::KernelIsa::kSse2, detail::KernelIsa::kAvx2, detail::KernelIsa::kAvx512}) {
                if (isa > widest) continue;
                const detail::GridKernels kernels = detail::gridKernelsFor(isa);
                detail::LightGrid got;
                got.build(scene.input(), light, res, serial, detail::BinSort::kMaxReferences,
                          &kernels);
                ++compared;
                const std::string where = scene.name + " " + detail::kernelIsaName(isa) +
                                          " resolution " + std::to_string(res);
                ASSERT_EQ(got.references(), ref.references()) << where;
                ASSERT_GT(ref.references(), 0u) << where;
                ASSERT_EQ(firstGridDifference(ref, got, ref.faceCount() * ref.cellsPerFace(),
                                              [](const detail::LightGrid& g, std::uint32_t c) {
                                                  return g.cellTrianglesAt(c);
                                              }),
                          "")
                    << where;
                // The cell bounds of grid/cell_bound_kernel.inl, where the grid keeps them.
                ASSERT_EQ(got.keepsNearest(), ref.keepsNearest()) << where;
                for (std::uint32_t f = 0; f < ref.faceCount() && ref.keepsNearest(); ++f)
                    for (std::uint32_t c = 0; c < ref.cellsPerFace(); ++c) {
                        const float a = ref.cellOtherMinDistance(f, c),
                                    b = got.cellOtherMinDistance(f, c);
                        ASSERT_EQ(got.cellNearestTriangle(f, c), ref.cellNearestTriangle(f, c))
                            << where << " face " << f << " cell " << c;
                        ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0)
                            << where << " face " << f << " cell " << c;
                    }
            }
        }
    }
    if (compared == 0) GTEST_SKIP() << "this CPU runs no SIMD path";
}

INSTANTIATE_TEST_SUITE_P(Generated, LightGridInvariant, ::testing::ValuesIn(generatedSceneNames()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace gnomon::testing
