// Broken scene files the loader tests (tests/engine) do not already cover: every truncated
// prefix of a .gltf, of its external .bin and of an .obj; missing buffers and images; indices
// and references out of range; accessors whose type does not fit their use; non-finite
// transforms; empty scenes; hostile structure (deep nesting, long chains). Each must give
// ok = false and one line naming the file and the reason, or load with counted warnings;
// never crash.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "gltf_test_writer.h"
#include "gnomon/engine/scene_loader.h"

namespace gnomon::engine {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::GltfBuilder;

class RobustLoader : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = testing::makeTestDir(
            "robust_loader", ::testing::UnitTest::GetInstance()->current_test_info()->name());
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

std::string readAll(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool mentions(const std::vector<std::string>& lines, const std::string& text) {
    for (const std::string& l : lines)
        if (l.find(text) != std::string::npos) return true;
    return false;
}

/// One clear error: not ok, one line, naming the file and the reason.
void expectError(const LoadResult& r, const fs::path& file, const std::string& reason) {
    EXPECT_FALSE(r.ok) << "loaded although broken: expected '" << reason << "'";
    EXPECT_NE(r.error.find(file.filename().string()), std::string::npos) << r.error;
    EXPECT_NE(r.error.find(reason), std::string::npos) << r.error;
    EXPECT_EQ(r.error.find('\n'), std::string::npos) << "one line: " << r.error;
    EXPECT_TRUE(r.scene.meshes.empty());
}

/// One indexed triangle pair (a quad) with normals, the smallest useful document.
GltfBuilder quad() {
    GltfBuilder b;
    const int p = b.addVec3({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    const int n = b.addVec3({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
    const int i = b.addIndices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3});
    b.addMesh("quad",
              json::array({{{"attributes", {{"POSITION", p}, {"NORMAL", n}}}, {"indices", i}}}));
    b.addNode({{"mesh", 0}});
    b.setScene({0});
    return b;
}
constexpr int kPositions = 0, kNormals = 1, kIndices = 2;

// --- truncation ---------------------------------------------------------------------------

TEST_F(RobustLoader, EveryTruncatedGltfJsonPrefixIsRejected) {
    const fs::path full = dir_ / "full.gltf";
    quad().writeEmbedded(full);
    const std::string text = readAll(full);
    ASSERT_TRUE(loadScene(full).ok);
    const fs::path file = dir_ / "cut.gltf";
    for (std::size_t size = 1; size < text.size(); ++size) {
        SCOPED_TRACE(size);
        testing::writeBytes(file, text.data(), size);
        const LoadResult r = loadScene(file);
        ASSERT_FALSE(r.ok) << "a JSON prefix of " << size << " bytes loaded";
        ASSERT_NE(r.error.find("cut.gltf: "), std::string::npos) << r.error;
        ASSERT_EQ(r.error.find('\n'), std::string::npos) << r.error;
    }
}

TEST_F(RobustLoader, EveryTruncatedExternalBinIsRejectedNamingIt) {
    const fs::path file = dir_ / "external.gltf";
    const fs::path bin = quad().writeExternal(file);
    const std::string bytes = readAll(bin);
    ASSERT_TRUE(loadScene(file).ok);
    for (std::size_t size = 0; size < bytes.size(); ++size) {
        SCOPED_TRACE(size);
        testing::writeBytes(bin, bytes.data(), size);
        const LoadResult r = loadScene(file);
        ASSERT_FALSE(r.ok);
        ASSERT_NE(r.error.find("external.gltf: "), std::string::npos) << r.error;
        ASSERT_NE(r.error.find("external.bin"), std::string::npos) << r.error;
        ASSERT_EQ(r.error.find('\n'), std::string::npos) << r.error;
    }
}

TEST_F(RobustLoader, EveryTruncatedObjPrefixLoadsLessOrFailsCleanly) {
    // A prefix of an OBJ file is often an OBJ file itself: it must then load no more faces
    // than the whole; otherwise it must fail with one line naming the file.
    const std::string text =
        "# two quads and a triangle\nmtllib none.mtl\no a\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
        "vn 0 0 1\nvt 0 0\nvt 1 1\nf 1/1/1 2/2/1 3/2/1 4/1/1\no b\nv 0 0 1\nv 1 0 1\nv 1 1 1\n"
        "usemtl missing\nf -3 -2 -1\nf 5 6 7 3\n";
    const fs::path file = dir_ / "cut.obj";
    testing::writeText(file, text);
    const LoadResult whole = loadScene(file);
    ASSERT_TRUE(whole.ok) << whole.error;
    const std::size_t full = whole.scene.instancedTriangleCount();
    EXPECT_EQ(full, 5u);
    std::size_t loaded = 0;
    for (std::size_t size = 1; size < text.size(); ++size) {
        SCOPED_TRACE(size);
        testing::writeBytes(file, text.data(), size);
        const LoadResult r = loadScene(file);
        if (r.ok) {
            ++loaded;
            ASSERT_LE(r.scene.instancedTriangleCount(), full);
        } else {
            ASSERT_NE(r.error.find("cut.obj: "), std::string::npos) << r.error;
            ASSERT_EQ(r.error.find('\n'), std::string::npos) << r.error;
        }
    }
    EXPECT_GT(loaded, 0u);
}

// --- missing buffers and images -----------------------------------------------------------

TEST_F(RobustLoader, MissingBuffers) {
    struct Case {
        const char* name;
        std::function<void(json&)> mutate;
        const char* reason;
    };
    const std::vector<Case> cases = {
        {"view_to_missing_buffer", [](json& d) { d["bufferViews"][0]["buffer"] = 3; },
         "refers to buffer 3, which does not exist"},
        {"no_buffers", [](json& d) { d.erase("buffers"); }, "buffer"},
        {"no_uri", [](json& d) { d["buffers"][0].erase("uri"); }, "buffer"},
        {"bad_base64",
         [](json& d) { d["buffers"][0]["uri"] = "data:application/octet-stream;base64,@@@@"; },
         "Failed to decode"},
        {"missing_file", [](json& d) { d["buffers"][0]["uri"] = "nowhere/none.bin"; }, "none.bin"},
        {"length_beyond_file",
         [](json& d) {
             d["buffers"][0]["byteLength"] = d["buffers"][0]["byteLength"].get<int>() + 4;
         },
         "Failed to decode"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const GltfBuilder b = quad();
        json d = b.withBuffer("data:application/octet-stream;base64," + testing::base64(b.bin));
        c.mutate(d);
        const fs::path file = dir_ / (std::string(c.name) + ".gltf");
        testing::writeText(file, d.dump());
        expectError(loadScene(file), file, c.reason);
    }
}

TEST_F(RobustLoader, MissingImagesAreNamed) {
    // An opaque material's missing texture is not needed (the engine shades vertex colours):
    // it loads, or fails, but either way the missing file is named. An alpha-tested one needs
    // its image: no geometry without it unless a warning says so.
    for (const char* mode : {"OPAQUE", "MASK"}) {
        SCOPED_TRACE(mode);
        GltfBuilder b = quad();
        const std::vector<float> uv = {0, 0, 1, 0, 1, 1, 0, 1};
        const int t =
            b.addAccessor(b.addView(uv.data(), uv.size() * 4), testing::kFloat, 4, "VEC2");
        b.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = t;
        b.doc["meshes"][0]["primitives"][0]["material"] = 0;
        b.doc["materials"] =
            json::array({{{"alphaMode", mode},
                          {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
        b.doc["textures"] = json::array({{{"source", 0}}});
        b.doc["images"] = json::array({{{"uri", "no_such_texture.png"}}});
        const fs::path file = dir_ / (std::string("image_") + mode + ".gltf");
        b.writeEmbedded(file);
        const LoadResult r = loadScene(file);
        if (r.ok) {
            EXPECT_TRUE(mentions(r.warnings, "no_such_texture.png"))
                << ::testing::PrintToString(r.warnings);
        } else {
            EXPECT_NE(r.error.find(file.filename().string()), std::string::npos) << r.error;
            EXPECT_TRUE(r.error.find("no_such_texture.png") != std::string::npos ||
                        r.error.find("image 0") != std::string::npos)
                << r.error;
            EXPECT_EQ(r.error.find('\n'), std::string::npos) << r.error;
        }
    }
}

// --- references out of range, accessors that do not fit -----------------------------------

struct Mutation {
    const char* name;
    std::function<void(GltfBuilder&)> mutate;
    const char* reason;
};

void expectEachRejected(const fs::path& dir, const std::vector<Mutation>& cases) {
    for (const Mutation& c : cases) {
        SCOPED_TRACE(c.name);
        GltfBuilder b = quad();
        c.mutate(b);
        const fs::path file = dir / (std::string(c.name) + ".glb");
        b.writeGlb(file);
        expectError(loadScene(file), file, c.reason);
    }
}

json& primitive(GltfBuilder& b) {
    return b.doc["meshes"][0]["primitives"][0];
}

TEST_F(RobustLoader, ReferencesOutOfRange) {
    expectEachRejected(
        dir_,
        {
            {"indices_accessor", [](GltfBuilder& b) { primitive(b)["indices"] = 99; },
             "indices accessor out of bounds"},
            {"position_accessor",
             [](GltfBuilder& b) { primitive(b)["attributes"]["POSITION"] = 99; }, "accessor 99"},
            {"normal_accessor_negative",
             [](GltfBuilder& b) { primitive(b)["attributes"]["NORMAL"] = -2; }, "NORMAL"},
            {"accessor_view",
             [](GltfBuilder& b) { b.doc["accessors"][kPositions]["bufferView"] = 42; },
             "bufferView 42"},
            {"material", [](GltfBuilder& b) { primitive(b)["material"] = 7; }, "material 7"},
            {"scene_node",
             [](GltfBuilder& b) {
                 b.doc["scenes"][0]["nodes"] = {0, 5};
             },
             "node 5"},
            {"node_camera", [](GltfBuilder& b) { b.doc["nodes"][0]["camera"] = 3; }, "camera 3"},
            {"node_child", [](GltfBuilder& b) { b.doc["nodes"][0]["children"] = {9}; }, "child 9"},
            {"index_u32_max",
             [](GltfBuilder& b) {
                 const int i = b.addIndices(std::vector<std::uint32_t>{0, 1, 0xffffffffu});
                 primitive(b)["indices"] = i;
             },
             "index 4294967295"},
            {"index_u8",
             [](GltfBuilder& b) {
                 primitive(b)["indices"] = b.addIndices(std::vector<std::uint8_t>{0, 1, 4});
             },
             "index 4 (element 2) out of range"},
        });
}

TEST_F(RobustLoader, AccessorsThatDoNotFitTheirUse) {
    expectEachRejected(
        dir_,
        {
            // 6 VEC3 of u16 no longer fit the 12-byte view: caught before the type.
            {"indices_vec3", [](GltfBuilder& b) { b.doc["accessors"][kIndices]["type"] = "VEC3"; },
             "accessor 2: 6 elements"},
            {"indices_vec2_fitting",
             [](GltfBuilder& b) {
                 b.doc["accessors"][kIndices]["type"] = "VEC2";
                 b.doc["accessors"][kIndices]["count"] = 3;
             },
             "expected SCALAR"},
            {"indices_float",
             [](GltfBuilder& b) {
                 const std::vector<float> f = {0, 1, 2};
                 primitive(b)["indices"] =
                     b.addAccessor(b.addView(f.data(), 12), testing::kFloat, 3, "SCALAR");
             },
             "expected an unsigned integer type"},
            {"indices_not_triples",
             [](GltfBuilder& b) {
                 primitive(b)["indices"] = b.addIndices(std::vector<std::uint16_t>{0, 1, 2, 3});
             },
             "not a multiple of 3"},
            {"normal_vec2", [](GltfBuilder& b) { b.doc["accessors"][kNormals]["type"] = "VEC2"; },
             "NORMAL accessor 1 has type VEC2, expected VEC3"},
            {"normal_count", [](GltfBuilder& b) { b.doc["accessors"][kNormals]["count"] = 3; },
             "NORMAL accessor 1 has 3 elements, POSITION has 4"},
            {"position_scalar",
             [](GltfBuilder& b) { b.doc["accessors"][kPositions]["type"] = "SCALAR"; },
             "POSITION accessor 0 has type SCALAR"},
            {"color_mat4",
             [](GltfBuilder& b) {
                 std::vector<float> m(16 * 4, 0.5f);
                 primitive(b)["attributes"]["COLOR_0"] =
                     b.addAccessor(b.addView(m.data(), m.size() * 4), testing::kFloat, 4, "MAT4");
             },
             "COLOR_0 accessor 3 has type MAT4"},
            {"stride_too_small",
             [](GltfBuilder& b) { b.doc["bufferViews"][kPositions]["byteStride"] = 8; },
             "byteStride 8 is smaller"},
            {"count_overflows",
             [](GltfBuilder& b) {
                 b.doc["accessors"][kPositions]["count"] = 4611686018427387904ull;  // 2^62
             },
             "extend past the end"},
            {"offset_overflows",
             [](GltfBuilder& b) {
                 b.doc["accessors"][kPositions]["byteOffset"] = 18446744073709551612ull;
             },
             "accessor 0"},
        });
}

// --- non-finite transforms, empty scenes, hostile structure -------------------------------

TEST_F(RobustLoader, NonFiniteTransformsAreRejected) {
    // nlohmann writes NaN and infinity as null, which tinygltf reads as 0: write them raw.
    for (const char* field : {"translation", "scale", "rotation", "matrix"}) {
        SCOPED_TRACE(field);
        GltfBuilder b = quad();
        const std::size_t n =
            std::string(field) == "matrix" ? 16 : (std::string(field) == "rotation" ? 4 : 3);
        std::vector<double> values(n, 0.5);
        b.doc["nodes"][0][field] = values;
        std::string text =
            b.withBuffer("data:application/octet-stream;base64," + testing::base64(b.bin)).dump();
        // The first 0.5 of this field becomes 1e999, which parses as infinity.
        const std::size_t at = text.find("0.5", text.find(std::string("\"") + field + "\""));
        ASSERT_NE(at, std::string::npos);
        text.replace(at, 3, "1e999");
        const fs::path file = dir_ / (std::string("inf_") + field + ".gltf");
        testing::writeText(file, text);
        const LoadResult r = loadScene(file);
        // tinygltf may itself refuse the number; either way one line naming the file.
        EXPECT_FALSE(r.ok);
        EXPECT_NE(r.error.find(file.filename().string()), std::string::npos) << r.error;
        EXPECT_EQ(r.error.find('\n'), std::string::npos) << r.error;
    }
}

TEST_F(RobustLoader, EmptyScenesLoadWithNothingToRender) {
    // Valid glTF with nothing in it: loads, zero triangles (gnomon-render then says so).
    GltfBuilder none;
    const fs::path a = dir_ / "no_meshes.gltf";
    testing::writeText(a, none.doc.dump());  // no buffers either
    LoadResult r = loadScene(a);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.scene.instancedTriangleCount(), 0u);

    GltfBuilder b = quad();
    b.doc["scenes"][0]["nodes"] = json::array();  // the default scene has no nodes
    const fs::path c = dir_ / "empty_scene.glb";
    b.writeGlb(c);
    r = loadScene(c);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.scene.instancedTriangleCount(), 0u);

    // Comments and blank lines only: no faces, an error (tests/engine covers vertices only).
    const fs::path o = dir_ / "comments.obj";
    testing::writeText(o, "# nothing\n\n   \n# here\n");
    expectError(loadScene(o), o, "no faces");
    // A directory named like a scene.
    const fs::path d = dir_ / "folder.glb";
    fs::create_directories(d);
    expectError(loadScene(d), d, "is a directory");
}

TEST_F(RobustLoader, DeeplyNestedExtrasDoNotOverflowTheStack) {
    GltfBuilder b = quad();
    std::string text =
        b.withBuffer("data:application/octet-stream;base64," + testing::base64(b.bin)).dump();
    // 100,000 nested arrays inside the asset's extras: recursive JSON handling would overflow.
    const std::size_t depth = 100000;
    const std::string nested = std::string(depth, '[') + std::string(depth, ']');
    const std::size_t asset = text.find("\"asset\":{");
    ASSERT_NE(asset, std::string::npos);
    text.insert(asset + 9, "\"extras\":" + nested + ",");
    const fs::path file = dir_ / "nested.gltf";
    testing::writeText(file, text);
    expectError(loadScene(file), file, "JSON nested deeper than 512 levels");
    // Brackets inside strings are text, not nesting.
    text = b.withBuffer("data:application/octet-stream;base64," + testing::base64(b.bin)).dump();
    text.insert(text.find("\"asset\":{") + 9, "\"extras\":\"" + std::string(2000, '[') + "\",");
    testing::writeText(file, text);
    const LoadResult r = loadScene(file);
    EXPECT_TRUE(r.ok) << r.error;
}

TEST_F(RobustLoader, LongNodeChainLoadsAndPoses) {
    // 20,000 nodes each the child of the previous, the mesh at the end: no recursion limit.
    GltfBuilder b = quad();
    const int count = 20000;
    b.doc["nodes"] = json::array();
    for (int n = 0; n < count; ++n) {
        json node = {{"translation", {0.001, 0.0, 0.0}}};
        if (n + 1 < count) node["children"] = {n + 1};
        if (n + 1 == count) node["mesh"] = 0;
        b.doc["nodes"].push_back(node);
    }
    b.setScene({0});
    const fs::path file = dir_ / "chain.glb";
    b.writeGlb(file);
    const LoadResult r = loadScene(file);
    ASSERT_TRUE(r.ok) << r.error;
    std::vector<glm::mat4> world;
    r.scene.computeWorldMatrices(world);
    ASSERT_EQ(world.size(), std::size_t(count));
    EXPECT_NEAR(world.back()[3][0], 0.001 * count, 1e-3);
    const Bounds bounds = r.scene.worldBounds();
    EXPECT_NEAR(bounds.min.x, 20.0f, 1e-2f);
}

TEST_F(RobustLoader, HostileObjLines) {
    std::string polygon, face = "f";
    for (int i = 0; i < 5000; ++i) {
        const double a = 2.0 * 3.14159265358979 * i / 5000;
        char line[64];
        std::snprintf(line, sizeof line, "v %.6f %.6f 0\n", std::cos(a), std::sin(a));
        polygon += line;
        face += ' ';
        face += std::to_string(i + 1);
    }
    polygon += face + "\n";
    const char binary[] =
        "\x7f"
        "ELF\x02\x01\x01\0\0\0\xff\xfe\n\x01v\x02\n";
    // Each loads (with what it could read) or fails with one line naming the file.
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"nan_vertices", "v nan nan nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"},
        {"huge_index", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n"},
        {"two_corner_face", "v 0 0 0\nv 1 0 0\nf 1 2\n"},
        {"binary", std::string(binary, sizeof binary - 1)},
        {"missing_mtl", "mtllib nowhere.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"},
        {"long_line", "v 0 0 0\nv 1 0 0\nv 0 1 0\n# " + std::string(1 << 20, 'x') + "\nf 1 2 3\n"},
        {"big_polygon", polygon},
    };
    for (const auto& [name, text] : cases) {
        SCOPED_TRACE(name);
        const fs::path file = dir_ / (name + ".obj");
        testing::writeText(file, text);
        const LoadResult r = loadScene(file);
        if (!r.ok) {
            EXPECT_NE(r.error.find(file.filename().string()), std::string::npos) << r.error;
            EXPECT_EQ(r.error.find('\n'), std::string::npos) << r.error;
        } else if (name == "big_polygon") {
            EXPECT_EQ(r.scene.instancedTriangleCount(), 4998u);
        }
    }
}

}  // namespace
}  // namespace gnomon::engine
