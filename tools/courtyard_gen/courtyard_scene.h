#pragma once
// What the generator writes: meshes, a node tree with translations and rotations, a camera.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "render_mesh.h"

namespace gnomon::courtyard {

struct SceneNode {
    std::string name;
    glm::dvec3 translation{0.0};
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  ///< w, x, y, z
    int mesh = -1;
    int camera = -1;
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

struct CourtyardScene {
    std::vector<RenderMesh> meshes;
    std::vector<SceneNode> nodes;
    std::vector<int> roots;
    std::vector<SceneCamera> cameras;
};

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
