// Linear-blend skinning: a two-joint bar bent by hand-computed amounts (weights 1, 0.5/0.5, 0),
// normals by the inverse transpose, the skinned node's own transform ignored, WorldTriangles
// emitting the deformed triangles, a brute-force double-precision reference on a large random
// mesh (bitwise identical for any worker count), no allocation in steady state, and loading
// skins from glTF files written at test time, broken ones included.

#include "gnomon/engine/skin.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "count_allocations.h"
#include "gltf_test_writer.h"
#include "gnomon/engine/animation.h"
#include "gnomon/engine/job_system.h"
#include "gnomon/engine/scene_loader.h"
#include "gnomon/engine/world_triangles.h"

namespace gnomon::engine {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::GltfBuilder;

void expectVec3Near(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-5f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance) << "x";
    EXPECT_NEAR(actual.y, expected.y, tolerance) << "y";
    EXPECT_NEAR(actual.z, expected.z, tolerance) << "z";
}

glm::quat aboutZ(float degrees) {
    const float half = glm::radians(degrees) / 2.0f;
    return glm::quat(std::cos(half), 0.0f, 0.0f, std::sin(half));
}

/// The bar: x from 0 to 2, y = +-0.5, in the z = 0 plane; vertex 2k is (k, 0.5), 2k + 1 is
/// (k, -0.5). Side normals +-Y. Joint 0 ("root", at the origin) holds x = 0 fully, joint 1
/// ("elbow", at x = 1) holds x = 2 fully, and x = 1 is shared 0.5 / 0.5.
Mesh bar() {
    Mesh m;
    for (int k = 0; k < 3; ++k) {
        m.positions.push_back({float(k), 0.5f, 0.0f});
        m.positions.push_back({float(k), -0.5f, 0.0f});
        m.normals.push_back({0, 1, 0});
        m.normals.push_back({0, -1, 0});
    }
    m.indices = {1, 3, 2, 1, 2, 0, 3, 5, 4, 3, 4, 2};
    const glm::vec4 weights[3] = {{1, 0, 0, 0}, {0.5f, 0.5f, 0, 0}, {0, 1, 0, 0}};
    for (int k = 0; k < 3; ++k) {
        for (int side = 0; side < 2; ++side) {
            m.joints.push_back({0, 1, 0, 0});
            m.weights.push_back(weights[k]);
        }
    }
    return m;
}

/// Node 0 root (joint 0) -> node 1 elbow (joint 1, at x = 1, turned `elbowDegrees` about +Z);
/// node 2 carries the skinned bar, translated by 100 (which skinning must ignore); node 3 the
/// same mesh without a skin, at z = 7. Bind pose: the elbow unturned, so the inverse bind
/// matrices are I and T(-1, 0, 0).
Scene barScene(float elbowDegrees) {
    Scene s;
    s.meshes.push_back(bar());
    s.nodes.resize(4);
    s.nodes[0].name = "root";
    s.nodes[0].children = {1};
    s.nodes[1].name = "elbow";
    s.nodes[1].translation = {1, 0, 0};
    s.nodes[1].rotation = aboutZ(elbowDegrees);
    s.nodes[2].mesh = 0;
    s.nodes[2].skin = 0;
    s.nodes[2].translation = {100, 0, 0};
    s.nodes[3].mesh = 0;
    s.nodes[3].translation = {0, 0, 7};
    s.roots = {0, 2, 3};
    Skin skin;
    skin.name = "rig";
    skin.joints = {0, 1};
    skin.inverseBindMatrices = {glm::mat4(1.0f),
                                glm::translate(glm::mat4(1.0f), glm::vec3(-1, 0, 0))};
    s.skins.push_back(skin);
    return s;
}

/// By hand, with the elbow turned 90 degrees: J1 = T(1) Rz90 T(-1) takes (x, y) to
/// (1 - y, x - 1). Weight 1 on J0: p. Weights 0.5 / 0.5 at x = 1: (1 - y/2, y/2). Weight 1 on
/// J1 at x = 2: (1 - y, 1).
const std::vector<glm::vec3> kBentBar = {
    {0, 0.5f, 0}, {0, -0.5f, 0}, {0.75f, 0.25f, 0}, {1.25f, -0.25f, 0}, {0.5f, 1, 0}, {1.5f, 1, 0},
};

std::vector<glm::vec3> skinnedPositions(const Scene& s, int node, JobSystem& jobs) {
    std::vector<glm::mat4> world;
    s.computeWorldMatrices(world);
    SkinnedMeshes skinned;
    skinned.update(s, world, jobs);
    const glm::vec3* p = skinned.positions(node);
    if (p == nullptr) return {};
    return {p, p + s.meshes[s.nodes[node].mesh].positions.size()};
}

TEST(Skinning, RestPoseReproducesTheMesh) {
    JobSystem jobs(2);
    const Scene s = barScene(0.0f);
    const std::vector<glm::vec3> p = skinnedPositions(s, 2, jobs);
    ASSERT_EQ(p.size(), 6u);
    for (std::size_t i = 0; i < p.size(); ++i)
        expectVec3Near(p[i], s.meshes[0].positions[i]);
}

TEST(Skinning, BendsATwoJointBarAsComputedByHand) {
    JobSystem jobs(2);
    const Scene s = barScene(90.0f);
    EXPECT_TRUE(isSkinnedInstance(s, 2));
    EXPECT_FALSE(isSkinnedInstance(s, 3));
    const std::vector<glm::vec3> p = skinnedPositions(s, 2, jobs);
    ASSERT_EQ(p.size(), kBentBar.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        SCOPED_TRACE("vertex " + std::to_string(i));
        expectVec3Near(p[i], kBentBar[i]);  // no +100 in x: the node's transform is ignored
    }
}

TEST(Skinning, TransformsNormalsByTheBlendedInverseTranspose) {
    JobSystem jobs(1);
    const Scene s = barScene(90.0f);
    std::vector<glm::mat4> world;
    s.computeWorldMatrices(world);
    SkinnedMeshes skinned;
    skinned.update(s, world, jobs);
    const glm::vec3* n = skinned.normals(2);
    ASSERT_NE(n, nullptr);
    expectVec3Near(n[0], {0, 1, 0});  // joint 0 only
    // 0.5 (I + Rz90) is Rz45 scaled by sqrt(1/2) in x, y: +Y turns 45 degrees.
    const float h = std::sqrt(0.5f);
    expectVec3Near(n[2], {-h, h, 0});
    expectVec3Near(n[3], {h, -h, 0});
    expectVec3Near(n[4], {-1, 0, 0});  // joint 1 only: +Y turned 90 degrees
    expectVec3Near(n[5], {1, 0, 0});
}

TEST(Skinning, NormalsUnderNonUniformScaleUseTheInverseTranspose) {
    // The elbow unturned but stretched 3x along Y: J1's upper 3x3 is S = diag(1, 3, 1).
    JobSystem jobs(1);
    Scene s = barScene(0.0f);
    s.nodes[1].scale = {1, 3, 1};
    const glm::vec3 diagonal = glm::normalize(glm::vec3(1, 1, 0));
    s.meshes[0].normals[2] = diagonal;  // weights 0.5 / 0.5
    s.meshes[0].normals[4] = diagonal;  // weight 1 on joint 1
    std::vector<glm::mat4> world;
    s.computeWorldMatrices(world);
    SkinnedMeshes skinned;
    skinned.update(s, world, jobs);
    const glm::vec3* n = skinned.normals(2);
    ASSERT_NE(n, nullptr);
    // S^-T (1, 1, 0) = (1, 1/3, 0) -> (3, 1, 0) / sqrt 10 (S itself would give (1, 3, 0)).
    expectVec3Near(n[4], glm::vec3(3, 1, 0) / std::sqrt(10.0f));
    // 0.5 (I + S) = diag(1, 2, 1): (1, 1/2, 0) -> (2, 1, 0) / sqrt 5.
    expectVec3Near(n[2], glm::vec3(2, 1, 0) / std::sqrt(5.0f));
    // Positions stretch: vertex 4 (2, 0.5) -> T(1) S (1, 0.5) = (2, 1.5).
    expectVec3Near(skinned.positions(2)[4], {2, 1.5f, 0});
}

TEST(Skinning, UnweightedVerticesAndUnknownJointsFollowTheNode) {
    JobSystem jobs(1);
    Scene s = barScene(90.0f);
    s.meshes[0].weights[0] = glm::vec4(0.0f);  // no influence at all
    s.meshes[0].joints[1] = {7, 1, 0, 0};      // joint 7 does not exist: weight 1 ignored...
    s.meshes[0].weights[1] = {1, 0, 0, 0};     // ...so nothing is left but the node
    const std::vector<glm::vec3> p = skinnedPositions(s, 2, jobs);
    ASSERT_EQ(p.size(), 6u);
    expectVec3Near(p[0], glm::vec3(100, 0.5f, 0));
    expectVec3Near(p[1], glm::vec3(100, -0.5f, 0));
    expectVec3Near(p[4], kBentBar[4]);
}

TEST(Skinning, WorldTrianglesCarryTheDeformedBarAndTheRigidCopy) {
    JobSystem jobs(2);
    const Scene s = barScene(90.0f);
    std::vector<glm::mat4> world;
    s.computeWorldMatrices(world);
    WorldTriangles triangles;
    triangles.flatten(s, world, jobs);
    ASSERT_EQ(triangles.count(), 8u);  // 4 skinned (node 2), then 4 rigid (node 3)
    const gnomon::TriangleInput view = triangles.view();
    const std::vector<std::uint32_t>& indices = s.meshes[0].indices;
    for (std::size_t t = 0; t < 4; ++t) {
        for (int k = 0; k < 3; ++k) {
            SCOPED_TRACE("triangle " + std::to_string(t) + " corner " + std::to_string(k));
            expectVec3Near(view.positions[3 * t + k], kBentBar[indices[3 * t + k]]);
            expectVec3Near(view.positions[3 * (t + 4) + k],
                           s.meshes[0].positions[indices[3 * t + k]] + glm::vec3(0, 0, 7));
        }
    }
    ASSERT_NE(view.normals, nullptr);
    const float h = std::sqrt(0.5f);
    // Triangle 0 is (1, 3, 2): vertex 3 is the lower middle one.
    expectVec3Near(view.normals[1], {h, -h, 0});
    expectVec3Near(view.normals[3 * 4 + 1], {0, -1, 0});  // the rigid copy's
}

TEST(Skinning, SceneBoundsFollowTheDeformedMesh) {
    // The bent bar spans x 0..1.5, y -0.5..1 at z = 0 (not x 100..102 as its node would put
    // it); the rigid copy x 0..2, y -0.5..0.5 at z = 7.
    const Bounds b = barScene(90.0f).worldBounds();
    ASSERT_FALSE(b.empty);
    expectVec3Near(b.min, {0, -0.5f, 0});
    expectVec3Near(b.max, {2, 1, 7});
}

/// A chain of `joints` joints along +X, each turned by its own angle, and a random mesh whose
/// vertices each have four random influences with random weights summing to 1.
Scene randomSkinnedScene(std::size_t vertices, int joints, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> coord(-2.0f, 2.0f), unit(0.0f, 1.0f);
    std::uniform_int_distribution<int> pick(0, joints - 1);
    Scene s;
    s.nodes.resize(static_cast<std::size_t>(joints) + 1);
    Skin skin;
    for (int j = 0; j < joints; ++j) {
        Node& n = s.nodes[j];
        n.translation = {0.5f, 0.1f * j, 0.0f};
        n.rotation = glm::normalize(glm::quat(1.0f, 0.1f * j, -0.2f, 0.05f * j));
        n.scale = glm::vec3(1.0f + 0.05f * j);
        if (j + 1 < joints) n.children = {j + 1};
        skin.joints.push_back(j);
        skin.inverseBindMatrices.push_back(
            glm::translate(glm::mat4(1.0f), glm::vec3(-0.5f * j, 0.0f, 0.3f)));
    }
    s.skins.push_back(skin);
    Mesh m;
    for (std::size_t v = 0; v < vertices; ++v) {
        m.positions.push_back({coord(rng), coord(rng), coord(rng)});
        m.normals.push_back(
            glm::normalize(glm::vec3(coord(rng), coord(rng), coord(rng)) + glm::vec3(0.01f)));
        glm::vec4 w(unit(rng), unit(rng), unit(rng), unit(rng));
        w /= w.x + w.y + w.z + w.w;
        m.weights.push_back(w);
        m.joints.push_back({pick(rng), pick(rng), pick(rng), pick(rng)});
    }
    for (std::uint32_t v = 0; v + 2 < vertices; v += 3)
        m.indices.insert(m.indices.end(), {v, v + 1, v + 2});
    s.meshes.push_back(m);
    s.nodes[joints].mesh = 0;
    s.nodes[joints].skin = 0;
    s.roots = {0, joints};
    return s;
}

TEST(Skinning, MatchesABruteForceReferenceForAnyWorkerCount) {
    const int joints = 6;
    const Scene s = randomSkinnedScene(20000, joints, 7);
    std::vector<glm::mat4> world;
    s.computeWorldMatrices(world);
    // Reference: sum_i w_i (J_i p) in double, J_i = world(joint) * inverseBind.
    const Mesh& m = s.meshes[0];
    std::vector<glm::dvec3> expected(m.positions.size(), glm::dvec3(0.0));
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
        for (int i = 0; i < 4; ++i) {
            const int j = m.joints[v][i];
            const glm::dmat4 joint = glm::dmat4(world[s.skins[0].joints[j]]) *
                                     glm::dmat4(s.skins[0].inverseBindMatrices[j]);
            expected[v] +=
                double(m.weights[v][i]) * glm::dvec3(joint * glm::dvec4(m.positions[v], 1.0));
        }
    }
    std::vector<glm::vec3> first;
    for (std::uint32_t threads : {1u, 3u, 8u}) {
        JobSystem jobs(threads);
        const std::vector<glm::vec3> p = skinnedPositions(s, joints, jobs);
        ASSERT_EQ(p.size(), m.positions.size());
        if (threads == 1) {
            for (std::size_t v = 0; v < p.size(); ++v) {
                ASSERT_NEAR(p[v].x, expected[v].x, 1e-4) << v;
                ASSERT_NEAR(p[v].y, expected[v].y, 1e-4) << v;
                ASSERT_NEAR(p[v].z, expected[v].z, 1e-4) << v;
            }
            first = p;
        } else {
            EXPECT_EQ(std::memcmp(p.data(), first.data(), p.size() * sizeof(glm::vec3)), 0)
                << threads << " threads";
        }
    }
}

TEST(Skinning, SteadyStateFramesAllocateNothing) {
    if (!gnomon::testing::kCountsAllocations) GTEST_SKIP() << "sanitizer build";
    Scene s = randomSkinnedScene(5000, 4, 3);
    Animation wave;  // turns joint 1 back and forth
    AnimationSampler sampler;
    sampler.times = {0.0f, 1.0f, 2.0f};
    sampler.values = {{0, 0, 0, 1}, {0, 0, 0.7071f, 0.7071f}, {0, 0, 0, 1}};
    wave.samplers.push_back(sampler);
    wave.channels.push_back({0, 1, AnimatedProperty::kRotation});
    s.animations.push_back(wave);
    JobSystem jobs(3);
    std::vector<glm::mat4> world;
    NodeTraversalScratch scratch;
    SkinnedMeshes skinned;
    WorldTriangles explicitSkin, ownSkin;
    const auto frame = [&](double t) {
        applyAnimations(s, t);
        s.computeWorldMatrices(world, scratch);
        skinned.update(s, world, jobs);
        explicitSkin.flatten(s, world, skinned, jobs);
        ownSkin.flatten(s, world, jobs);
    };
    for (int f = 0; f < 3; ++f)
        frame(0.1 * f);
    gnomon::testing::AllocationCount::begin();
    for (int f = 3; f < 10; ++f)
        frame(0.1 * f);
    EXPECT_EQ(gnomon::testing::AllocationCount::end(), 0u);
    EXPECT_EQ(skinned.vertexCount(), 5000u);
}

// ---- loading ----

class GltfSkinLoad : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = testing::makeTestDir(
            "gltf_skin", ::testing::UnitTest::GetInstance()->current_test_info()->name());
    }
    void TearDown() override { fs::remove_all(dir_); }

    LoadResult load(const GltfBuilder& b) {
        path_ = dir_ / "skin.glb";
        b.writeGlb(path_);
        return loadGltf(path_);
    }

    void expectFailure(const LoadResult& r, const std::string& reason) {
        EXPECT_FALSE(r.ok);
        EXPECT_NE(r.error.find(path_.filename().string()), std::string::npos) << r.error;
        EXPECT_NE(r.error.find(reason), std::string::npos) << r.error;
        EXPECT_EQ(r.error.find('\n'), std::string::npos) << r.error;
    }

    fs::path dir_, path_;
};

bool hasWarning(const LoadResult& r, const std::string& text) {
    for (const std::string& w : r.warnings) {
        if (w.find(text) != std::string::npos) return true;
    }
    return false;
}

/// What the bar file is built from; tests change one part to break it.
struct BarFile {
    std::vector<std::uint8_t> joints;  ///< 4 per vertex
    std::vector<float> weights;        ///< 4 per vertex
    int jointType = testing::kUnsignedByte;
    int weightType = testing::kFloat;
    bool normalizedWeights = false;
    std::vector<std::uint8_t> weightBytes;  ///< used instead of `weights` for integer weights
    int inverseBindCount = 2;               ///< matrices stored; 0: no inverseBindMatrices
    std::vector<int> skinJoints = {0, 1};
};

BarFile barFile() {
    BarFile f;
    const Mesh m = bar();
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
        for (int c = 0; c < 4; ++c) {
            f.joints.push_back(static_cast<std::uint8_t>(m.joints[v][c]));
            f.weights.push_back(m.weights[v][c]);
        }
    }
    return f;
}

/// The bar scene as a glTF file: node 0 root (children 1), node 1 elbow at x = 1 turned 90
/// degrees about Z, node 2 the skinned bar mesh (translation 100, ignored); skin 0 "rig".
GltfBuilder barGltf(const BarFile& f) {
    GltfBuilder b;
    const Mesh m = bar();
    const int positions = b.addVec3(m.positions);
    const int normals = b.addVec3(m.normals);
    const int indices = b.addIndices(m.indices);
    const std::size_t jointSize = f.jointType == testing::kUnsignedShort ? 2 : 1;
    std::vector<std::uint8_t> jointBytes;
    for (std::uint8_t j : f.joints) {
        jointBytes.push_back(j);
        if (jointSize == 2) jointBytes.push_back(0);
    }
    const int joints = b.addAccessor(b.addView(jointBytes.data(), jointBytes.size()), f.jointType,
                                     f.joints.size() / 4, "VEC4");
    const int weights =
        f.weightType == testing::kFloat
            ? b.addAccessor(b.addView(f.weights.data(), f.weights.size() * sizeof(float)),
                            testing::kFloat, f.weights.size() / 4, "VEC4")
            : b.addAccessor(b.addView(f.weightBytes.data(), f.weightBytes.size()), f.weightType,
                            f.weightBytes.size() / 4, "VEC4", f.normalizedWeights);
    b.addMesh("bar", json::array({{{"attributes",
                                    {{"POSITION", positions},
                                     {"NORMAL", normals},
                                     {"JOINTS_0", joints},
                                     {"WEIGHTS_0", weights}}},
                                   {"indices", indices}}}));
    const float h = std::sqrt(0.5f);
    b.addNode({{"name", "root"}, {"children", json::array({1})}});
    b.addNode({{"name", "elbow"}, {"translation", {1, 0, 0}}, {"rotation", {0, 0, h, h}}});
    b.addNode({{"name", "bar"}, {"mesh", 0}, {"skin", 0}, {"translation", {100, 0, 0}}});
    b.setScene({0, 2});
    json skin = {{"name", "rig"}, {"joints", f.skinJoints}};
    if (f.inverseBindCount > 0) {
        std::vector<float> matrices;
        for (int i = 0; i < f.inverseBindCount; ++i) {
            const glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(-float(i), 0, 0));
            matrices.insert(matrices.end(), glm::value_ptr(m), glm::value_ptr(m) + 16);
        }
        skin["inverseBindMatrices"] =
            b.addAccessor(b.addView(matrices.data(), matrices.size() * sizeof(float)),
                          testing::kFloat, static_cast<std::size_t>(f.inverseBindCount), "MAT4");
    }
    b.doc["skins"] = json::array({skin});
    return b;
}

std::vector<glm::vec3> flattened(const Scene& s) {
    JobSystem jobs(2);
    std::vector<glm::mat4> world;
    s.computeWorldMatrices(world);
    WorldTriangles triangles;
    triangles.flatten(s, world, jobs);
    const gnomon::TriangleInput view = triangles.view();
    return {view.positions, view.positions + 3 * view.count};
}

TEST_F(GltfSkinLoad, LoadsTheBarAndBendsItAsComputedByHand) {
    const LoadResult r = load(barGltf(barFile()));
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
    ASSERT_EQ(r.scene.skins.size(), 1u);
    EXPECT_EQ(r.scene.skins[0].name, "rig");
    EXPECT_EQ(r.scene.skins[0].joints, (std::vector<int>{0, 1}));
    ASSERT_EQ(r.scene.skins[0].inverseBindMatrices.size(), 2u);
    EXPECT_EQ(r.scene.skins[0].inverseBindMatrices[1][3], glm::vec4(-1, 0, 0, 1));
    EXPECT_EQ(r.scene.nodes[2].skin, 0);
    EXPECT_EQ(r.scene.nodes[0].skin, -1);
    ASSERT_EQ(r.scene.meshes[0].weights.size(), 6u);
    EXPECT_EQ(r.scene.meshes[0].weights[2], glm::vec4(0.5f, 0.5f, 0, 0));
    const std::vector<glm::vec3> p = flattened(r.scene);
    const std::vector<std::uint32_t>& indices = r.scene.meshes[0].indices;
    ASSERT_EQ(p.size(), indices.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        SCOPED_TRACE("corner " + std::to_string(i));
        expectVec3Near(p[i], kBentBar[indices[i]]);
    }
}

TEST_F(GltfSkinLoad, RenormalisesQuantisedWeightsAndReadsShortJoints) {
    BarFile f = barFile();
    f.jointType = testing::kUnsignedShort;
    f.weightType = testing::kUnsignedByte;
    f.normalizedWeights = true;
    // 100/255 + 100/255 = 0.78 at x = 1: renormalised to 0.5 / 0.5; 255 elsewhere (exact).
    f.weightBytes = {255, 0,   0, 0, 255, 0,   0, 0, 100, 100, 0, 0,
                     100, 100, 0, 0, 0,   255, 0, 0, 0,   255, 0, 0};
    const LoadResult r = load(barGltf(f));
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(hasWarning(r, "2 vertices have skin weights that do not sum to 1; renormalised"));
    const std::vector<glm::vec3> p = flattened(r.scene);
    const std::vector<std::uint32_t>& indices = r.scene.meshes[0].indices;
    for (std::size_t i = 0; i < p.size(); ++i)
        expectVec3Near(p[i], kBentBar[indices[i]]);
}

TEST_F(GltfSkinLoad, WithoutInverseBindMatricesEachIsTheIdentity) {
    BarFile f = barFile();
    f.inverseBindCount = 0;
    const LoadResult r = load(barGltf(f));
    ASSERT_TRUE(r.ok) << r.error;
    for (const glm::mat4& m : r.scene.skins[0].inverseBindMatrices)
        EXPECT_EQ(m, glm::mat4(1.0f));
    // J1 is then the elbow's world matrix T(1) Rz90: (x, y) -> (1 - y, x) with weight 1, and
    // x = 1 blends (1, y) with (1 - y, 1): (1 - y/2, (1 + y)/2).
    JobSystem jobs(1);
    const std::vector<glm::vec3> p = skinnedPositions(r.scene, 2, jobs);
    ASSERT_EQ(p.size(), 6u);
    expectVec3Near(p[4], {0.5f, 2, 0});
    expectVec3Near(p[5], {1.5f, 2, 0});
    expectVec3Near(p[2], {0.75f, 0.75f, 0});
}

TEST_F(GltfSkinLoad, RejectsAJointIndexOutOfRange) {
    BarFile f = barFile();
    f.joints[4 * 3 + 1] = 2;  // vertex 3, second influence
    expectFailure(load(barGltf(f)),
                  "node 2: mesh 0 'bar' vertex 3: JOINTS_0 index 2 is out of "
                  "range (skin 0 'rig' has 2 joints)");
}

TEST_F(GltfSkinLoad, RejectsTooFewInverseBindMatrices) {
    BarFile f = barFile();
    f.inverseBindCount = 1;
    expectFailure(load(barGltf(f)),
                  "skin 0 'rig': inverseBindMatrices accessor 5 has 1 "
                  "matrices, fewer than the skin's 2 joints");
}

TEST_F(GltfSkinLoad, RejectsInverseBindMatricesOfTheWrongType) {
    GltfBuilder b = barGltf(barFile());
    b.doc["accessors"][5]["type"] = "MAT3";
    expectFailure(load(b),
                  "skin 0 'rig': inverseBindMatrices accessor 5 has type MAT3, expected "
                  "MAT4");
}

TEST_F(GltfSkinLoad, RejectsBadInfluenceAttributes) {
    {
        GltfBuilder b = barGltf(barFile());
        b.doc["accessors"][3]["componentType"] = testing::kFloat;  // joints as floats
        b.doc["accessors"][3]["count"] = 1;
        expectFailure(load(b),
                      "mesh 'bar' primitive 0: JOINTS_0 accessor 3 has FLOAT "
                      "components, expected UNSIGNED_BYTE or UNSIGNED_SHORT");
    }
    {
        GltfBuilder b = barGltf(barFile());
        b.doc["accessors"][4]["count"] = 5;
        expectFailure(load(b), "WEIGHTS_0 accessor 4 has 5 elements, POSITION has 6");
    }
    {
        GltfBuilder b = barGltf(barFile());
        b.doc["meshes"][0]["primitives"][0]["attributes"].erase("WEIGHTS_0");
        expectFailure(load(b), "mesh 'bar' primitive 0: JOINTS_0 without WEIGHTS_0");
    }
    {
        BarFile f = barFile();
        f.weights[0] = -0.5f;
        expectFailure(load(barGltf(f)),
                      "WEIGHTS_0 accessor 4: element 0 has weight -0.500000, "
                      "expected a finite value >= 0");
    }
    {
        BarFile f = barFile();
        f.weightType = testing::kUnsignedByte;  // integers must be normalized
        f.weightBytes.assign(24, 0);
        expectFailure(load(barGltf(f)),
                      "WEIGHTS_0 accessor 4 has non-normalized UNSIGNED_BYTE "
                      "components, expected FLOAT or normalized");
    }
}

TEST_F(GltfSkinLoad, RejectsSkinsThatNameMissingNodes) {
    BarFile f = barFile();
    f.skinJoints = {0, 9};
    expectFailure(load(barGltf(f)), "skin 0 'rig': joint 1 is node 9, which does not exist");
    BarFile twice = barFile();
    twice.skinJoints = {1, 1};
    expectFailure(load(barGltf(twice)), "skin 0 'rig': node 1 is listed as a joint twice");
    GltfBuilder b = barGltf(barFile());
    b.doc["nodes"][2]["skin"] = 4;
    expectFailure(load(b), "node 2: skin 4 does not exist (file has 1 skins)");
}

TEST_F(GltfSkinLoad, APrimitiveWithoutInfluencesFollowsTheNodeAndIsReported) {
    GltfBuilder b = barGltf(barFile());
    const int triangle = b.addVec3({{0, 0, 1}, {1, 0, 1}, {0, 1, 1}});
    b.doc["meshes"][0]["primitives"].push_back({{"attributes", {{"POSITION", triangle}}}});
    const LoadResult r = load(b);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(hasWarning(r, "3 vertices of skinned meshes have no joint weight"));
    ASSERT_EQ(r.scene.meshes[0].weights.size(), 9u);
    JobSystem jobs(1);
    const std::vector<glm::vec3> p = skinnedPositions(r.scene, 2, jobs);
    ASSERT_EQ(p.size(), 9u);
    expectVec3Near(p[4], kBentBar[4]);
    expectVec3Near(p[6], {100, 0, 1});  // the node's translation applies to it
}

}  // namespace
}  // namespace gnomon::engine
