#pragma once
// Linear-blend skinning of a scene's skinned mesh instances (glTF 2.0 section 3.7.3), on the CPU
// each frame, in parallel over vertices, into buffers reused across frames.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "gnomon/engine/scene.h"
#include "gnomon/task_scheduler.h"

namespace gnomon::engine {

/// True when `node` is drawn skinned: it is a valid node with a valid skin and a valid mesh
/// that has one joints and one weights entry per position.
bool isSkinnedInstance(const Scene& scene, int node);

/// The deformed vertices of every skinned mesh instance reachable from scene.roots.
class SkinnedMeshes {
public:
    /// Skins every instance for this frame's world matrices (Scene::computeWorldMatrices):
    /// with joint matrices J_j = world[skin.joints[j]] * skin.inverseBindMatrices[j], a vertex
    /// with influences (joint_i, weight_i) goes to M p, M = sum_i weight_i J_joint_i, in world
    /// space (the instance node's own transform does not apply); its normal to the inverse
    /// transpose of M's upper 3x3 times n, normalised (zero if M is singular). A vertex whose
    /// weights are all zero follows its node's world matrix; an influence naming a joint the
    /// skin does not have counts as weight zero (the loader rejects both). Runs over all
    /// skinned vertices in parallel through `scheduler`. Allocation-free once the largest
    /// scene has been seen (buffers grow, never shrink).
    void update(const Scene& scene, const std::vector<glm::mat4>& worldMatrices,
                gnomon::TaskScheduler& scheduler);

    /// World-space positions of `node`'s mesh after the last update(), one per mesh position;
    /// null when the node was not a skinned instance then. Valid until the next update().
    const glm::vec3* positions(int node) const;
    /// The same for normals; null also when the mesh has no normals.
    const glm::vec3* normals(int node) const;

    std::size_t instanceCount() const { return instances_.size(); }
    std::size_t vertexCount() const { return positions_.size(); }

private:
    struct Instance {
        int node;
        int mesh;
        int skin;
        std::size_t firstVertex;
        std::size_t firstJoint;  ///< into jointMatrices_
        bool normals;
    };
    std::vector<Instance> instances_;
    std::vector<int> instanceOfNode_;  ///< node -> index into instances_, or -1
    std::vector<glm::mat4> jointMatrices_;
    std::vector<glm::vec3> positions_, normals_;
    NodeTraversalScratch traversal_;
};

}  // namespace gnomon::engine
