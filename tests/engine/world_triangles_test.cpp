// WorldTriangles::flatten against transforms computed by hand (and, for a large grid, by an
// explicit rotate-scale-translate formula), bitwise identical for 1 and 8 threads.

#include "gnomon/engine/world_triangles.h"

#include <cmath>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "gnomon/engine/job_system.h"

namespace gnomon::engine {
namespace {

void expectVec3Near(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-5f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

glm::quat rotationZ(float degrees) {
    const float half = glm::radians(degrees) / 2.0f;
    return glm::quat(std::cos(half), 0.0f, 0.0f, std::sin(half));
}

Mesh triangle(std::vector<glm::vec3> positions) {
    Mesh m;
    m.positions = std::move(positions);
    m.indices = {0, 1, 2};
    return m;
}

/// Four instances, each checked by hand below:
///  A: unit right triangle (normals +Z, colours R, G, B, closed), T(1,2,3) Rz90 S(2)
///  B: the same mesh mirrored by S(-1,1,1), T(0,0,-1)
///  C: a triangle in the plane x + y = 1 with normal (1,1,0)/sqrt2, non-uniform S(2,1,1)
///  D: a triangle without normals or colours, T(5,0,0)
Scene fourInstances() {
    Scene s;
    Mesh tri = triangle({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    tri.normals.assign(3, glm::vec3(0, 0, 1));
    tri.colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    tri.closed = true;
    Mesh slope = triangle({{1, 0, 0}, {0, 1, 0}, {1, 0, 1}});
    slope.normals.assign(3, glm::normalize(glm::vec3(1, 1, 0)));
    Mesh bare = triangle({{0, 0, 0}, {0, 0, 1}, {0, 1, 0}});
    s.meshes = {tri, slope, bare};
    s.nodes.resize(4);
    s.nodes[0].mesh = 0;
    s.nodes[0].translation = {1, 2, 3};
    s.nodes[0].rotation = rotationZ(90.0f);
    s.nodes[0].scale = glm::vec3(2.0f);
    s.nodes[1].mesh = 0;
    s.nodes[1].translation = {0, 0, -1};
    s.nodes[1].scale = {-1, 1, 1};
    s.nodes[2].mesh = 1;
    s.nodes[2].scale = {2, 1, 1};
    s.nodes[3].mesh = 2;
    s.nodes[3].translation = {5, 0, 0};
    s.roots = {0, 1, 2, 3};
    return s;
}

TEST(WorldTrianglesTest, FourInstancesByHand) {
    const Scene s = fourInstances();
    std::vector<glm::mat4> world;
    s.computeWorldMatrices(world);
    JobSystem jobs(2);
    WorldTriangles w;
    w.flatten(s, world, jobs);
    ASSERT_EQ(w.count(), 4u);
    const TriangleInput in = w.view();
    ASSERT_EQ(in.count, 4u);
    ASSERT_NE(in.normals, nullptr);
    ASSERT_NE(in.colors, nullptr);
    ASSERT_NE(in.flags, nullptr);

    // A: p -> (1,2,3) + Rz90(2p), Rz90 (x,y,z) -> (-y,x,z).
    expectVec3Near(in.positions[0], {1, 2, 3});
    expectVec3Near(in.positions[1], {1, 4, 3});
    expectVec3Near(in.positions[2], {-1, 2, 3});
    for (int k = 0; k < 3; ++k)
        expectVec3Near(in.normals[k], {0, 0, 1});
    EXPECT_EQ(in.colors[0], glm::vec3(1, 0, 0));
    EXPECT_EQ(in.colors[1], glm::vec3(0, 1, 0));
    EXPECT_EQ(in.colors[2], glm::vec3(0, 0, 1));
    EXPECT_EQ(in.flags[0], kTriangleClosed);

    // B: p -> (-x, y, z - 1), corners 1 and 2 swapped to stay counter-clockwise.
    expectVec3Near(in.positions[3], {0, 0, -1});
    expectVec3Near(in.positions[4], {0, 1, -1});
    expectVec3Near(in.positions[5], {-1, 0, -1});
    for (int k = 3; k < 6; ++k)
        expectVec3Near(in.normals[k], {0, 0, 1});
    EXPECT_EQ(in.colors[3], glm::vec3(1, 0, 0));
    EXPECT_EQ(in.colors[4], glm::vec3(0, 0, 1));
    EXPECT_EQ(in.colors[5], glm::vec3(0, 1, 0));
    // Its geometric normal agrees with the transformed shading normal: front face kept.
    const glm::vec3 geometricB = glm::normalize(
        glm::cross(in.positions[4] - in.positions[3], in.positions[5] - in.positions[3]));
    expectVec3Near(geometricB, in.normals[3]);
    EXPECT_EQ(in.flags[1], kTriangleClosed);  // mirrored closed mesh stays closed

    // C: (x, y, z) -> (2x, y, z): the plane x/2 + y = 1, normal (1, 2, 0) / sqrt5 (inverse
    // transpose, not the plain matrix, which would give (2, 1, 0) / sqrt5).
    expectVec3Near(in.positions[6], {2, 0, 0});
    expectVec3Near(in.positions[7], {0, 1, 0});
    expectVec3Near(in.positions[8], {2, 0, 1});
    const float r5 = 1.0f / std::sqrt(5.0f);
    for (int k = 6; k < 9; ++k)
        expectVec3Near(in.normals[k], {r5, 2 * r5, 0});
    for (int k = 6; k < 9; ++k)
        EXPECT_EQ(in.colors[k], glm::vec3(1.0f));  // no colours: white
    EXPECT_EQ(in.flags[2], 0);

    // D: translated; no normals of its own, so the geometric one, (0,0,1) x (0,1,0) = (-1,0,0).
    expectVec3Near(in.positions[9], {5, 0, 0});
    expectVec3Near(in.positions[10], {5, 0, 1});
    expectVec3Near(in.positions[11], {5, 1, 0});
    for (int k = 9; k < 12; ++k)
        expectVec3Near(in.normals[k], {-1, 0, 0});
    EXPECT_EQ(in.flags[3], 0);
}

// A corner whose normal cannot be used (zero, or infinite once transformed) takes the triangle's
// geometric normal; the other corners of the same triangle keep their own.
TEST(WorldTrianglesTest, CornersWithoutAUsableNormalTakeTheGeometricOne) {
    Scene s;
    Mesh m = triangle({{0, 0, 0}, {1, 0, 0}, {0, 0, -1}});  // in y = 0, front face +y
    const glm::vec3 tilted = glm::normalize(glm::vec3(1, 1, 0));
    m.normals = {glm::vec3(0.0f), tilted, glm::vec3(INFINITY, 0, 0)};
    s.meshes = {m};
    s.nodes.resize(1);
    s.nodes[0].mesh = 0;
    s.nodes[0].translation = {0, 3, 0};
    s.roots = {0};
    std::vector<glm::mat4> world;
    s.computeWorldMatrices(world);
    JobSystem jobs(1);
    WorldTriangles w;
    w.flatten(s, world, jobs);
    const TriangleInput in = w.view();
    ASSERT_EQ(in.count, 1u);
    ASSERT_NE(in.normals, nullptr);
    // (1, 0, 0) x (0, 0, -1) = (0, 1, 0).
    expectVec3Near(in.normals[0], {0, 1, 0});
    expectVec3Near(in.normals[1], tilted);
    expectVec3Near(in.normals[2], {0, 1, 0});
}

TEST(WorldTrianglesTest, NodeOrderIsDepthFirst) {
    Scene s;
    s.meshes = {triangle({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}})};
    s.nodes.resize(3);
    for (Node& n : s.nodes)
        n.mesh = 0;
    s.nodes[0].children = {2};
    s.nodes[1].translation = {100, 0, 0};
    s.nodes[2].translation = {10, 0, 0};
    s.roots = {0, 1};  // order: node 0, its child node 2, then node 1
    std::vector<glm::mat4> world;
    s.computeWorldMatrices(world);
    JobSystem jobs(1);
    WorldTriangles w;
    w.flatten(s, world, jobs);
    const TriangleInput in = w.view();
    ASSERT_EQ(in.count, 3u);
    EXPECT_EQ(in.positions[0].x, 0.0f);
    EXPECT_EQ(in.positions[3].x, 10.0f);
    EXPECT_EQ(in.positions[6].x, 100.0f);
    EXPECT_EQ(in.normals, nullptr);  // no mesh has normals
    EXPECT_EQ(in.colors, nullptr);   // no mesh has colours: the module uses white
}

/// An n x n grid of quads in the z = 0 plane, with normals and colours: 2 n^2 triangles.
Mesh grid(int n) {
    Mesh m;
    for (int y = 0; y <= n; ++y) {
        for (int x = 0; x <= n; ++x) {
            m.positions.emplace_back(float(x), float(y), 0.0f);
            m.normals.emplace_back(0.0f, 0.0f, 1.0f);
            m.colors.emplace_back(float(x) / n, float(y) / n, 0.5f);
        }
    }
    const auto at = [n](int x, int y) { return std::uint32_t(y * (n + 1) + x); };
    for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) {
            m.indices.insert(m.indices.end(), {at(x, y), at(x + 1, y), at(x + 1, y + 1)});
            m.indices.insert(m.indices.end(), {at(x, y), at(x + 1, y + 1), at(x, y + 1)});
        }
    }
    return m;
}

TEST(WorldTrianglesTest, ParallelFlattenIsIdenticalForOneAndEightThreadsAndCorrect) {
    constexpr int kN = 120;  // 28,800 triangles per instance: many parallelFor chunks
    Scene s;
    s.meshes = {grid(kN)};
    s.nodes.resize(2);
    s.nodes[0].mesh = 0;
    s.nodes[0].translation = {3, -1, 2};
    s.nodes[0].rotation = rotationZ(30.0f);
    s.nodes[0].scale = {0.5f, 2.0f, 1.0f};
    s.nodes[1].mesh = 0;
    s.nodes[1].scale = {1, -1, 1};  // mirrored
    s.roots = {0, 1};
    std::vector<glm::mat4> world;
    s.computeWorldMatrices(world);

    JobSystem one(1), eight(8);
    WorldTriangles serial, parallel;
    serial.flatten(s, world, one);
    parallel.flatten(s, world, eight);
    const TriangleInput a = serial.view(), b = parallel.view();
    const std::size_t perInstance = 2u * kN * kN;
    ASSERT_EQ(a.count, 2 * perInstance);
    ASSERT_EQ(b.count, a.count);
    EXPECT_EQ(std::memcmp(a.positions, b.positions, 3 * a.count * sizeof(glm::vec3)), 0);
    EXPECT_EQ(std::memcmp(a.normals, b.normals, 3 * a.count * sizeof(glm::vec3)), 0);
    EXPECT_EQ(std::memcmp(a.colors, b.colors, 3 * a.count * sizeof(glm::vec3)), 0);
    EXPECT_EQ(std::memcmp(a.flags, b.flags, a.count), 0);

    // Instance 0 by formula: scale, rotate by 30 degrees about Z, translate.
    const float c = std::cos(glm::radians(30.0f)), sn = std::sin(glm::radians(30.0f));
    const Mesh& g = s.meshes[0];
    int mismatches = 0;
    for (std::size_t t = 0; t < perInstance; ++t) {
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 p = g.positions[g.indices[3 * t + k]];
            const float x = 0.5f * p.x, y = 2.0f * p.y;
            const glm::vec3 expected(3 + c * x - sn * y, -1 + sn * x + c * y, 2 + p.z);
            if (glm::length(b.positions[3 * t + k] - expected) > 1e-4f) ++mismatches;
        }
    }
    EXPECT_EQ(mismatches, 0);
    // Instance 1 mirrors y, which reverses winding: corners 1 and 2 come out swapped, and the
    // geometric normal stays +Z like the transformed shading normal.
    for (std::size_t t = 0; t < perInstance; t += 997) {
        const std::size_t o = 3 * (perInstance + t);
        const glm::vec3 p0 = g.positions[g.indices[3 * t]];
        const glm::vec3 p1 = g.positions[g.indices[3 * t + 1]];
        const glm::vec3 p2 = g.positions[g.indices[3 * t + 2]];
        EXPECT_EQ(b.positions[o], glm::vec3(p0.x, -p0.y, p0.z));
        EXPECT_EQ(b.positions[o + 1], glm::vec3(p2.x, -p2.y, p2.z));
        EXPECT_EQ(b.positions[o + 2], glm::vec3(p1.x, -p1.y, p1.z));
        const glm::vec3 n =
            glm::cross(b.positions[o + 1] - b.positions[o], b.positions[o + 2] - b.positions[o]);
        EXPECT_GT(n.z, 0.0f);
        expectVec3Near(b.normals[o], {0, 0, 1});
        EXPECT_EQ(b.colors[o + 1], g.colors[g.indices[3 * t + 2]]);
    }
}

TEST(WorldTrianglesTest, BuffersAreReusedAcrossFrames) {
    Scene s = fourInstances();
    std::vector<glm::mat4> world;
    s.computeWorldMatrices(world);
    JobSystem jobs(2);
    WorldTriangles w;
    // Two sets of arrays in turn: every other frame writes into the same ones.
    w.flatten(s, world, jobs);
    const TriangleInput first = w.view();
    w.flatten(s, world, jobs);
    const TriangleInput second = w.view();
    EXPECT_NE(second.positions, first.positions);
    expectVec3Near(second.positions[0], first.positions[0]);
    s.nodes[0].translation = {7, 7, 7};  // an animated frame: same triangle count
    s.computeWorldMatrices(world);
    w.flatten(s, world, jobs);
    EXPECT_EQ(w.view().positions, first.positions);
    EXPECT_EQ(w.view().normals, first.normals);
    EXPECT_EQ(w.view().colors, first.colors);
    EXPECT_EQ(w.view().flags, first.flags);
    expectVec3Near(w.view().positions[0], {7, 7, 7});
    s.roots = {0};  // fewer triangles, then back: still no reallocation
    w.flatten(s, world, jobs);
    EXPECT_EQ(w.count(), 1u);
    EXPECT_EQ(w.view().positions, second.positions);
    s.roots = {0, 1, 2, 3};
    w.flatten(s, world, jobs);
    EXPECT_EQ(w.count(), 4u);
    EXPECT_EQ(w.view().positions, first.positions);
    w.flatten(s, world, jobs);
    EXPECT_EQ(w.view().positions, second.positions);
}

TEST(WorldTrianglesTest, BrokenHandBuiltMeshGivesNonFiniteTriangleNotACrash) {
    Scene s;
    Mesh m = triangle({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    m.indices = {0, 1, 2, 0, 1, 99};
    s.meshes = {m};
    s.nodes.resize(1);
    s.nodes[0].mesh = 0;
    s.roots = {0};
    std::vector<glm::mat4> world;
    s.computeWorldMatrices(world);
    JobSystem jobs(1);
    WorldTriangles w;
    w.flatten(s, world, jobs);
    ASSERT_EQ(w.count(), 2u);
    EXPECT_EQ(w.view().positions[1], glm::vec3(1, 0, 0));
    EXPECT_TRUE(std::isnan(w.view().positions[3].x));
}

}  // namespace
}  // namespace gnomon::engine
