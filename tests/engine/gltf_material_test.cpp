// glTF materials as the engine loads them: texture coordinates, alpha masks made from a
// hand-made 2x2 texture (alpha values known texel by texel), doubleSided, and the named errors
// of broken textures; then the flattened arrays the module reads, compared corner by corner.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gltf_test_writer.h"
#include "gnomon/engine/job_system.h"
#include "gnomon/engine/scene_loader.h"
#include "gnomon/engine/world_triangles.h"
#include "test_meshes.h"

namespace gnomon::engine {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::GltfBuilder;

class GltfMaterialTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = testing::makeTestDir(
            "gltf_material", ::testing::UnitTest::GetInstance()->current_test_info()->name());
    }
    void TearDown() override { fs::remove_all(dir_); }

    LoadResult loadGlb(const GltfBuilder& b, const std::string& name = "scene.glb") {
        const fs::path path = dir_ / name;
        b.writeGlb(path);
        return loadScene(path);
    }

    fs::path dir_;
};

bool hasWarningContaining(const LoadResult& r, const std::string& text) {
    for (const std::string& w : r.warnings) {
        if (w.find(text) != std::string::npos) return true;
    }
    return false;
}

void expectFailure(const LoadResult& r, const fs::path& file,
                   const std::vector<std::string>& parts) {
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error.rfind(file.string(), 0), 0u) << "starts with the file: " << r.error;
    for (const std::string& part : parts)
        EXPECT_NE(r.error.find(part), std::string::npos) << "'" << part << "' in: " << r.error;
    EXPECT_EQ(r.error.find('\n'), std::string::npos) << "one line: " << r.error;
}

// The texture every test samples: 2 x 2 texels, row 0 at the top, each alpha distinct.
constexpr std::uint8_t kAlpha[4] = {0, 64, 200, 255};

std::vector<std::uint8_t> texturePng() {
    const std::vector<std::uint8_t> rgba = {10, 20, 30, kAlpha[0], 40,  50,  60,  kAlpha[1],
                                            70, 80, 90, kAlpha[2], 100, 110, 120, kAlpha[3]};
    return testing::encodePng(rgba, 2, 2);
}

// A quad (two triangles) in the XY plane whose corners sit at distinct uvs.
const std::vector<glm::vec2> kQuadUvs = {
    {0.25f, 0.25f}, {0.75f, 0.25f}, {0.75f, 0.75f}, {-1.5f, 3.25f}};

/// Mesh "leaf": one quad primitive with TEXCOORD_0 using `material`; one node.
void addQuad(GltfBuilder& b, int material, bool withUvs = true) {
    const int positions = b.addVec3({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    const int indices = b.addIndices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3});
    json attributes = {{"POSITION", positions}};
    if (withUvs) attributes["TEXCOORD_0"] = b.addVec2(kQuadUvs);
    json primitive = {{"attributes", attributes}, {"indices", indices}};
    if (material >= 0) primitive["material"] = material;
    b.addMesh("leaf", json::array({primitive}));
    b.addNode({{"mesh", static_cast<int>(b.doc["meshes"].size()) - 1}});
    b.setScene({0});
}

/// A MASK material sampling a 2x2 texture stored in the buffer.
int maskMaterial(GltfBuilder& b, double cutoff, double factorAlpha = 1.0) {
    const int texture = b.addTexture(b.addImageInBuffer(texturePng()));
    return b.addMaterial({{"name", "leaves"}, {"alphaMode", "MASK"}, {"alphaCutoff", cutoff}},
                         {{"baseColorTexture", {{"index", texture}}},
                          {"baseColorFactor", {0.2, 0.6, 0.1, factorAlpha}}});
}

void expectMaskAlpha(const AlphaImage& mask, const std::vector<std::uint8_t>& expected) {
    EXPECT_EQ(mask.width, 2u);
    EXPECT_EQ(mask.height, 2u);
    EXPECT_EQ(mask.alpha, expected);
}

TEST_F(GltfMaterialTest, MaskTextureAlphaArrivesTexelByTexelFromAGlb) {
    GltfBuilder b;
    addQuad(b, maskMaterial(b, 0.3));
    const LoadResult r = loadGlb(b);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.scene.alphaMasks.size(), 1u);
    const AlphaImage& mask = r.scene.alphaMasks[0];
    expectMaskAlpha(mask, {kAlpha[0], kAlpha[1], kAlpha[2], kAlpha[3]});
    EXPECT_FLOAT_EQ(mask.cutoff, 0.3f);
    EXPECT_EQ(mask.name, "leaves");
    const Mesh& mesh = r.scene.meshes.at(0);
    EXPECT_EQ(mesh.uvs, kQuadUvs);
    EXPECT_EQ(mesh.alphaMask, (std::vector<std::uint16_t>{0, 0}));
    EXPECT_FALSE(mesh.closed);
    // baseColorFactor's rgb is the mesh colour (no COLOR_0).
    ASSERT_EQ(mesh.colors.size(), 4u);
    EXPECT_FLOAT_EQ(mesh.colors[2].g, 0.6f);
}

TEST_F(GltfMaterialTest, BaseColorFactorAlphaScalesTheTexture) {
    GltfBuilder b;
    addQuad(b, maskMaterial(b, 0.5, 0.5));
    const LoadResult r = loadGlb(b);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.scene.alphaMasks.size(), 1u);
    // round(a * 0.5): 0, 32, 100, 127.5 -> 128.
    expectMaskAlpha(r.scene.alphaMasks[0], {0, 32, 100, 128});
}

TEST_F(GltfMaterialTest, ExternalImageIsReadRelativeToTheGltfFile) {
    GltfBuilder b;
    fs::create_directories(dir_ / "tex");
    const std::vector<std::uint8_t> png = texturePng();
    testing::writeBytes(dir_ / "tex" / "leaf.png", png.data(), png.size());
    const int texture = b.addTexture(b.addImageUri("tex/leaf.png"));
    addQuad(b,
            b.addMaterial({{"alphaMode", "MASK"}}, {{"baseColorTexture", {{"index", texture}}}}));
    const fs::path path = dir_ / "scene.gltf";
    b.writeExternal(path);
    const LoadResult r = loadScene(path);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.scene.alphaMasks.size(), 1u);
    expectMaskAlpha(r.scene.alphaMasks[0], {kAlpha[0], kAlpha[1], kAlpha[2], kAlpha[3]});
    EXPECT_FLOAT_EQ(r.scene.alphaMasks[0].cutoff, 0.5f);  // the glTF default
    EXPECT_EQ(r.scene.alphaMasks[0].name, "material 0");
}

TEST_F(GltfMaterialTest, DataUriImageIsDecoded) {
    GltfBuilder b;
    const int texture =
        b.addTexture(b.addImageUri("data:image/png;base64," + testing::base64(texturePng())));
    addQuad(b,
            b.addMaterial({{"alphaMode", "MASK"}}, {{"baseColorTexture", {{"index", texture}}}}));
    const fs::path path = dir_ / "scene.gltf";
    b.writeEmbedded(path);
    const LoadResult r = loadScene(path);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.scene.alphaMasks.size(), 1u);
    expectMaskAlpha(r.scene.alphaMasks[0], {kAlpha[0], kAlpha[1], kAlpha[2], kAlpha[3]});
}

TEST_F(GltfMaterialTest, BlendIsAlphaTestedAtOneHalfAndReported) {
    GltfBuilder b;
    const int texture = b.addTexture(b.addImageInBuffer(texturePng()));
    addQuad(b, b.addMaterial({{"alphaMode", "BLEND"}, {"alphaCutoff", 0.9}},
                             {{"baseColorTexture", {{"index", texture}}}}));
    const LoadResult r = loadGlb(b);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.scene.alphaMasks.size(), 1u);
    EXPECT_FLOAT_EQ(r.scene.alphaMasks[0].cutoff, 0.5f);  // alphaCutoff is for MASK only
    EXPECT_TRUE(hasWarningContaining(r, "1 materials with alphaMode BLEND"));
}

TEST_F(GltfMaterialTest, MaskWithoutTextureIsOneTexelOfTheFactorAlpha) {
    GltfBuilder b;
    addQuad(b, b.addMaterial({{"alphaMode", "MASK"}}, {{"baseColorFactor", {1, 1, 1, 0.2}}}),
            /*withUvs=*/false);
    const LoadResult r = loadGlb(b);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.scene.alphaMasks.size(), 1u);
    EXPECT_EQ(r.scene.alphaMasks[0].width, 1u);
    EXPECT_EQ(r.scene.alphaMasks[0].height, 1u);
    EXPECT_EQ(r.scene.alphaMasks[0].alpha, (std::vector<std::uint8_t>{51}));  // 0.2 * 255
    EXPECT_TRUE(r.scene.meshes[0].uvs.empty());
    EXPECT_EQ(r.scene.meshes[0].alphaMask, (std::vector<std::uint16_t>{0, 0}));
}

TEST_F(GltfMaterialTest, OpaqueMaterialKeepsAClosedCubeClosedDoubleSidedOpensIt) {
    for (const bool doubleSided : {false, true}) {
        GltfBuilder b;
        const testing::IndexedMesh cube = testing::splitCube();
        const int texture = b.addTexture(b.addImageInBuffer(texturePng()));
        const int material = b.addMaterial({{"doubleSided", doubleSided}},
                                           {{"baseColorTexture", {{"index", texture}}}});
        b.addMesh("cube", json::array({{{"attributes", {{"POSITION", b.addVec3(cube.positions)}}},
                                        {"indices", b.addIndices(cube.indices)},
                                        {"material", material}}}));
        b.addNode({{"mesh", 0}});
        b.setScene({0});
        const LoadResult r = loadGlb(b);
        ASSERT_TRUE(r.ok) << r.error;
        EXPECT_TRUE(r.scene.alphaMasks.empty());
        EXPECT_TRUE(r.scene.meshes[0].alphaMask.empty());
        EXPECT_EQ(r.scene.meshes[0].closed, !doubleSided);
        EXPECT_TRUE(hasWarningContaining(r, "1 opaque materials have a base colour texture"));
    }
}

TEST_F(GltfMaterialTest, MixedMeshGetsPerTriangleMasksAndZeroUvsWhereAPrimitiveHasNone) {
    GltfBuilder b;
    const int mask = maskMaterial(b, 0.5);
    const int opaque = b.addMaterial({{"name", "stone"}});
    const int triPositions = b.addVec3({{0, 0, 2}, {1, 0, 2}, {0, 1, 2}});
    const int quadPositions = b.addVec3({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    const int quadUvs = b.addVec2(kQuadUvs);
    const int quadIndices = b.addIndices(std::vector<std::uint8_t>{0, 1, 2, 0, 2, 3});
    b.addMesh("mixed",
              json::array({{{"attributes", {{"POSITION", triPositions}}}, {"material", opaque}},
                           {{"attributes", {{"POSITION", quadPositions}, {"TEXCOORD_0", quadUvs}}},
                            {"indices", quadIndices},
                            {"material", mask}}}));
    b.addNode({{"mesh", 0}});
    b.setScene({0});
    const LoadResult r = loadGlb(b);
    ASSERT_TRUE(r.ok) << r.error;
    const Mesh& mesh = r.scene.meshes[0];
    ASSERT_EQ(mesh.uvs.size(), 7u);
    for (int i = 0; i < 3; ++i)
        EXPECT_EQ(mesh.uvs[i], glm::vec2(0.0f));
    for (int i = 0; i < 4; ++i)
        EXPECT_EQ(mesh.uvs[3 + i], kQuadUvs[i]);
    EXPECT_EQ(mesh.alphaMask, (std::vector<std::uint16_t>{gnomon::kOpaque, 0, 0}));
}

TEST_F(GltfMaterialTest, NormalizedIntegerTexCoordsAndTheSetTheTextureNames) {
    GltfBuilder b;
    const std::vector<std::uint8_t> bytes = {0, 255, 51, 102, 255, 0, 0, 0};
    const std::vector<std::uint16_t> shorts = {0, 65535, 13107, 0, 65535, 65535, 0, 0};
    const int set0 = b.addAccessor(b.addView(bytes.data(), bytes.size()), testing::kUnsignedByte, 4,
                                   "VEC2", /*normalized=*/true);
    const int set1 = b.addAccessor(b.addView(shorts.data(), shorts.size() * 2),
                                   testing::kUnsignedShort, 4, "VEC2", /*normalized=*/true);
    const int texture = b.addTexture(b.addImageInBuffer(texturePng()));
    const int material = b.addMaterial(
        {{"alphaMode", "MASK"}}, {{"baseColorTexture", {{"index", texture}, {"texCoord", 1}}}});
    const int positions = b.addVec3({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    b.addMesh("two_sets",
              json::array({{{"attributes",
                             {{"POSITION", positions}, {"TEXCOORD_0", set0}, {"TEXCOORD_1", set1}}},
                            {"indices", b.addIndices(std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3})},
                            {"material", material}}}));
    b.addNode({{"mesh", 0}});
    b.setScene({0});
    const LoadResult r = loadGlb(b);
    ASSERT_TRUE(r.ok) << r.error;
    const std::vector<glm::vec2> expected = {{0.0f, 1.0f}, {0.2f, 0.0f}, {1.0f, 1.0f}, {0, 0}};
    ASSERT_EQ(r.scene.meshes[0].uvs.size(), 4u);
    for (int i = 0; i < 4; ++i) {
        EXPECT_FLOAT_EQ(r.scene.meshes[0].uvs[i].x, expected[i].x) << i;
        EXPECT_FLOAT_EQ(r.scene.meshes[0].uvs[i].y, expected[i].y) << i;
    }
    // An opaque mesh's own TEXCOORD_0 (ubytes /255) is kept too.
    GltfBuilder c;
    const int uv8 = c.addAccessor(c.addView(bytes.data(), bytes.size()), testing::kUnsignedByte, 4,
                                  "VEC2", /*normalized=*/true);
    const int p = c.addVec3({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    c.addMesh("plain", json::array({{{"attributes", {{"POSITION", p}, {"TEXCOORD_0", uv8}}},
                                     {"mode", testing::kModeTriangleFan}}}));
    c.addNode({{"mesh", 0}});
    c.setScene({0});
    const LoadResult plain = loadGlb(c, "plain.glb");
    ASSERT_TRUE(plain.ok) << plain.error;
    ASSERT_EQ(plain.scene.meshes[0].uvs.size(), 4u);
    EXPECT_FLOAT_EQ(plain.scene.meshes[0].uvs[2].x, 1.0f);
    EXPECT_FLOAT_EQ(plain.scene.meshes[0].uvs[1].y, 102.0f / 255.0f);
    EXPECT_TRUE(plain.scene.meshes[0].alphaMask.empty());
}

TEST_F(GltfMaterialTest, MissingExternalImageIsAnErrorNamingItsUri) {
    GltfBuilder b;
    const int texture = b.addTexture(b.addImageUri("missing_leaf.png"));
    addQuad(b,
            b.addMaterial({{"alphaMode", "MASK"}}, {{"baseColorTexture", {{"index", texture}}}}));
    const fs::path path = dir_ / "scene.gltf";
    b.writeExternal(path);
    expectFailure(loadScene(path), path,
                  {"material 0", "texture 0", "image 0", "missing_leaf.png", "cannot read"});
}

TEST_F(GltfMaterialTest, UndecodableImageIsAnError) {
    GltfBuilder b;
    const std::vector<std::uint8_t> garbage = {'n', 'o', 't', ' ', 'a', ' ', 'p', 'n', 'g', '!'};
    const int texture = b.addTexture(b.addImageInBuffer(garbage));
    addQuad(b, b.addMaterial({{"alphaMode", "MASK"}, {"name", "broken"}},
                             {{"baseColorTexture", {{"index", texture}}}}));
    const fs::path path = dir_ / "scene.glb";
    b.writeGlb(path);
    expectFailure(loadScene(path), path,
                  {"mesh 'leaf' primitive 0", "material 0 ('broken')", "image 0", "cannot decode"});
}

TEST_F(GltfMaterialTest, TextureIndexOutOfRangeIsAnError) {
    GltfBuilder b;
    b.addTexture(b.addImageInBuffer(texturePng()));
    addQuad(b, b.addMaterial({}, {{"baseColorTexture", {{"index", 3}}}}));
    const fs::path path = dir_ / "scene.glb";
    b.writeGlb(path);
    expectFailure(loadScene(path), path,
                  {"material 0", "baseColorTexture index 3 does not exist (file has 1 textures)"});
}

TEST_F(GltfMaterialTest, TextureSourceOutOfRangeIsAnError) {
    GltfBuilder b;
    const int texture = b.addTexture(5);
    addQuad(b,
            b.addMaterial({{"alphaMode", "MASK"}}, {{"baseColorTexture", {{"index", texture}}}}));
    const fs::path path = dir_ / "scene.glb";
    b.writeGlb(path);
    expectFailure(loadScene(path), path, {"texture 0: source image 5 does not exist"});
}

TEST_F(GltfMaterialTest, TexCoordOfTheWrongTypeIsAnError) {
    struct Case {
        int componentType;
        const char* type;
        bool normalized;
        std::size_t bytes;
        std::string expected;
    };
    const std::vector<Case> cases = {
        {testing::kFloat, "VEC3", false, 48, "TEXCOORD_0 accessor 2 has type VEC3, expected VEC2"},
        {testing::kUnsignedByte, "VEC2", false, 8,
         "TEXCOORD_0 accessor 2 has non-normalized UNSIGNED_BYTE components, expected FLOAT or "
         "normalized UNSIGNED_BYTE/SHORT"},
        {testing::kUnsignedInt, "VEC2", false, 32, "has non-normalized UNSIGNED_INT components"},
    };
    for (const Case& c : cases) {
        GltfBuilder b;
        const int positions = b.addVec3({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
        const int indices = b.addIndices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3});
        const std::vector<std::uint8_t> zeros(c.bytes, 0);
        const int uvs = b.addAccessor(b.addView(zeros.data(), zeros.size()), c.componentType, 4,
                                      c.type, c.normalized);
        b.addMesh("leaf",
                  json::array({{{"attributes", {{"POSITION", positions}, {"TEXCOORD_0", uvs}}},
                                {"indices", indices}}}));
        b.addNode({{"mesh", 0}});
        b.setScene({0});
        const fs::path path = dir_ / "scene.glb";
        b.writeGlb(path);
        expectFailure(loadScene(path), path, {"mesh 'leaf' primitive 0", c.expected});
    }
}

TEST_F(GltfMaterialTest, MaskTextureWithoutItsTexCoordIsAnError) {
    GltfBuilder b;
    addQuad(b, maskMaterial(b, 0.5), /*withUvs=*/false);
    const fs::path path = dir_ / "scene.glb";
    b.writeGlb(path);
    expectFailure(loadScene(path), path, {"samples TEXCOORD_0, which the primitive does not have"});
}

TEST_F(GltfMaterialTest, UnknownAlphaModeIsAnError) {
    GltfBuilder b;
    addQuad(b, b.addMaterial({{"alphaMode", "mask"}}));
    const fs::path path = dir_ / "scene.glb";
    b.writeGlb(path);
    expectFailure(loadScene(path), path,
                  {"material 0", "alphaMode 'mask' is not OPAQUE, MASK or BLEND"});
}

// ---- Flattening: what the module reads ----

/// Mesh 0: two triangles with uvs and masks {1, kOpaque}; mesh 1: opaque, no uvs. Nodes: mesh 0
/// plain, mesh 1, mesh 0 mirrored by S(-1, 1, 1) (which swaps corners 1 and 2).
Scene alphaScene() {
    Scene s;
    Mesh cut;
    cut.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    cut.indices = {0, 1, 2, 0, 2, 3};
    cut.uvs = {{0.1f, 0.2f}, {0.3f, 0.4f}, {0.5f, 0.6f}, {0.7f, 0.8f}};
    cut.alphaMask = {1, gnomon::kOpaque};
    Mesh plain;
    plain.positions = {{0, 0, 5}, {1, 0, 5}, {0, 1, 5}};
    plain.indices = {0, 1, 2};
    s.meshes = {cut, plain};
    s.nodes.resize(3);
    s.nodes[0].mesh = 0;
    s.nodes[1].mesh = 1;
    s.nodes[2].mesh = 0;
    s.nodes[2].scale = {-1, 1, 1};
    s.roots = {0, 1, 2};
    AlphaImage a;
    a.alpha = {1, 2, 3, 4, 5, 6};
    a.width = 3;
    a.height = 2;
    a.cutoff = 0.25f;
    AlphaImage b;
    b.alpha = {9};
    b.width = b.height = 1;
    b.cutoff = 0.75f;
    s.alphaMasks = {a, b};
    return s;
}

TEST(AlphaFlattening, UvsAndMaskIndicesComeThroughExactly) {
    const Scene s = alphaScene();
    std::vector<glm::mat4> world;
    s.computeWorldMatrices(world);
    JobSystem jobs(2);
    WorldTriangles flat;
    flat.flatten(s, world, jobs);
    const gnomon::TriangleInput in = flat.view();
    ASSERT_EQ(in.count, 5u);
    ASSERT_NE(in.uvs, nullptr);
    ASSERT_NE(in.alphaMask, nullptr);
    const std::vector<std::uint16_t> masks(in.alphaMask, in.alphaMask + in.count);
    EXPECT_EQ(masks, (std::vector<std::uint16_t>{1, gnomon::kOpaque, gnomon::kOpaque, 1,
                                                 gnomon::kOpaque}));
    const glm::vec2 u0(0.1f, 0.2f), u1(0.3f, 0.4f), u2(0.5f, 0.6f), u3(0.7f, 0.8f), z(0.0f);
    const std::vector<glm::vec2> expected = {
        u0, u1, u2, u0, u2, u3,  // node 0
        z,  z,  z,               // node 1: no uvs
        u0, u2, u1, u0, u3, u2,  // node 2: mirrored, corners 1 and 2 swapped
    };
    const std::vector<glm::vec2> uvs(in.uvs, in.uvs + 3 * in.count);
    EXPECT_EQ(uvs, expected);
    // The positions went through the same swap: corner 1 of triangle 3 is mesh vertex 2 mirrored.
    EXPECT_EQ(in.positions[3 * 3 + 1], glm::vec3(-1, 1, 0));
    ASSERT_EQ(in.alphaMasks.size(), 2u);
    EXPECT_EQ(in.alphaMasks[0].alpha, s.alphaMasks[0].alpha.data());
    EXPECT_EQ(in.alphaMasks[0].width, 3u);
    EXPECT_EQ(in.alphaMasks[0].height, 2u);
    EXPECT_FLOAT_EQ(in.alphaMasks[0].cutoff, 0.25f);
    EXPECT_EQ(in.alphaMasks[1].alpha[0], 9);
    EXPECT_FLOAT_EQ(in.alphaMasks[1].cutoff, 0.75f);
}

TEST(AlphaFlattening, OpaqueScenesCarryNothingExtra) {
    Scene s = alphaScene();
    s.meshes[0].alphaMask.clear();  // uvs alone do not make a scene alpha-tested
    std::vector<glm::mat4> world;
    s.computeWorldMatrices(world);
    JobSystem jobs(1);
    WorldTriangles flat;
    flat.flatten(s, world, jobs);
    const gnomon::TriangleInput in = flat.view();
    EXPECT_EQ(in.count, 5u);
    EXPECT_EQ(in.uvs, nullptr);
    EXPECT_EQ(in.alphaMask, nullptr);
    EXPECT_TRUE(in.alphaMasks.empty());
}

TEST(AlphaFlattening, BrokenIndicesAndImagesGoOutOpaque) {
    Scene s = alphaScene();
    s.meshes[0].alphaMask = {7, 0};    // 7: past Scene::alphaMasks
    s.alphaMasks[0].alpha.pop_back();  // 5 pixels for 3 x 2
    std::vector<glm::mat4> world;
    s.computeWorldMatrices(world);
    JobSystem jobs(1);
    WorldTriangles flat;
    flat.flatten(s, world, jobs);
    const gnomon::TriangleInput in = flat.view();
    ASSERT_NE(in.alphaMask, nullptr);
    for (std::size_t t = 0; t < in.count; ++t)
        EXPECT_EQ(in.alphaMask[t], gnomon::kOpaque) << t;
}

TEST_F(GltfMaterialTest, LoadedMaskReachesTheModuleView) {
    GltfBuilder b;
    addQuad(b, maskMaterial(b, 0.3));
    const LoadResult r = loadGlb(b);
    ASSERT_TRUE(r.ok) << r.error;
    std::vector<glm::mat4> world;
    r.scene.computeWorldMatrices(world);
    JobSystem jobs(1);
    WorldTriangles flat;
    flat.flatten(r.scene, world, jobs);
    const gnomon::TriangleInput in = flat.view();
    ASSERT_EQ(in.count, 2u);
    ASSERT_EQ(in.alphaMasks.size(), 1u);
    EXPECT_EQ(in.alphaMasks[0].alpha[1], kAlpha[1]);
    EXPECT_EQ(in.alphaMask[0], 0);
    EXPECT_EQ(in.alphaMask[1], 0);
    EXPECT_EQ(in.uvs[5], kQuadUvs[3]);  // triangle 1 = (0, 2, 3)
    EXPECT_EQ(in.flags[0] & gnomon::kTriangleClosed, 0);
}

}  // namespace
}  // namespace gnomon::engine
