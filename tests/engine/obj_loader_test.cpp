// OBJ loading: tests/data/cube_colors.obj (hand-written) and small files written per test;
// counts, winding, colours and closure checked against hand-computed values.

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "gltf_test_writer.h"
#include "gnomon/engine/scene_loader.h"

namespace gnomon::engine {
namespace {

namespace fs = std::filesystem;

class ObjLoaderTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = testing::makeTestDir(
            "obj_loader", ::testing::UnitTest::GetInstance()->current_test_info()->name());
    }
    void TearDown() override { fs::remove_all(dir_); }

    fs::path write(const std::string& name, const std::string& text) {
        const fs::path file = dir_ / name;
        testing::writeText(file, text);
        return file;
    }

    fs::path dir_;
};

void expectFailure(const LoadResult& r, const fs::path& file, const std::string& reason) {
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find(file.filename().string()), std::string::npos) << r.error;
    EXPECT_NE(r.error.find(reason), std::string::npos) << r.error;
    EXPECT_EQ(r.error.find('\n'), std::string::npos) << r.error;
}

TEST(ObjLoaderData, ColouredCube) {
    const fs::path file = fs::path(GNOMON_TEST_DATA_DIR) / "cube_colors.obj";
    const LoadResult r = loadScene(file);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.scene.meshes.size(), 1u);
    ASSERT_EQ(r.scene.nodes.size(), 1u);
    EXPECT_EQ(r.scene.roots, (std::vector<int>{0}));
    EXPECT_EQ(r.scene.nodes[0].mesh, 0);
    const Mesh& m = r.scene.meshes[0];
    EXPECT_EQ(m.name, "cube");
    EXPECT_EQ(m.positions.size(), 8u);  // corners shared: no normals or materials split them
    EXPECT_EQ(m.triangleCount(), 12u);
    EXPECT_TRUE(m.normals.empty());
    ASSERT_EQ(m.colors.size(), 8u);
    for (std::size_t i = 0; i < 8; ++i)
        EXPECT_EQ(m.colors[i], m.positions[i]) << i;
    // Every triangle still faces outward after triangulation.
    const glm::vec3 centre(0.5f);
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        const glm::vec3 a = m.positions[m.indices[3 * t]];
        const glm::vec3 b = m.positions[m.indices[3 * t + 1]];
        const glm::vec3 c = m.positions[m.indices[3 * t + 2]];
        EXPECT_GT(glm::dot(glm::cross(b - a, c - a), (a + b + c) / 3.0f - centre), 0.0f) << t;
    }
    EXPECT_TRUE(m.closed);
    EXPECT_EQ(r.scene.instancedTriangleCount(), 12u);
}

TEST(ObjLoaderData, ClosureOverride) {
    const fs::path file = fs::path(GNOMON_TEST_DATA_DIR) / "cube_colors.obj";
    LoadOptions options;
    options.closure = ClosureOverride::kForceOpen;
    const LoadResult r = loadObj(file, options);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_FALSE(r.scene.meshes[0].closed);
}

TEST_F(ObjLoaderTest, ShapesBecomeMeshesAndRootsColouredByMaterial) {
    write("two.mtl", "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 0.5\n");
    const fs::path file = write("two.obj",
                                "mtllib two.mtl\n"
                                "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                "vn 0 0 1\n"
                                "o first\nusemtl red\nf 1//1 2//1 3//1\n"
                                "o second\nusemtl blue\nf 1 2 4\nf 2 3 4\n");
    const LoadResult r = loadScene(file);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.scene.meshes.size(), 2u);
    EXPECT_EQ(r.scene.roots, (std::vector<int>{0, 1}));
    EXPECT_EQ(r.scene.nodes[1].mesh, 1);
    const Mesh& first = r.scene.meshes[0];
    const Mesh& second = r.scene.meshes[1];
    EXPECT_EQ(first.name, "first");
    EXPECT_EQ(second.name, "second");
    EXPECT_EQ(first.triangleCount(), 1u);
    EXPECT_EQ(second.triangleCount(), 2u);
    EXPECT_EQ(first.positions, (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
    EXPECT_EQ(first.normals, (std::vector<glm::vec3>(3, glm::vec3(0, 0, 1))));
    EXPECT_EQ(first.colors, (std::vector<glm::vec3>(3, glm::vec3(1, 0, 0))));
    EXPECT_TRUE(second.normals.empty());
    EXPECT_EQ(second.positions.size(), 4u);
    EXPECT_EQ(second.colors, (std::vector<glm::vec3>(4, glm::vec3(0, 0, 0.5f))));
    EXPECT_FALSE(first.closed);
}

TEST_F(ObjLoaderTest, FaceIndexOutOfRange) {
    const fs::path file = write("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
    expectFailure(loadScene(file), file, "vertex index 9 out of range (file has 3 vertices)");
}

TEST_F(ObjLoaderTest, QuadIndexOutOfRange) {
    // tinyobjloader drops such a quad with a warning; it must not vanish silently.
    const fs::path file =
        write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nf 1 2 3 12\n");
    expectFailure(loadScene(file), file, "out of range");
}

TEST_F(ObjLoaderTest, NegativeIndexOutOfRange) {
    const fs::path file = write("negative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -7\n");
    expectFailure(loadScene(file), file, "out of range");
}

TEST_F(ObjLoaderTest, NormalIndexOutOfRange) {
    const fs::path file =
        write("normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n");
    expectFailure(loadScene(file), file, "normal index 2 out of range (file has 1 normals)");
}

TEST_F(ObjLoaderTest, NoFaces) {
    const fs::path file = write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    expectFailure(loadScene(file), file, "no faces");
}

TEST_F(ObjLoaderTest, ZeroFaceIndexIsAParseError) {
    const fs::path file = write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
    expectFailure(loadScene(file), file, "invalid OBJ");
}

TEST_F(ObjLoaderTest, EmptyAndMissingFiles) {
    const fs::path empty = write("empty.obj", "");
    expectFailure(loadScene(empty), empty, "file is empty");
    const fs::path missing = dir_ / "missing.obj";
    expectFailure(loadScene(missing), missing, "cannot open file");
}

TEST_F(ObjLoaderTest, NonFinitePositionsAreCounted) {
    // 1e999 overflows to infinity in tinyobjloader's number parser.
    const fs::path file = write("inf.obj", "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n");
    const LoadResult r = loadScene(file);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_TRUE(std::isinf(r.scene.meshes[0].positions[1].x));
    bool warned = false;
    for (const std::string& w : r.warnings) {
        warned = warned || w.find("1 vertices have non-finite positions") != std::string::npos;
    }
    EXPECT_TRUE(warned) << ::testing::PrintToString(r.warnings);
}

}  // namespace
}  // namespace gnomon::engine
