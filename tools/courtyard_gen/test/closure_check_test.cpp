// checkClosure against hand-built meshes whose answer is known without the generator.

#include "closure_check.h"

#include <algorithm>
#include <utility>

#include <gtest/gtest.h>

namespace gnomon::courtyard {
namespace {

// Unit cube, 8 shared corners, 12 triangles counter-clockwise seen from outside.
RenderMesh unitCube() {
    RenderMesh m;
    m.name = "cube";
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                   {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    m.indices = {
        0, 2, 1, 0, 3, 2,  // z = 0, normal -z
        4, 5, 6, 4, 6, 7,  // z = 1, normal +z
        0, 1, 5, 0, 5, 4,  // y = 0, normal -y
        3, 7, 6, 3, 6, 2,  // y = 1, normal +y
        0, 4, 7, 0, 7, 3,  // x = 0, normal -x
        1, 2, 6, 1, 6, 5,  // x = 1, normal +x
    };
    return m;
}

// The same cube with every triangle given its own three vertices (as flat normals split them).
RenderMesh splitCube() {
    const RenderMesh shared = unitCube();
    RenderMesh m;
    m.name = "split";
    for (const std::uint32_t i : shared.indices) {
        m.indices.push_back(static_cast<std::uint32_t>(m.positions.size()));
        m.positions.push_back(shared.positions[i]);
    }
    return m;
}

TEST(ClosureCheck, AcceptsClosedOutwardCube) {
    const ClosureReport r = checkClosure(unitCube());
    EXPECT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.components, 1u);
    EXPECT_EQ(r.weldedVertices, 8u);
    EXPECT_EQ(r.parityTested, 12u);
    EXPECT_DOUBLE_EQ(r.minEdge, 1.0);
    EXPECT_NEAR(r.maxEdge, std::sqrt(2.0), 1e-12);
}

TEST(ClosureCheck, WeldsSplitVerticesByPosition) {
    const ClosureReport r = checkClosure(splitCube());
    EXPECT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.weldedVertices, 8u);
}

TEST(ClosureCheck, RejectsOneFlippedTriangle) {
    RenderMesh m = unitCube();
    std::swap(m.indices[1], m.indices[2]);
    EXPECT_FALSE(checkClosure(m).ok);
}

TEST(ClosureCheck, RejectsInwardCube) {
    RenderMesh m = unitCube();
    for (std::size_t t = 0; t < m.indices.size(); t += 3)
        std::swap(m.indices[t + 1], m.indices[t + 2]);
    const ClosureReport r = checkClosure(m);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("inward"), std::string::npos) << r.error;
}

TEST(ClosureCheck, RejectsOpenMesh) {
    RenderMesh m = unitCube();
    m.indices.resize(m.indices.size() - 3);
    const ClosureReport r = checkClosure(m);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("no opposite"), std::string::npos) << r.error;
}

TEST(ClosureCheck, RejectsTJunction) {
    // Face z = 0 gets a vertex at the middle of its edge y = 0, its neighbour y = 0 does not.
    RenderMesh m = unitCube();
    m.positions.push_back({0.5f, 0, 0});  // 8
    m.indices.erase(m.indices.begin(), m.indices.begin() + 6);
    for (const std::uint32_t i : {0u, 3u, 8u, 8u, 3u, 2u, 8u, 2u, 1u})
        m.indices.push_back(i);
    const ClosureReport r = checkClosure(m);
    EXPECT_FALSE(r.ok);
}

TEST(ClosureCheck, RejectsCubesSharingAnEdge) {
    // A second cube touching the first only along the edge x = 1, y = 1: four triangles meet
    // there, which is not a 2-manifold even though each cube is closed.
    RenderMesh m = unitCube();
    const RenderMesh c = unitCube();
    for (const auto& p : c.positions)
        m.positions.push_back(p + glm::vec3(1, 1, 0));
    for (const std::uint32_t i : c.indices)
        m.indices.push_back(i + 8);
    EXPECT_FALSE(checkClosure(m).ok);
}

TEST(ClosureCheck, AcceptsDisjointAndNestedComponentsEachOutward) {
    RenderMesh m = unitCube();
    const RenderMesh c = unitCube();
    for (const auto& p : c.positions)
        m.positions.push_back(p + glm::vec3(3, 0, 0));
    for (const std::uint32_t i : c.indices)
        m.indices.push_back(i + 8);
    const ClosureReport r = checkClosure(m);
    EXPECT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.components, 2u);
}

TEST(ClosureCheck, RejectsDegenerateTriangle) {
    RenderMesh m = unitCube();
    m.positions.push_back(m.positions[0]);  // same position as corner 0: welds to it
    m.indices.insert(m.indices.end(), {0u, 8u, 1u});
    EXPECT_FALSE(checkClosure(m).ok);
}

}  // namespace
}  // namespace gnomon::courtyard
