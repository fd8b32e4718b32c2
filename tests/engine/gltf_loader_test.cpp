// glTF loading: assets written at test time (gltf_test_writer.h) with hand-computed expected
// counts, transforms and colours; every kind of broken file must give ok=false and one error
// naming the file and the reason.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gltf_test_writer.h"
#include "gnomon/engine/scene_loader.h"
#include "test_meshes.h"

namespace gnomon::engine {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::GltfBuilder;

class GltfLoaderTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = testing::makeTestDir(
            "gltf_loader", ::testing::UnitTest::GetInstance()->current_test_info()->name());
    }
    void TearDown() override { fs::remove_all(dir_); }

    fs::path dir_;
};

void expectVec3Near(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-5f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance) << "x";
    EXPECT_NEAR(actual.y, expected.y, tolerance) << "y";
    EXPECT_NEAR(actual.z, expected.z, tolerance) << "z";
}

bool hasWarningContaining(const LoadResult& r, const std::string& text) {
    for (const std::string& w : r.warnings) {
        if (w.find(text) != std::string::npos) return true;
    }
    return false;
}

/// The failure every broken file must produce: not ok, an error with the file and the reason.
void expectFailure(const LoadResult& r, const fs::path& file, const std::string& reason) {
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find(file.filename().string()), std::string::npos) << r.error;
    EXPECT_NE(r.error.find(reason), std::string::npos) << r.error;
    EXPECT_EQ(r.error.find('\n'), std::string::npos) << "one line: " << r.error;
    EXPECT_TRUE(r.scene.meshes.empty());
}

/// Mesh "quad": primitive 0 is an indexed (u16) quad of two triangles with COLOR_0 as normalized
/// unsigned-byte VEC4; primitive 1 is one non-indexed triangle coloured by its material.
/// Node 0 "parent" rotates 90 degrees about +Z; its child node 1 translates by (2,0,0) and
/// scales by 2 and carries the mesh; node 2 carries a perspective camera at z = 5.
GltfBuilder twoNodeScene() {
    GltfBuilder b;
    const int quadPositions = b.addVec3({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    const std::vector<std::uint8_t> rgba = {255, 0, 0,   255, 0,   255, 0,   255,
                                            0,   0, 255, 255, 255, 255, 255, 255};
    const int quadColors = b.addAccessor(b.addView(rgba.data(), rgba.size()),
                                         testing::kUnsignedByte, 4, "VEC4", /*normalized=*/true);
    const int quadIndices = b.addIndices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3});
    const int triPositions = b.addVec3({{0, 0, 1}, {1, 0, 1}, {0, 1, 1}});
    b.doc["materials"] =
        json::array({{{"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.25, 1.0, 1.0}}}}}});
    b.addMesh("quad",
              json::array({{{"attributes", {{"POSITION", quadPositions}, {"COLOR_0", quadColors}}},
                            {"indices", quadIndices}},
                           {{"attributes", {{"POSITION", triPositions}}}, {"material", 0}}}));
    const float h = std::sqrt(0.5f);
    b.addNode({{"name", "parent"}, {"rotation", {0.0, 0.0, h, h}}, {"children", {1}}});
    b.addNode({{"name", "child"}, {"translation", {2, 0, 0}}, {"scale", {2, 2, 2}}, {"mesh", 0}});
    b.addNode({{"name", "eye"}, {"translation", {0, 0, 5}}, {"camera", 0}});
    b.doc["cameras"] =
        json::array({{{"name", "main"},
                      {"type", "perspective"},
                      {"perspective", {{"yfov", 0.7}, {"znear", 0.1}, {"aspectRatio", 1.5}}}}});
    b.setScene({0, 2});
    return b;
}

/// The expectations for twoNodeScene(), by hand: the child's world transform maps p to
/// Rz90(2p + (2,0,0)), and Rz90 maps (x, y, z) to (-y, x, z).
void expectTwoNodeScene(const LoadResult& r) {
    ASSERT_TRUE(r.ok) << r.error;
    const Scene& s = r.scene;
    ASSERT_EQ(s.meshes.size(), 1u);
    const Mesh& m = s.meshes[0];
    EXPECT_EQ(m.name, "quad");
    EXPECT_EQ(m.triangleCount(), 3u);
    ASSERT_EQ(m.positions.size(), 7u);
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 4, 5, 6}));
    EXPECT_TRUE(m.normals.empty());
    ASSERT_EQ(m.colors.size(), 7u);
    EXPECT_EQ(m.colors[0], glm::vec3(1, 0, 0));
    EXPECT_EQ(m.colors[1], glm::vec3(0, 1, 0));
    EXPECT_EQ(m.colors[2], glm::vec3(0, 0, 1));
    EXPECT_EQ(m.colors[3], glm::vec3(1, 1, 1));
    for (int i = 4; i < 7; ++i)
        EXPECT_EQ(m.colors[i], glm::vec3(0.5f, 0.25f, 1.0f));
    EXPECT_FALSE(m.closed);

    ASSERT_EQ(s.nodes.size(), 3u);
    EXPECT_EQ(s.roots, (std::vector<int>{0, 2}));
    EXPECT_EQ(s.nodes[0].name, "parent");
    EXPECT_EQ(s.nodes[0].children, (std::vector<int>{1}));
    EXPECT_EQ(s.nodes[1].mesh, 0);
    EXPECT_EQ(s.nodes[0].mesh, -1);

    std::vector<glm::mat4> world;
    s.computeWorldMatrices(world);
    ASSERT_EQ(world.size(), 3u);
    const glm::vec3 expected[7] = {{0, 2, 0}, {0, 4, 0}, {-2, 4, 0}, {-2, 2, 0},
                                   {0, 2, 2}, {0, 4, 2}, {-2, 2, 2}};
    for (int i = 0; i < 7; ++i) {
        SCOPED_TRACE(i);
        expectVec3Near(glm::vec3(world[1] * glm::vec4(m.positions[i], 1.0f)), expected[i]);
    }
    EXPECT_EQ(s.instancedTriangleCount(), 3u);
    const Bounds bounds = s.worldBounds();
    EXPECT_FALSE(bounds.empty);
    expectVec3Near(bounds.min, {-2, 2, 0});
    expectVec3Near(bounds.max, {0, 4, 2});

    ASSERT_EQ(s.cameras.size(), 1u);
    EXPECT_EQ(s.cameras[0].name, "main");
    EXPECT_NEAR(s.cameras[0].fovYDegrees, 0.7 * 180.0 / 3.14159265358979, 1e-4);
    EXPECT_EQ(s.cameras[0].node, 2);
    EXPECT_EQ(s.nodes[2].camera, 0);
    expectVec3Near(glm::vec3(world[2][3]), {0, 0, 5});
}

TEST_F(GltfLoaderTest, TwoNodeSceneEmbedded) {
    const fs::path file = dir_ / "two_nodes.gltf";
    twoNodeScene().writeEmbedded(file);
    const LoadResult r = loadScene(file);
    expectTwoNodeScene(r);
    EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
}

TEST_F(GltfLoaderTest, TwoNodeSceneExternalBin) {
    const fs::path file = dir_ / "two_nodes.gltf";
    twoNodeScene().writeExternal(file);
    expectTwoNodeScene(loadScene(file));
}

TEST_F(GltfLoaderTest, TwoNodeSceneGlb) {
    const fs::path file = dir_ / "two_nodes.glb";
    twoNodeScene().writeGlb(file);
    expectTwoNodeScene(loadScene(file));
}

TEST_F(GltfLoaderTest, ExtensionIsCaseInsensitiveAndContentDecidesContainer) {
    // A GLB saved under .GLTF still loads: the magic bytes, not the name, pick the parser.
    const fs::path file = dir_ / "two_nodes.GLTF";
    twoNodeScene().writeGlb(file);
    expectTwoNodeScene(loadScene(file));
}

TEST_F(GltfLoaderTest, NoScenesMeansEveryParentlessNode) {
    GltfBuilder b = twoNodeScene();
    b.doc.erase("scenes");
    b.doc.erase("scene");
    const fs::path file = dir_ / "no_scene.gltf";
    b.writeEmbedded(file);
    const LoadResult r = loadGltf(file);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.scene.roots, (std::vector<int>{0, 2}));
}

TEST_F(GltfLoaderTest, DefaultSceneIsChosenAndOthersReported) {
    GltfBuilder b = twoNodeScene();
    b.doc["scenes"] = json::array({{{"nodes", {0, 2}}}, {{"nodes", {2}}}});
    b.doc["scene"] = 1;
    const fs::path file = dir_ / "two_scenes.gltf";
    b.writeEmbedded(file);
    const LoadResult r = loadGltf(file);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.scene.roots, (std::vector<int>{2}));
    EXPECT_EQ(r.scene.instancedTriangleCount(), 0u);
    EXPECT_TRUE(hasWarningContaining(r, "2 scenes")) << ::testing::PrintToString(r.warnings);
}

/// A single node with `matrix` over one triangle; returns the loaded node.
LoadResult loadMatrixNode(const fs::path& file, const glm::mat4& m) {
    GltfBuilder b;
    const int p = b.addVec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    b.addMesh("tri", json::array({{{"attributes", {{"POSITION", p}}}}}));
    std::vector<float> values(glm::value_ptr(m), glm::value_ptr(m) + 16);
    b.addNode({{"matrix", values}, {"mesh", 0}});
    b.setScene({0});
    b.writeEmbedded(file);
    return loadGltf(file);
}

void expectMatrixNear(const glm::mat4& actual, const glm::mat4& expected) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            EXPECT_NEAR(actual[c][r], expected[c][r], 1e-5f) << "column " << c << " row " << r;
        }
    }
}

TEST_F(GltfLoaderTest, MatrixNodeDecomposesIntoTrs) {
    // T(1,2,3) * Ry(30 degrees) * S(1,2,3), written out by hand (column-major).
    const float c = std::cos(glm::radians(30.0f)), s = std::sin(glm::radians(30.0f));
    const glm::mat4 m(glm::vec4(c, 0, -s, 0) * 1.0f, glm::vec4(0, 1, 0, 0) * 2.0f,
                      glm::vec4(s, 0, c, 0) * 3.0f, glm::vec4(1, 2, 3, 1));
    const LoadResult r = loadMatrixNode(dir_ / "matrix.gltf", m);
    ASSERT_TRUE(r.ok) << r.error;
    const Node& node = r.scene.nodes[0];
    expectVec3Near(node.translation, {1, 2, 3});
    expectVec3Near(node.scale, {1, 2, 3});
    expectMatrixNear(node.localMatrix(), m);
    EXPECT_FALSE(hasWarningContaining(r, "shear"));
}

TEST_F(GltfLoaderTest, MirroringMatrixKeepsItsDeterminant) {
    const glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3)) *
                        glm::scale(glm::mat4(1.0f), glm::vec3(1, 1, -1));
    const LoadResult r = loadMatrixNode(dir_ / "mirror.gltf", m);
    ASSERT_TRUE(r.ok) << r.error;
    const Node& node = r.scene.nodes[0];
    EXPECT_LT(node.scale.x * node.scale.y * node.scale.z, 0.0f);
    expectMatrixNear(node.localMatrix(), m);
}

TEST_F(GltfLoaderTest, ShearedMatrixIsReported) {
    glm::mat4 m(1.0f);
    m[1][0] = 0.5f;  // y axis leans along x
    const LoadResult r = loadMatrixNode(dir_ / "shear.gltf", m);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(hasWarningContaining(r, "shear")) << ::testing::PrintToString(r.warnings);
}

TEST_F(GltfLoaderTest, StripsAndFansBecomeListsOtherModesAreCounted) {
    GltfBuilder b;
    const int p = b.addVec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});
    b.addMesh(
        "modes",
        json::array({{{"attributes", {{"POSITION", p}}}, {"mode", testing::kModeTriangleStrip}},
                     {{"attributes", {{"POSITION", p}}}, {"mode", testing::kModeTriangleFan}},
                     {{"attributes", {{"POSITION", p}}}, {"mode", testing::kModeLines}}}));
    b.addNode({{"mesh", 0}});
    b.setScene({0});
    const fs::path file = dir_ / "modes.gltf";
    b.writeEmbedded(file);
    const LoadResult r = loadGltf(file);
    ASSERT_TRUE(r.ok) << r.error;
    const Mesh& m = r.scene.meshes[0];
    // Strip 0 1 2 3 -> (0 1 2), (1 3 2); fan 0 1 2 3 -> (1 2 0), (2 3 0), offset by 4.
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2, 5, 6, 4, 6, 7, 4}));
    EXPECT_TRUE(hasWarningContaining(r, "1 primitives with mode LINES"))
        << ::testing::PrintToString(r.warnings);
}

TEST_F(GltfLoaderTest, NormalsAreRead) {
    GltfBuilder b;
    const int p = b.addVec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int n = b.addVec3({{0, 0, 1}, {0, 0.6f, 0.8f}, {1, 0, 0}});
    b.addMesh("tri", json::array({{{"attributes", {{"POSITION", p}, {"NORMAL", n}}}}}));
    b.addNode({{"mesh", 0}});
    b.setScene({0});
    const fs::path file = dir_ / "normals.glb";
    b.writeGlb(file);
    const LoadResult r = loadGltf(file);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.scene.meshes[0].normals,
              (std::vector<glm::vec3>{{0, 0, 1}, {0, 0.6f, 0.8f}, {1, 0, 0}}));
}

TEST_F(GltfLoaderTest, PrimitiveWithoutNormalsInAMeshWithNormalsGetsAreaWeightedNormals) {
    GltfBuilder b;
    const int p0 = b.addVec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int n0 = b.addVec3({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
    const int p1 = b.addVec3({{0, 0, 0}, {0, 0, 2}, {0, 3, 0}});  // in the x = 0 plane
    b.addMesh("mixed", json::array({{{"attributes", {{"POSITION", p0}, {"NORMAL", n0}}}},
                                    {{"attributes", {{"POSITION", p1}}}}}));
    b.addNode({{"mesh", 0}});
    b.setScene({0});
    const fs::path file = dir_ / "mixed.glb";
    b.writeGlb(file);
    const LoadResult r = loadGltf(file);
    ASSERT_TRUE(r.ok) << r.error;
    const Mesh& m = r.scene.meshes[0];
    ASSERT_EQ(m.normals.size(), 6u);
    // (0,0,2) x (0,3,0) = (-6,0,0): the second triangle faces -X.
    for (int i = 3; i < 6; ++i)
        expectVec3Near(m.normals[i], {-1, 0, 0});
}

TEST_F(GltfLoaderTest, UnsignedShortColoursMultiplyTheBaseColour) {
    GltfBuilder b;
    const int p = b.addVec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const std::vector<std::uint16_t> rgb = {65535, 0, 65535, 0, 65535, 65535, 65535, 65535, 0};
    const int c = b.addAccessor(b.addView(rgb.data(), rgb.size() * 2), testing::kUnsignedShort, 3,
                                "VEC3", /*normalized=*/true);
    b.doc["materials"] =
        json::array({{{"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 1.0, 0.25, 1.0}}}}}});
    b.addMesh("c",
              json::array({{{"attributes", {{"POSITION", p}, {"COLOR_0", c}}}, {"material", 0}}}));
    b.addNode({{"mesh", 0}});
    b.setScene({0});
    const fs::path file = dir_ / "u16_colors.gltf";
    b.writeEmbedded(file);
    const LoadResult r = loadGltf(file);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.scene.meshes[0].colors,
              (std::vector<glm::vec3>{{0.5f, 0, 0.25f}, {0, 1, 0.25f}, {0.5f, 1, 0}}));
}

// --- closure ------------------------------------------------------------------------------

/// One node holding `mesh` as a single indexed (u32) primitive.
fs::path writeMesh(const fs::path& file, const testing::IndexedMesh& mesh,
                   const json& extras = nullptr) {
    GltfBuilder b;
    const int p = b.addVec3(mesh.positions);
    const int i = b.addIndices(mesh.indices);
    b.addMesh("cube", json::array({{{"attributes", {{"POSITION", p}}}, {"indices", i}}}), extras);
    b.addNode({{"mesh", 0}});
    b.setScene({0});
    b.writeGlb(file);
    return file;
}

testing::IndexedMesh cubeMissingFace() {
    testing::IndexedMesh m = testing::splitCube();
    m.indices.resize(m.indices.size() - 6);
    return m;
}

testing::IndexedMesh cubeWithFlippedTriangle() {
    testing::IndexedMesh m = testing::splitCube();
    std::swap(m.indices[1], m.indices[2]);
    return m;
}

bool loadedClosed(const fs::path& file, ClosureOverride closure = ClosureOverride::kAuto) {
    LoadOptions options;
    options.closure = closure;
    const LoadResult r = loadGltf(file, options);
    EXPECT_TRUE(r.ok) << r.error;
    return r.ok && r.scene.meshes.at(0).closed;
}

TEST_F(GltfLoaderTest, SplitCubeIsClosed) {
    EXPECT_TRUE(loadedClosed(writeMesh(dir_ / "cube.glb", testing::splitCube())));
}

TEST_F(GltfLoaderTest, CubeMissingAFaceIsOpen) {
    EXPECT_FALSE(loadedClosed(writeMesh(dir_ / "open.glb", cubeMissingFace())));
}

TEST_F(GltfLoaderTest, CubeWithAFlippedTriangleIsOpen) {
    EXPECT_FALSE(loadedClosed(writeMesh(dir_ / "flipped.glb", cubeWithFlippedTriangle())));
}

TEST_F(GltfLoaderTest, ClosureOverrideWins) {
    const fs::path open = writeMesh(dir_ / "open.glb", cubeMissingFace());
    const fs::path closed = writeMesh(dir_ / "cube.glb", testing::splitCube());
    EXPECT_TRUE(loadedClosed(open, ClosureOverride::kForceClosed));
    EXPECT_FALSE(loadedClosed(closed, ClosureOverride::kForceOpen));
}

TEST_F(GltfLoaderTest, ExtrasAreHonouredUnderAutoOnly) {
    const fs::path saysOpen =
        writeMesh(dir_ / "says_open.glb", testing::splitCube(), {{"gnomon_closed", false}});
    const fs::path saysClosed =
        writeMesh(dir_ / "says_closed.glb", cubeMissingFace(), {{"gnomon_closed", true}});
    EXPECT_FALSE(loadedClosed(saysOpen));
    EXPECT_TRUE(loadedClosed(saysClosed));
    EXPECT_TRUE(loadedClosed(saysOpen, ClosureOverride::kForceClosed));
    EXPECT_FALSE(loadedClosed(saysClosed, ClosureOverride::kForceOpen));
}

TEST_F(GltfLoaderTest, NonBooleanExtrasAreReportedAndIgnored) {
    const fs::path file =
        writeMesh(dir_ / "odd_extras.glb", cubeMissingFace(), {{"gnomon_closed", "yes"}});
    const LoadResult r = loadGltf(file);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_FALSE(r.scene.meshes[0].closed);
    EXPECT_TRUE(hasWarningContaining(r, "gnomon_closed")) << ::testing::PrintToString(r.warnings);
}

// --- non-finite data ----------------------------------------------------------------------

TEST_F(GltfLoaderTest, NonFinitePositionsLoadAndAreCounted) {
    GltfBuilder b;
    const float nan = std::nanf(""), inf = INFINITY;
    const int p = b.addVec3({{0, 0, 0}, {nan, 0, 0}, {0, inf, 0}, {1, 1, 1}});
    b.addMesh(
        "bad",
        json::array({{{"attributes", {{"POSITION", p}}},
                      {"indices", b.addIndices(std::vector<std::uint8_t>{0, 1, 2, 0, 3, 2})}}}));
    b.addNode({{"mesh", 0}});
    b.setScene({0});
    const fs::path file = dir_ / "nan.glb";
    b.writeGlb(file);
    const LoadResult r = loadGltf(file);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.scene.meshes[0].triangleCount(), 2u);
    EXPECT_TRUE(hasWarningContaining(r, "2 vertices have non-finite positions"))
        << ::testing::PrintToString(r.warnings);
}

// --- broken files -------------------------------------------------------------------------

TEST_F(GltfLoaderTest, NonexistentFile) {
    const fs::path file = dir_ / "does_not_exist.gltf";
    expectFailure(loadScene(file), file, "cannot open file");
}

TEST_F(GltfLoaderTest, EmptyFile) {
    const fs::path file = dir_ / "empty.glb";
    testing::writeText(file, "");
    expectFailure(loadScene(file), file, "file is empty");
}

TEST_F(GltfLoaderTest, UnknownExtension) {
    const fs::path file = dir_ / "scene.fbx";
    testing::writeText(file, "x");
    expectFailure(loadScene(file), file, "unsupported file type");
}

TEST_F(GltfLoaderTest, GarbageJson) {
    const fs::path file = dir_ / "garbage.gltf";
    testing::writeText(file, "{ \"asset\": { \"version\": \"2.0\" }, this is not json ]");
    expectFailure(loadScene(file), file, "invalid glTF");
}

TEST_F(GltfLoaderTest, NeitherGlbNorJson) {
    const fs::path file = dir_ / "binary.gltf";
    testing::writeText(file, "\x01\x02garbage");
    expectFailure(loadScene(file), file, "not a glTF file");
}

TEST_F(GltfLoaderTest, Utf8ByteOrderMarkIsAccepted) {
    const fs::path file = dir_ / "bom.gltf";
    twoNodeScene().writeEmbedded(file);
    std::ifstream in(file, std::ios::binary);
    const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    testing::writeText(file, "\xEF\xBB\xBF" + json);
    expectTwoNodeScene(loadScene(file));
}

TEST_F(GltfLoaderTest, EveryTruncatedGlbPrefixIsRejected) {
    const std::vector<std::uint8_t> glb = twoNodeScene().glb();
    const fs::path file = dir_ / "truncated.glb";
    for (std::size_t size = 0; size < glb.size(); ++size) {
        SCOPED_TRACE(size);
        testing::writeBytes(file, glb.data(), size);
        const LoadResult r = loadScene(file);
        EXPECT_FALSE(r.ok);
        EXPECT_NE(r.error.find("truncated.glb: "), std::string::npos) << r.error;
    }
    testing::writeBytes(file, glb.data(), glb.size());
    EXPECT_TRUE(loadScene(file).ok);
}

TEST_F(GltfLoaderTest, GlbWhoseBinChunkOverrunsItsLength) {
    // Chunk length 8 bytes too large: within tinygltf 2.7's own check, outside the file.
    std::vector<std::uint8_t> glb = twoNodeScene().glb();
    const std::uint32_t jsonLength = glb[12] | glb[13] << 8 | glb[14] << 16 | glb[15] << 24;
    const std::size_t binHeader = 20 + jsonLength;
    std::uint32_t binLength = glb[binHeader] | glb[binHeader + 1] << 8 | glb[binHeader + 2] << 16 |
                              glb[binHeader + 3] << 24;
    binLength += 8;
    for (int i = 0; i < 4; ++i)
        glb[binHeader + i] = static_cast<std::uint8_t>(binLength >> (8 * i));
    const fs::path file = dir_ / "overrun.glb";
    testing::writeBytes(file, glb.data(), glb.size());
    expectFailure(loadScene(file), file, "chunk 1 declares");
}

TEST_F(GltfLoaderTest, IndexOutOfRange) {
    GltfBuilder b;
    const int p = b.addVec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});
    const int i = b.addIndices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 7});
    b.addMesh("broken", json::array({{{"attributes", {{"POSITION", p}}}, {"indices", i}}}));
    b.addNode({{"mesh", 0}});
    const fs::path file = dir_ / "index_range.glb";
    b.writeGlb(file);
    expectFailure(loadScene(file), file,
                  "mesh 'broken' primitive 0: accessor 1: index 7 (element 5) out of range "
                  "(primitive has 4 vertices)");
}

TEST_F(GltfLoaderTest, AccessorPastItsBuffer) {
    GltfBuilder b;
    const int p = b.addVec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    b.doc["accessors"][p]["count"] = 4;  // one more VEC3 than the bufferView holds
    b.addMesh("short", json::array({{{"attributes", {{"POSITION", p}}}}}));
    b.addNode({{"mesh", 0}});
    const fs::path file = dir_ / "past_end.gltf";
    b.writeEmbedded(file);
    expectFailure(loadScene(file), file,
                  "mesh 'short' primitive 0: POSITION accessor 0: 4 elements (byteOffset 0, "
                  "stride 12) extend past the end of bufferView 0 (36 bytes)");
}

TEST_F(GltfLoaderTest, BufferViewPastItsBuffer) {
    GltfBuilder b;
    const int p = b.addVec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    b.doc["bufferViews"][0]["byteOffset"] = 4;  // 36 bytes from offset 4 in a 36-byte buffer
    b.addMesh("shifted", json::array({{{"attributes", {{"POSITION", p}}}}}));
    b.addNode({{"mesh", 0}});
    const fs::path file = dir_ / "view_past_end.glb";
    b.writeGlb(file);
    expectFailure(loadScene(file), file, "extends past the end of buffer 0");
}

TEST_F(GltfLoaderTest, PositionOfWrongType) {
    GltfBuilder b;
    const std::vector<float> xy = {0, 0, 1, 0, 0, 1};
    const int p = b.addAccessor(b.addView(xy.data(), xy.size() * 4), testing::kFloat, 3, "VEC2");
    b.addMesh("flat", json::array({{{"attributes", {{"POSITION", p}}}}}));
    b.addNode({{"mesh", 0}});
    const fs::path file = dir_ / "vec2.gltf";
    b.writeEmbedded(file);
    expectFailure(loadScene(file), file, "POSITION accessor 0 has type VEC2, expected VEC3");
}

TEST_F(GltfLoaderTest, PositionOfWrongComponentType) {
    GltfBuilder b;
    const std::vector<std::uint16_t> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const int p =
        b.addAccessor(b.addView(xyz.data(), xyz.size() * 2), testing::kUnsignedShort, 3, "VEC3");
    b.addMesh("ints", json::array({{{"attributes", {{"POSITION", p}}}}}));
    b.addNode({{"mesh", 0}});
    const fs::path file = dir_ / "u16.gltf";
    b.writeEmbedded(file);
    expectFailure(loadScene(file), file, "has UNSIGNED_SHORT components, expected FLOAT");
}

TEST_F(GltfLoaderTest, ColorOfUnnormalizedBytes) {
    GltfBuilder b;
    const int p = b.addVec3({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const std::vector<std::uint8_t> rgb = {255, 0, 0, 0, 255, 0, 0, 0, 255};
    const int c =
        b.addAccessor(b.addView(rgb.data(), rgb.size()), testing::kUnsignedByte, 3, "VEC3");
    b.addMesh("c", json::array({{{"attributes", {{"POSITION", p}, {"COLOR_0", c}}}}}));
    b.addNode({{"mesh", 0}});
    const fs::path file = dir_ / "color.gltf";
    b.writeEmbedded(file);
    expectFailure(loadScene(file), file, "COLOR_0 accessor 1 has non-normalized UNSIGNED_BYTE");
}

TEST_F(GltfLoaderTest, MissingExternalBin) {
    const fs::path file = dir_ / "lonely.gltf";
    fs::remove(twoNodeScene().writeExternal(file));
    expectFailure(loadScene(file), file, "lonely.bin");
    EXPECT_NE(loadScene(file).error.find("not found"), std::string::npos);
}

TEST_F(GltfLoaderTest, NodeHierarchyCycle) {
    GltfBuilder b = twoNodeScene();
    b.doc["nodes"][1]["children"] = {0};
    const fs::path file = dir_ / "cycle.gltf";
    b.writeEmbedded(file);
    expectFailure(loadScene(file), file, "cycle");
}

TEST_F(GltfLoaderTest, NodeWithMissingMesh) {
    GltfBuilder b = twoNodeScene();
    b.doc["nodes"][1]["mesh"] = 5;
    const fs::path file = dir_ / "no_mesh.gltf";
    b.writeEmbedded(file);
    expectFailure(loadScene(file), file, "node 1: mesh 5 does not exist (file has 1 meshes)");
}

TEST_F(GltfLoaderTest, UnsupportedGeometryExtension) {
    GltfBuilder b = twoNodeScene();
    b.doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    b.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    const fs::path file = dir_ / "draco.gltf";
    b.writeEmbedded(file);
    expectFailure(loadScene(file), file, "KHR_draco_mesh_compression");
}

// --- a real scan --------------------------------------------------------------------------

TEST(GltfLoaderRealData, StanfordBunny) {
    const fs::path file = fs::path(GNOMON_TEST_DATA_DIR) / "stanford_bunny" / "bunny.glb";
    const LoadResult r = loadScene(file);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.scene.instancedTriangleCount(), 69451u);
    ASSERT_EQ(r.scene.meshes.size(), 1u);
    // 223 boundary edges (holes in the base, tests/data/stanford_bunny): not closed.
    EXPECT_FALSE(r.scene.meshes[0].closed);
    const Bounds b = r.scene.worldBounds();
    expectVec3Near(b.min, {-0.0947f, 0.0330f, -0.0619f}, 1e-4f);
    expectVec3Near(b.max, {0.0610f, 0.1873f, 0.0588f}, 1e-4f);
}

}  // namespace
}  // namespace gnomon::engine
