// The courtyard as a glTF 2.0 reader sees it: the file is written, read back with tinygltf, and
// checked against the spec's rules for skins, animations and alpha-tested materials; then the
// walk is played by a small independent evaluator (LINEAR lerp / slerp, joint matrices =
// world(joint) * inverseBind) and the skinned figure must keep its feet on the ground, stay
// between the fountain basin and the benches, face where it walks and loop seamlessly.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tiny_gltf.h>
#include <glm/ext/vector_uint4_sized.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "courtyard_layout.h"
#include "gltf_writer.h"

namespace gnomon::courtyard {
namespace {

class AnimatedAsset : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        const std::filesystem::path path =
            std::filesystem::temp_directory_path() / "gnomon_courtyard_animated_asset_test.glb";
        ASSERT_EQ(writeGlb(buildCourtyard(kDefaultSeed), path.string()), "");
        tinygltf::TinyGLTF loader;
        std::string err, warn;
        model_ = new tinygltf::Model;
        ASSERT_TRUE(loader.LoadBinaryFromFile(model_, &err, &warn, path.string())) << err;
        std::filesystem::remove(path);
    }
    static void TearDownTestSuite() {
        delete model_;
        model_ = nullptr;
    }
    static const tinygltf::Model& model() { return *model_; }

    static tinygltf::Model* model_;
};
tinygltf::Model* AnimatedAsset::model_ = nullptr;

/// Element i of a tightly packed accessor, as `count` floats (or bytes widened).
template <class T>
T element(const tinygltf::Model& m, int accessor, std::size_t i) {
    const tinygltf::Accessor& a = m.accessors.at(static_cast<std::size_t>(accessor));
    const tinygltf::BufferView& v = m.bufferViews.at(static_cast<std::size_t>(a.bufferView));
    const std::size_t stride = v.byteStride ? v.byteStride : sizeof(T);
    EXPECT_LE(a.byteOffset + i * stride + sizeof(T), v.byteLength);
    T out;
    std::memcpy(&out, m.buffers.at(0).data.data() + v.byteOffset + a.byteOffset + i * stride,
                sizeof(T));
    return out;
}

int findNode(const tinygltf::Model& m, const std::string& name) {
    for (std::size_t n = 0; n < m.nodes.size(); ++n) {
        if (m.nodes[n].name == name) return static_cast<int>(n);
    }
    return -1;
}

const tinygltf::Animation* findAnimation(const tinygltf::Model& m, const std::string& name) {
    for (const tinygltf::Animation& a : m.animations) {
        if (a.name == name) return &a;
    }
    return nullptr;
}

struct Trs {
    glm::dvec3 t{0.0};
    glm::dquat r{1.0, 0.0, 0.0, 0.0};
    glm::dvec3 s{1.0};
};

Trs restPose(const tinygltf::Node& n) {
    Trs p;
    EXPECT_TRUE(n.matrix.empty()) << n.name;
    if (n.translation.size() == 3) p.t = {n.translation[0], n.translation[1], n.translation[2]};
    if (n.rotation.size() == 4)
        p.r = glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
    if (n.scale.size() == 3) p.s = {n.scale[0], n.scale[1], n.scale[2]};
    return p;
}

/// Node poses at `t` seconds of `animation` (clamped to its keys), the rest pose elsewhere.
std::vector<Trs> pose(const tinygltf::Model& m, const tinygltf::Animation* animation, double t) {
    std::vector<Trs> out;
    for (const tinygltf::Node& n : m.nodes)
        out.push_back(restPose(n));
    if (animation == nullptr) return out;
    for (const tinygltf::AnimationChannel& c : animation->channels) {
        const tinygltf::AnimationSampler& s =
            animation->samplers.at(static_cast<std::size_t>(c.sampler));
        const std::size_t keys = m.accessors.at(static_cast<std::size_t>(s.input)).count;
        std::size_t k = 0;
        while (k + 2 < keys && element<float>(m, s.input, k + 1) <= t)
            ++k;
        const double t0 = element<float>(m, s.input, k), t1 = element<float>(m, s.input, k + 1);
        const double u = std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
        Trs& p = out.at(static_cast<std::size_t>(c.target_node));
        if (c.target_path == "translation") {
            const glm::vec3 a = element<glm::vec3>(m, s.output, k);
            const glm::vec3 b = element<glm::vec3>(m, s.output, k + 1);
            p.t = glm::mix(glm::dvec3(a), glm::dvec3(b), u);
        } else {
            const glm::vec4 a = element<glm::vec4>(m, s.output, k);
            const glm::vec4 b = element<glm::vec4>(m, s.output, k + 1);
            p.r = glm::slerp(glm::dquat(a.w, a.x, a.y, a.z), glm::dquat(b.w, b.x, b.y, b.z), u);
        }
    }
    return out;
}

std::vector<glm::dmat4> worldOf(const tinygltf::Model& m, const std::vector<Trs>& p) {
    std::vector<glm::dmat4> world(m.nodes.size(), glm::dmat4(1.0));
    std::vector<int> parent(m.nodes.size(), -1);
    for (std::size_t n = 0; n < m.nodes.size(); ++n)
        for (const int c : m.nodes[n].children)
            parent[static_cast<std::size_t>(c)] = static_cast<int>(n);
    std::vector<bool> done(m.nodes.size(), false);
    // Repeated passes: fine for a few hundred nodes, and obviously right.
    for (bool progress = true; progress;) {
        progress = false;
        for (std::size_t n = 0; n < m.nodes.size(); ++n) {
            if (done[n] || (parent[n] >= 0 && !done[static_cast<std::size_t>(parent[n])])) continue;
            const glm::dmat4 local = glm::translate(glm::dmat4(1.0), p[n].t) *
                                     glm::mat4_cast(p[n].r) * glm::scale(glm::dmat4(1.0), p[n].s);
            world[n] = parent[n] < 0 ? local : world[static_cast<std::size_t>(parent[n])] * local;
            done[n] = true;
            progress = true;
        }
    }
    return world;
}

/// The walker's vertices skinned with the node poses `p` (glTF 2.0 section 3.7.3).
std::vector<glm::dvec3> skinned(const tinygltf::Model& m, const std::vector<Trs>& p) {
    const int node = findNode(m, "walker");
    const tinygltf::Node& n = m.nodes.at(static_cast<std::size_t>(node));
    const tinygltf::Skin& skin = m.skins.at(static_cast<std::size_t>(n.skin));
    const std::vector<glm::dmat4> world = worldOf(m, p);
    std::vector<glm::dmat4> joint;
    for (std::size_t j = 0; j < skin.joints.size(); ++j) {
        const glm::mat4 ibm = element<glm::mat4>(m, skin.inverseBindMatrices, j);
        joint.push_back(world[static_cast<std::size_t>(skin.joints[j])] * glm::dmat4(ibm));
    }
    const tinygltf::Primitive& prim = m.meshes.at(static_cast<std::size_t>(n.mesh)).primitives[0];
    const int pos = prim.attributes.at("POSITION");
    const int joints = prim.attributes.at("JOINTS_0");
    const int weights = prim.attributes.at("WEIGHTS_0");
    std::vector<glm::dvec3> out;
    for (std::size_t i = 0; i < m.accessors.at(static_cast<std::size_t>(pos)).count; ++i) {
        const glm::dvec4 v(glm::dvec3(element<glm::vec3>(m, pos, i)), 1.0);
        const glm::u8vec4 j = element<glm::u8vec4>(m, joints, i);
        const glm::vec4 w = element<glm::vec4>(m, weights, i);
        glm::dvec4 sum(0.0);
        for (int k = 0; k < 4; ++k)
            sum += double(w[k]) * (joint.at(j[k]) * v);
        out.push_back(glm::dvec3(sum));
    }
    return out;
}

TEST_F(AnimatedAsset, AnimationsFollowTheSpec) {
    const tinygltf::Model& m = model();
    ASSERT_EQ(m.animations.size(), 3u);
    for (const char* name : {"walk", "sign_swing", "weather_vane"})
        EXPECT_NE(findAnimation(m, name), nullptr) << name;
    for (const tinygltf::Animation& a : m.animations) {
        std::set<std::pair<int, std::string>> targets;
        for (const tinygltf::AnimationChannel& c : a.channels) {
            ASSERT_GE(c.target_node, 0);
            ASSERT_LT(std::size_t(c.target_node), m.nodes.size());
            EXPECT_TRUE(targets.insert({c.target_node, c.target_path}).second)
                << a.name << ": two channels drive one property";
            const tinygltf::AnimationSampler& s = a.samplers.at(std::size_t(c.sampler));
            EXPECT_EQ(s.interpolation, "LINEAR");
            const tinygltf::Accessor& in = m.accessors.at(std::size_t(s.input));
            const tinygltf::Accessor& out = m.accessors.at(std::size_t(s.output));
            EXPECT_EQ(in.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
            EXPECT_EQ(in.type, TINYGLTF_TYPE_SCALAR);
            ASSERT_EQ(in.minValues.size(), 1u) << "sampler inputs must have min";
            ASSERT_EQ(in.maxValues.size(), 1u) << "sampler inputs must have max";
            EXPECT_EQ(in.count, out.count);
            EXPECT_EQ(element<float>(m, s.input, 0), 0.0f);
            EXPECT_FLOAT_EQ(float(in.minValues[0]), element<float>(m, s.input, 0));
            EXPECT_FLOAT_EQ(float(in.maxValues[0]), element<float>(m, s.input, in.count - 1));
            for (std::size_t k = 1; k < in.count; ++k)
                ASSERT_LT(element<float>(m, s.input, k - 1), element<float>(m, s.input, k));
            if (c.target_path == "rotation") {
                EXPECT_EQ(out.type, TINYGLTF_TYPE_VEC4);
                for (std::size_t k = 0; k < out.count; ++k) {
                    const glm::vec4 q = element<glm::vec4>(m, s.output, k);
                    EXPECT_NEAR(glm::length(q), 1.0f, 1e-5f);
                    if (k > 0) {  // linear keys in one hemisphere: slerp takes the short way
                        EXPECT_GT(glm::dot(q, element<glm::vec4>(m, s.output, k - 1)), 0.0f);
                    }
                }
            } else {
                EXPECT_EQ(c.target_path, "translation");
                EXPECT_EQ(out.type, TINYGLTF_TYPE_VEC3);
            }
            // Every loop ends where it starts (a quaternion up to sign).
            const std::size_t last = out.count - 1;
            if (out.type == TINYGLTF_TYPE_VEC3) {
                EXPECT_LT(glm::length(element<glm::vec3>(m, s.output, 0) -
                                      element<glm::vec3>(m, s.output, last)),
                          1e-5f);
            } else {
                EXPECT_NEAR(std::abs(glm::dot(element<glm::vec4>(m, s.output, 0),
                                              element<glm::vec4>(m, s.output, last))),
                            1.0f, 1e-6f);
            }
        }
    }
}

TEST_F(AnimatedAsset, SkinFollowsTheSpec) {
    const tinygltf::Model& m = model();
    ASSERT_EQ(m.skins.size(), 1u);
    const tinygltf::Skin& skin = m.skins[0];
    const int node = findNode(m, "walker");
    ASSERT_GE(node, 0);
    const tinygltf::Node& n = m.nodes[std::size_t(node)];
    EXPECT_EQ(n.skin, 0);
    // Validator advice: a skinned mesh's node is a root and has no transform of its own.
    const std::vector<int>& roots = m.scenes.at(0).nodes;
    EXPECT_NE(std::find(roots.begin(), roots.end(), node), roots.end());
    EXPECT_TRUE(n.translation.empty() && n.rotation.empty() && n.scale.empty() && n.matrix.empty());
    EXPECT_EQ(std::set<int>(skin.joints.begin(), skin.joints.end()).size(), skin.joints.size());
    const tinygltf::Accessor& ibm = m.accessors.at(std::size_t(skin.inverseBindMatrices));
    EXPECT_EQ(ibm.type, TINYGLTF_TYPE_MAT4);
    EXPECT_EQ(ibm.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
    EXPECT_EQ(ibm.count, skin.joints.size());
    // The skeleton root is an ancestor of (or is) every joint.
    std::map<int, int> parent;
    for (std::size_t p = 0; p < m.nodes.size(); ++p)
        for (const int c : m.nodes[p].children)
            parent[c] = static_cast<int>(p);
    for (const int j : skin.joints) {
        int a = j;
        while (a != skin.skeleton && parent.count(a))
            a = parent[a];
        EXPECT_EQ(a, skin.skeleton) << m.nodes[std::size_t(j)].name;
    }
    const tinygltf::Primitive& prim = m.meshes.at(std::size_t(n.mesh)).primitives.at(0);
    ASSERT_TRUE(prim.attributes.count("JOINTS_0") && prim.attributes.count("WEIGHTS_0"));
    const int joints = prim.attributes.at("JOINTS_0"), weights = prim.attributes.at("WEIGHTS_0");
    EXPECT_EQ(m.accessors.at(std::size_t(joints)).componentType,
              TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE);
    EXPECT_EQ(m.accessors.at(std::size_t(weights)).componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
    std::set<int> used;
    for (std::size_t i = 0; i < m.accessors.at(std::size_t(joints)).count; ++i) {
        const glm::u8vec4 j = element<glm::u8vec4>(m, joints, i);
        const glm::vec4 w = element<glm::vec4>(m, weights, i);
        EXPECT_NEAR(w.x + w.y + w.z + w.w, 1.0f, 1e-6f);
        for (int k = 0; k < 4; ++k) {
            EXPECT_LT(j[k], skin.joints.size());
            if (w[k] > 0.0f) used.insert(j[k]);
        }
    }
    EXPECT_EQ(used.size(), skin.joints.size() - 1) << "every joint but the root moves vertices";
    // Skinned in the rest pose, every vertex stays where the mesh has it.
    const std::vector<glm::dvec3> rest = skinned(m, pose(m, nullptr, 0.0));
    const int pos = prim.attributes.at("POSITION");
    for (std::size_t i = 0; i < rest.size(); ++i)
        ASSERT_LT(glm::length(rest[i] - glm::dvec3(element<glm::vec3>(m, pos, i))), 1e-5) << i;
}

TEST_F(AnimatedAsset, WalkerKeepsItsFeetDownStaysOnItsPathAndLoops) {
    const tinygltf::Model& m = model();
    const tinygltf::Animation* walk = findAnimation(m, "walk");
    ASSERT_NE(walk, nullptr);
    const int root = findNode(m, "walker_root");
    ASSERT_GE(root, 0);
    double duration = 0.0;
    for (const tinygltf::AnimationSampler& s : walk->samplers)
        duration = std::max(duration, m.accessors.at(std::size_t(s.input)).maxValues.at(0));
    EXPECT_NEAR(duration, 24.0, 1e-6);
    double lowest = 1e9, highest = -1e9, nearest = 1e9, farthest = -1e9, highestLowest = -1e9;
    for (double t = 0.0; t < duration; t += 0.1) {
        const std::vector<Trs> p = pose(m, walk, t);
        const std::vector<glm::dvec3> v = skinned(m, p);
        double minY = 1e9;
        for (const glm::dvec3& q : v) {
            minY = std::min(minY, q.y);
            highest = std::max(highest, q.y);
            const double r = std::hypot(q.x, q.z);
            nearest = std::min(nearest, r);
            farthest = std::max(farthest, r);
        }
        lowest = std::min(lowest, minY);
        highestLowest =
            std::max(highestLowest, minY);  // the highest of the per-frame lowest points
        // Faces along its way: the root's +Z against the root's velocity.
        const glm::dvec3 ahead = pose(m, walk, t + 0.05)[std::size_t(root)].t;
        const glm::dvec3 dir = glm::normalize(ahead - p[std::size_t(root)].t);
        const glm::dvec3 forward = p[std::size_t(root)].r * glm::dvec3(0.0, 0.0, 1.0);
        EXPECT_GT(glm::dot(dir, forward), 0.99) << "t = " << t;
    }
    EXPECT_GT(lowest, -0.03) << "a foot sinks into the paving";
    EXPECT_LT(highestLowest, 0.06) << "both feet in the air at once";
    EXPECT_LT(highest, 1.9);
    EXPECT_GT(nearest, 3.75) << "inside the fountain basin (radius 3.7 m)";
    EXPECT_LT(farthest, 6.3) << "into the benches (6.35 m)";
    // Seamless loop: the pose at the end is the pose at the start.
    const std::vector<glm::dvec3> a = skinned(m, pose(m, walk, 0.0));
    const std::vector<glm::dvec3> b = skinned(m, pose(m, walk, duration));
    for (std::size_t i = 0; i < a.size(); ++i)
        ASSERT_LT(glm::length(a[i] - b[i]), 1e-4) << i;
}

TEST_F(AnimatedAsset, LeafCardsAreAlphaTestedOnAnEmbeddedTextureWithATransparentBorder) {
    const tinygltf::Model& m = model();
    int leaves = -1;
    for (std::size_t i = 0; i < m.materials.size(); ++i)
        if (m.materials[i].alphaMode == "MASK") leaves = static_cast<int>(i);
    ASSERT_GE(leaves, 0);
    const tinygltf::Material& mat = m.materials[std::size_t(leaves)];
    EXPECT_TRUE(mat.doubleSided);
    EXPECT_DOUBLE_EQ(mat.alphaCutoff, 0.5);
    const int texture = mat.pbrMetallicRoughness.baseColorTexture.index;
    ASSERT_GE(texture, 0);
    const tinygltf::Image& image =
        m.images.at(std::size_t(m.textures.at(std::size_t(texture)).source));
    EXPECT_GE(image.bufferView, 0) << "embedded in the .glb";
    EXPECT_EQ(image.mimeType, "image/png");
    ASSERT_EQ(image.component, 4);
    const int w = image.width, h = image.height;
    std::size_t opaque = 0, border = 0;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const std::uint8_t a = image.image[4 * (std::size_t(y) * w + x) + 3];
            if (a >= 128) ++opaque;
            const bool edge = x < w / 32 || y < h / 32 || x >= w - w / 32 || y >= h - h / 32;
            if (edge && a != 0) ++border;
        }
    }
    EXPECT_EQ(border, 0u) << "wrap-around sampling at a card's edge would find leaf";
    EXPECT_GT(opaque, std::size_t(w * h) / 5) << "mostly empty card";
    EXPECT_LT(opaque, std::size_t(w * h) * 4 / 5) << "hardly cut out";
    std::size_t cardMeshes = 0;
    for (const tinygltf::Mesh& mesh : m.meshes) {
        for (const tinygltf::Primitive& p : mesh.primitives) {
            if (p.material != leaves) continue;
            ++cardMeshes;
            ASSERT_TRUE(p.attributes.count("TEXCOORD_0")) << mesh.name;
            EXPECT_EQ(m.accessors.at(std::size_t(p.attributes.at("TEXCOORD_0"))).count,
                      m.accessors.at(std::size_t(p.attributes.at("POSITION"))).count);
        }
    }
    EXPECT_GE(cardMeshes, 4u);  // three tree crowns and the bushes
}

}  // namespace
}  // namespace gnomon::courtyard
