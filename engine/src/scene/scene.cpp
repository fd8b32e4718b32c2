#include "gnomon/engine/scene.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "gnomon/engine/skin.h"
#include "scene/scene_traversal.h"

namespace gnomon::engine {

glm::mat4 Node::localMatrix() const {
    // T * R * S: scale first, then rotate, then translate (glTF 2.0, section 3.5.3).
    const glm::mat4 t = glm::translate(glm::mat4(1.0f), translation);
    const glm::mat4 r = glm::mat4_cast(rotation);
    const glm::mat4 s = glm::scale(glm::mat4(1.0f), scale);
    return t * r * s;
}

void Bounds::extend(const glm::vec3& p) {
    if (empty) {
        min = p;
        max = p;
        empty = false;
        return;
    }
    min = glm::min(min, p);
    max = glm::max(max, p);
}

void Scene::computeWorldMatrices(std::vector<glm::mat4>& out) const {
    NodeTraversalScratch scratch;
    computeWorldMatrices(out, scratch);
}

void Scene::computeWorldMatrices(std::vector<glm::mat4>& out, NodeTraversalScratch& scratch) const {
    out.assign(nodes.size(), glm::mat4(1.0f));
    detail::visitNodesDepthFirst(*this, scratch, [&](int node, int parent) {
        const glm::mat4 local = nodes[node].localMatrix();
        out[node] = parent < 0 ? local : out[parent] * local;
    });
}

Bounds Scene::worldBounds() const {
    std::vector<glm::mat4> world;
    computeWorldMatrices(world);
    // Skinned instances are posed by their joints, not by their node (glTF 2.0 section 3.7.3.3).
    SkinnedMeshes skinned;
    gnomon::SerialScheduler serial;
    skinned.update(*this, world, serial);
    Bounds bounds;
    detail::visitMeshInstances(*this, [&](int node, int mesh) {
        const Mesh& m = meshes[mesh];
        const glm::vec3* posed = skinned.positions(node);
        // Only vertices a triangle uses: an unreferenced stray vertex is not part of the scene.
        for (std::uint32_t index : m.indices) {
            if (index >= m.positions.size()) continue;
            const glm::vec3 p = posed != nullptr
                                    ? posed[index]
                                    : glm::vec3(world[node] * glm::vec4(m.positions[index], 1.0f));
            if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) bounds.extend(p);
        }
    });
    return bounds;
}

std::size_t Scene::instancedTriangleCount() const {
    std::size_t count = 0;
    detail::visitMeshInstances(
        *this, [&](int /*node*/, int mesh) { count += meshes[mesh].triangleCount(); });
    return count;
}

}  // namespace gnomon::engine
