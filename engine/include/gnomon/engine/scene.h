#pragma once
// The host engine's scene: meshes, a node hierarchy with TRS transforms, cameras.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/ext/vector_uint4_sized.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "gnomon/engine/animation.h"
#include "gnomon/triangle_input.h"

namespace gnomon::engine {

/// How a mesh's "closed" flag was decided.
enum class ClosureOverride {
    kAuto,         ///< edge-manifold check at load time (gnomon::isEdgeManifold)
    kForceClosed,  ///< trust the asset: closed
    kForceOpen,    ///< trust the asset: two-sided
};

/// One renderable mesh: every triangle primitive of a glTF mesh, concatenated.
struct Mesh {
    std::string name;
    std::vector<glm::vec3> positions;    ///< object space
    std::vector<glm::vec3> normals;      ///< empty, or one per position
    std::vector<glm::vec3> colors;       ///< empty, or one linear RGB per position
    std::vector<std::uint32_t> indices;  ///< 3 per triangle, each < positions.size()
    bool closed = false;                 ///< decided at load (see ClosureOverride)
    /// Empty, or one texture coordinate per position (glTF: (0, 0) is the image's top-left);
    /// the set the alpha mask samples (glTF TEXCOORD_n of the base colour texture, else 0).
    std::vector<glm::vec2> uvs;
    /// Empty (every triangle opaque), or one per triangle: an index into Scene::alphaMasks or
    /// gnomon::kOpaque. A mesh with an alpha-tested or doubleSided primitive is never
    /// closed, whatever ClosureOverride says.
    std::vector<std::uint16_t> alphaMask;
    /// Skinning influences (glTF JOINTS_0, WEIGHTS_0): empty, or one per position. Joints index
    /// the skin's joint list; weights sum to 1, or are all 0 for a vertex that follows its node.
    std::vector<glm::u16vec4> joints;
    std::vector<glm::vec4> weights;
    std::size_t triangleCount() const { return indices.size() / 3; }
};

/// An alpha-test mask the scene owns (glTF alphaMode MASK; BLEND is loaded as MASK at 0.5):
/// the alpha of the material's base colour texture times its baseColorFactor alpha, what
/// gnomon::AlphaMask views.
struct AlphaImage {
    std::string name;                 ///< the material's name (or "material N"), for messages
    std::vector<std::uint8_t> alpha;  ///< width * height, row-major, row 0 at v = 0 (the top)
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    float cutoff = 0.5f;  ///< opaque where alpha >= cutoff * 255 (glTF alphaCutoff)
};

/// A node: local TRS transform, optional mesh and camera, children.
struct Node {
    std::string name;
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  ///< w, x, y, z
    glm::vec3 scale{1.0f};
    int mesh = -1;    ///< index into Scene::meshes, or -1
    int camera = -1;  ///< index into Scene::cameras, or -1
    /// Index into Scene::skins, or -1. A skinned mesh is posed by its joints alone: this node's
    /// own transform does not apply to it (glTF 2.0 section 3.7.3.3); see SkinnedMeshes.
    int skin = -1;
    std::vector<int> children;
    glm::mat4 localMatrix() const;
};

/// A perspective camera; it looks down its node's local -Z with +Y up (glTF convention).
struct SceneCamera {
    std::string name;
    float fovYDegrees = 60.0f;
    int node = -1;  ///< the node that carries it
};

/// A glTF skin: the joints that pose a skinned mesh.
struct Skin {
    std::string name;
    std::vector<int> joints;                     ///< node indices, each at most once
    std::vector<glm::mat4> inverseBindMatrices;  ///< one per joint: mesh space -> joint space
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    bool empty = true;
    void extend(const glm::vec3& p);
    glm::vec3 center() const { return 0.5f * (min + max); }
    glm::vec3 extent() const { return max - min; }
};

/// Reusable buffers of a node-hierarchy traversal, so that per-frame traversals (world
/// matrices, flattening) allocate nothing once they have seen the largest hierarchy.
struct NodeTraversalScratch {
    std::vector<std::uint8_t> seen;
    std::vector<std::pair<int, int>> stack;  ///< (node, parent)
};

struct Scene {
    std::vector<Mesh> meshes;
    std::vector<Node> nodes;
    std::vector<int> roots;  ///< nodes without a parent, in scene order
    std::vector<SceneCamera> cameras;
    std::vector<Skin> skins;             ///< what Node::skin indexes
    std::vector<Animation> animations;   ///< glTF node animations (see animation.h)
    std::vector<AlphaImage> alphaMasks;  ///< what Mesh::alphaMask indexes

    /// World matrix of every node (parents before children), written into `out`
    /// (resized to nodes.size()). Nodes not reachable from roots get identity.
    void computeWorldMatrices(std::vector<glm::mat4>& out) const;
    /// The same, reusing `scratch` (the per-frame form).
    void computeWorldMatrices(std::vector<glm::mat4>& out, NodeTraversalScratch& scratch) const;
    /// World-space bounds of every mesh instance.
    Bounds worldBounds() const;
    std::size_t instancedTriangleCount() const;
};

}  // namespace gnomon::engine
