// Test 5: gnomon::isEdgeManifold on meshes whose closure is known by construction.

#include <vector>

#include <gtest/gtest.h>

#include "gnomon/mesh_closure.h"
#include "test_scenes.h"

namespace gnomon::testing {
namespace {

bool closed(const IndexedMesh& m) {
    return isEdgeManifold(m.positions.data(), m.positions.size(), m.indices.data(),
                          m.triangleCount());
}

// Counter-clockwise seen from outside: the normal of each face points away from the opposite
// vertex.
IndexedMesh tetrahedron() {
    IndexedMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    return m;
}

TEST(MeshClosure, TetrahedronIsClosed) {
    EXPECT_TRUE(closed(tetrahedron()));
}

TEST(MeshClosure, OneFaceRemovedIsOpen) {
    IndexedMesh m = tetrahedron();
    m.indices.resize(9);
    EXPECT_FALSE(closed(m));
}

TEST(MeshClosure, OneTriangleFlippedIsNotConsistentlyWound) {
    IndexedMesh m = tetrahedron();
    std::swap(m.indices[4], m.indices[5]);
    EXPECT_FALSE(closed(m));
}

TEST(MeshClosure, AllTrianglesFlippedIsStillClosed) {
    // Inward winding (a room seen from inside) is still an oriented closed manifold.
    EXPECT_TRUE(closed(flipped(tetrahedron())));
    EXPECT_TRUE(closed(flipped(box({5, 2, 5}))));
}

TEST(MeshClosure, SplitVerticesAreWeldedByPosition) {
    // Every face with its own three vertices, as a mesh split for flat normals is.
    const IndexedMesh t = tetrahedron();
    IndexedMesh split;
    for (std::uint32_t i : t.indices) {
        split.positions.push_back(t.positions[i]);
        split.indices.push_back(std::uint32_t(split.positions.size() - 1));
    }
    EXPECT_TRUE(closed(split));
    // Moving one copy of a corner tears the seam open.
    split.positions[0].x += 1e-3f;
    EXPECT_FALSE(closed(split));
}

TEST(MeshClosure, DegenerateTrianglesMakeItOpen) {
    IndexedMesh m = tetrahedron();
    m.indices.insert(m.indices.end(), {1, 1, 2});  // two equal indices
    EXPECT_FALSE(closed(m));
    IndexedMesh w = tetrahedron();
    w.positions.push_back(w.positions[1]);  // equal positions under welding
    w.indices.insert(w.indices.end(), {1, 4, 2});
    EXPECT_FALSE(closed(w));
}

TEST(MeshClosure, EdgeSharedByFourTrianglesIsNotManifold) {
    // Two tetrahedra sharing the edge (0, 1) only.
    IndexedMesh m = tetrahedron();
    const std::uint32_t base = std::uint32_t(m.positions.size());
    m.positions.push_back({0.5f, -1, 0});
    m.positions.push_back({0.5f, 0, -1});
    const std::uint32_t a = base, b = base + 1;
    // A second tetrahedron (0, 1, a, b), outward counter-clockwise.
    const std::uint32_t second[] = {0, 1, a, 0, a, b, 0, b, 1, 1, b, a};
    IndexedMesh two = m;
    two.indices.insert(two.indices.end(), std::begin(second), std::end(second));
    IndexedMesh alone;
    alone.positions = m.positions;
    alone.indices.assign(std::begin(second), std::end(second));
    ASSERT_TRUE(closed(alone)) << "the second tetrahedron on its own is closed";
    EXPECT_FALSE(closed(two));
}

TEST(MeshClosure, DuplicatedFaceIsNotManifold) {
    IndexedMesh m = tetrahedron();
    m.indices.insert(m.indices.end(), {0, 2, 1});
    EXPECT_FALSE(closed(m));
}

TEST(MeshClosure, GeneratedTestMeshes) {
    EXPECT_TRUE(closed(icosphere(0)));
    EXPECT_TRUE(closed(icosphere(3)));
    EXPECT_TRUE(closed(blob(2, 0.2f, 0.3f)));
    EXPECT_TRUE(closed(box({1, 2, 3})));
    EXPECT_FALSE(closed(grid({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 3, 3)));
}

}  // namespace
}  // namespace gnomon::testing
