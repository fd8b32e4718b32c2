#pragma once
// What the generator writes: meshes, a node tree with translations, rotations and scales, a
// camera, materials and their textures, a skin and node animations.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "render_mesh.h"

namespace gnomon::courtyard {

struct SceneNode {
    std::string name;
    glm::dvec3 translation{0.0};
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  ///< w, x, y, z
    glm::dvec3 scale{1.0};
    int mesh = -1;
    int camera = -1;
    int skin = -1;  ///< with a mesh: the mesh is skinned (this node's transform then unused)
    std::vector<int> children;
};

/// glTF perspective camera; it looks down its node's local -Z with +Y up.
struct SceneCamera {
    std::string name;
    double yfovRadians = 1.0471975511965976;  ///< 60 degrees
    double aspectRatio = 1.6;                 ///< 1920 x 1200, the renderer's default frame
    double znear = 0.05;                      ///< metres
    double zfar = 200.0;                      ///< metres
};

/// glTF metallic-roughness material (non-metallic). Colour comes from COLOR_0 times the
/// factor (times the texture, where there is one).
struct SceneMaterial {
    std::string name;
    glm::dvec4 baseColorFactor{1.0};
    int baseColorTexture = -1;  ///< index into CourtyardScene::images (one texture per image)
    std::string alphaMode = "OPAQUE";
    double alphaCutoff = 0.5;
    bool doubleSided = false;
    double roughness = 0.9;
};

/// An 8-bit RGBA image, row 0 at the top, stored in the file as PNG; sampled with REPEAT.
struct SceneImage {
    std::string name;
    std::uint32_t width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
};

/// glTF skin: joints are node indices; inverse bind matrices map the mesh's (bind-pose)
/// coordinates into each joint's space.
struct SceneSkin {
    std::string name;
    int skeleton = -1;
    std::vector<int> joints;
    std::vector<glm::dmat4> inverseBindMatrices;
};

/// One animated property of one node, LINEAR interpolation. Translation values use x, y, z;
/// rotation values are quaternions stored x, y, z, w (glTF order), consecutive keys in the same
/// hemisphere.
struct AnimationChannel {
    enum class Path { kTranslation, kRotation };
    int node = -1;
    Path path = Path::kTranslation;
    std::vector<float> times;  ///< seconds, strictly increasing
    std::vector<glm::vec4> values;
};

struct SceneAnimation {
    std::string name;
    std::vector<AnimationChannel> channels;
};

struct CourtyardScene {
    std::vector<RenderMesh> meshes;
    std::vector<SceneNode> nodes;
    std::vector<int> roots;
    std::vector<SceneCamera> cameras;
    std::vector<SceneMaterial> materials;  ///< RenderMesh::material indexes these
    std::vector<SceneImage> images;
    std::vector<SceneSkin> skins;
    std::vector<SceneAnimation> animations;
};

/// Appends `node` under `parent` (-1: a scene root) and returns its index.
int addNode(CourtyardScene& scene, SceneNode node, int parent);

/// Local matrix T * R * S of a node.
glm::dmat4 localMatrix(const SceneNode& node);

/// World matrix of every node (identity for nodes not reachable from the roots).
std::vector<glm::dmat4> worldMatrices(const CourtyardScene& scene);

struct MeshUse {
    std::size_t instances = 0;
    /// World bounds over all instances; empty (min > max) when instances == 0.
    glm::dvec3 worldMin{std::numeric_limits<double>::infinity()};
    glm::dvec3 worldMax{-std::numeric_limits<double>::infinity()};
};
/// Per mesh: how many nodes draw it, and the world bounds of those instances.
std::vector<MeshUse> meshUses(const CourtyardScene& scene);

}  // namespace gnomon::courtyard
