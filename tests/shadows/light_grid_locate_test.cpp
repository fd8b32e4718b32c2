// Cube-map edges and corners of a point light: a shadow ray exactly on an edge (|dx| == |dy|)
// or a corner (|dx| == |dy| == |dz|) belongs to exactly one face (ties go to x, then y, then z),
// cellDirection and locate are inverse, and occlusion along such rays is exact.

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "brute_force_tracer.h"
#include "gnomon/frame_output.h"
#include "grid/light_grid.h"
#include "test_scenes.h"

namespace gnomon::testing {
namespace {

// The face that owns direction q by the documented rule, as (axis, sign).
std::pair<int, float> owningAxis(const glm::vec3& q) {
    int axis = 0;
    for (int a = 1; a < 3; ++a)
        if (std::abs(q[a]) > std::abs(q[axis])) axis = a;  // strict: ties keep the lower axis
    return {axis, q[axis] < 0.0f ? -1.0f : 1.0f};
}

int faceOf(const detail::LightGrid& grid, int axis, float sign) {
    glm::vec3 w(0.0f);
    w[axis] = sign;
    int found = -1;
    for (std::uint32_t f = 0; f < grid.faceCount(); ++f)
        if (glm::dot(glm::normalize(grid.face(f).w), w) > 0.9999f) {
            EXPECT_EQ(found, -1) << "two faces look along axis " << axis;
            found = int(f);
        }
    return found;
}

// Every direction whose components are in {-1, 0, 1} with at least two equal magnitudes, plus
// the edges with a smaller third component: the cube's 12 edges and 8 corners, exactly.
std::vector<glm::vec3> edgeAndCornerDirections() {
    std::vector<glm::vec3> out;
    const float vals[] = {-1.0f, 0.0f, 1.0f};
    for (float x : vals)
        for (float y : vals)
            for (float z : vals) {
                const int zeros = (x == 0) + (y == 0) + (z == 0);
                if (zeros <= 1) out.push_back({x, y, z});
            }
    for (float a : {-1.0f, 1.0f})
        for (float b : {-1.0f, 1.0f})
            for (float c : {-0.5f, 0.25f}) {
                out.push_back({a, b, c});
                out.push_back({a, c, b});
                out.push_back({c, a, b});
            }
    return out;
}

detail::LightGrid pointGrid(const TestScene& scene, const glm::vec3& at, std::uint32_t resolution) {
    detail::LightGrid grid;
    SerialScheduler serial;
    grid.build(scene.input(), pointLight(at), resolution, serial);
    return grid;
}

TestScene farTriangle() {
    TestScene s;
    s.add(grid({5, 5, 5}, {1, 0, 0}, {0, 1, 0}, 1, 1), false);
    return s;
}

TEST(LightGridLocate, EdgeAndCornerDirectionsBelongToExactlyOneFace) {
    const TestScene scene = farTriangle();
    for (std::uint32_t res : {1u, 2u, 7u, 200u}) {
        const detail::LightGrid grid = pointGrid(scene, {0, 0, 0}, res);
        ASSERT_EQ(grid.faceCount(), 6u);
        for (const glm::vec3& q : edgeAndCornerDirections()) {
            const auto [axis, sign] = owningAxis(q);
            const int expected = faceOf(grid, axis, sign);
            ASSERT_GE(expected, 0);
            std::uint32_t face = 99, cell = 0;
            for (float scale : {1.0f, 0.25f, 3.0f, 4096.0f}) {  // exact multiples keep the tie
                ASSERT_TRUE(grid.locate(scale * q, face, cell));
                EXPECT_EQ(int(face), expected) << "q = (" << q.x << ", " << q.y << ", " << q.z
                                               << ") * " << scale << " at resolution " << res;
                EXPECT_LT(cell, grid.cellsPerFace());
            }
            // Off the tie by one part in 2^20, the other candidate faces take the ray.
            for (int b = 0; b < 3; ++b) {
                if (b == axis || std::abs(q[b]) != std::abs(q[axis])) continue;
                glm::vec3 nudged = q;
                nudged[b] *= 1.0f + 1.0f / 1048576.0f;
                ASSERT_TRUE(grid.locate(nudged, face, cell));
                EXPECT_EQ(int(face), faceOf(grid, b, q[b] < 0 ? -1.0f : 1.0f))
                    << "nudged towards axis " << b << " at resolution " << res;
            }
        }
        std::uint32_t face = 0, cell = 0;
        EXPECT_FALSE(grid.locate({0, 0, 0}, face, cell));
    }
}

TEST(LightGridLocate, CellDirectionAndLocateRoundTrip) {
    const TestScene scene = farTriangle();
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> unit(0.01f, 0.99f);
    for (std::uint32_t res : {1u, 2u, 7u, 200u}) {
        const detail::LightGrid grid = pointGrid(scene, {0.5f, -2.0f, 3.0f}, res);
        for (std::uint32_t f = 0; f < 6; ++f) {
            // Random points inside cells come back to their cell.
            std::uniform_int_distribution<std::uint32_t> pick(0, res - 1);
            for (int k = 0; k < 300; ++k) {
                const std::uint32_t cx = pick(rng), cy = pick(rng);
                const float fx = float(cx) + unit(rng), fy = float(cy) + unit(rng);
                const glm::vec3 d = grid.cellDirection(f, fx, fy);
                std::uint32_t face = 99, cell = 0;
                ASSERT_TRUE(grid.locate(d, face, cell));
                EXPECT_EQ(face, f);
                EXPECT_EQ(cell, cy * res + cx) << "face " << f << " (" << fx << ", " << fy << ")";
            }
            // The face's corners are cube corners, its border midpoints cube edges; they are
            // owned by the rule, whichever face they are generated from.
            const float r = float(res), h = 0.5f * float(res);
            const float border[8][2] = {{0, 0}, {r, 0}, {0, r}, {r, r},
                                        {h, 0}, {h, r}, {0, h}, {r, h}};
            for (int b = 0; b < 8; ++b) {
                const glm::vec3 d = grid.cellDirection(f, border[b][0], border[b][1]);
                const glm::vec3 a = glm::abs(d);
                const float big = std::max(a.x, std::max(a.y, a.z));
                const int ties = (a.x > big * (1 - 1e-6f)) + (a.y > big * (1 - 1e-6f)) +
                                 (a.z > big * (1 - 1e-6f));
                EXPECT_EQ(ties, b < 4 ? 3 : 2)
                    << "face " << f << " border point " << b << " is not on a cube corner/edge";
                std::uint32_t face = 99, cell = 0;
                ASSERT_TRUE(grid.locate(d, face, cell));
                const auto [axis, sign] = owningAxis(d);
                EXPECT_EQ(int(face), faceOf(grid, axis, sign));
            }
        }
    }
}

// Small two-sided triangles centred on edge and corner directions at distance 0.5 from a light
// at the origin, turned so that no side lines up with a face boundary. Shadow rays exactly along
// those directions are blocked when P is beyond 0.5 and free when P is nearer.
TEST(LightGridLocate, OcclusionAlongExactEdgeAndCornerRays) {
    TestScene scene;
    const std::vector<glm::vec3> dirs = edgeAndCornerDirections();
    for (std::size_t i = 0; i < dirs.size(); ++i) {
        const glm::vec3 n = glm::normalize(dirs[i]);
        const glm::vec3 c = 0.5f * n;
        glm::vec3 t = glm::normalize(
            glm::cross(n, glm::normalize(glm::vec3(0.3f, 0.7f, -0.2f) + 0.1f * float(i) * n)));
        const glm::vec3 b = glm::cross(n, t);
        const float r = 0.04f;
        IndexedMesh m;
        m.positions = {c + r * t, c + r * (-0.5f * t + 0.866f * b),
                       c + r * (-0.5f * t - 0.866f * b)};
        m.indices = {0, 1, 2};
        scene.add(m, false);
    }
    const reference::Triangles tris = reference::toDouble(scene.input());
    const reference::OriginView fromLight(tris, {0, 0, 0});
    std::vector<Light> lights = {pointLight({0, 0, 0}), spotLight({0, 0, 0}, {1, -1, 0}, 120.0f),
                                 spotLight({0, 0, 0}, {0, -1, 0}, 150.0f)};
    SerialScheduler serial;
    for (const Light& light : lights)
        for (std::uint32_t res : {1u, 2u, 7u, 200u}) {
            detail::LightGrid grid;
            grid.build(scene.input(), light, res, serial);
            std::size_t checked = 0, blockers = 0;
            for (const glm::vec3& q0 : dirs)
                for (float len : {1.0f, 0.25f}) {
                    const glm::vec3 q = len * q0;
                    std::uint32_t face = 0, cell = 0;
                    if (!grid.locate(q, face, cell)) {
                        EXPECT_EQ(light.type, LightType::kSpot) << "a point light owns every ray";
                        continue;
                    }
                    // The truth: every triangle crossing the open segment (0, q) must be listed
                    // in the ray's cell (the kernels test only the cell's list).
                    const auto listed = grid.cellTriangles(face, cell);
                    for (const reference::Crossing& c : reference::crossings(
                             fromLight, tris, glm::dvec3(q), reference::Culling::kNone)) {
                        ASSERT_GT(c.edge, 1e-3)
                            << "test geometry should keep rays off triangle edges";
                        if (!(c.t < 1.0)) continue;
                        ++blockers;
                        EXPECT_NE(std::find(listed.begin(), listed.end(), c.triangle), listed.end())
                            << (light.type == LightType::kSpot ? "spot" : "point") << " resolution "
                            << res << " q = (" << q.x << ", " << q.y << ", " << q.z << ")"
                            << " misses triangle " << c.triangle;
                    }
                    ++checked;
                }
            EXPECT_GT(checked, dirs.size() / 2);
            EXPECT_GT(blockers, 0u) << "the test rays must cross some triangle";
        }
}

}  // namespace
}  // namespace gnomon::testing
