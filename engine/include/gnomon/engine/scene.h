#pragma once
// The host engine's scene: meshes, a node hierarchy with TRS transforms, cameras.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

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
    std::size_t triangleCount() const { return indices.size() / 3; }
};

/// A node: local TRS transform, optional mesh and camera, children.
struct Node {
    std::string name;
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  ///< w, x, y, z
    glm::vec3 scale{1.0f};
    int mesh = -1;    ///< index into Scene::meshes, or -1
    int camera = -1;  ///< index into Scene::cameras, or -1
    std::vector<int> children;
    glm::mat4 localMatrix() const;
};

/// A perspective camera; it looks down its node's local -Z with +Y up (glTF convention).
struct SceneCamera {
    std::string name;
    float fovYDegrees = 60.0f;
    int node = -1;  ///< the node that carries it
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
