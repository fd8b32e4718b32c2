#include "courtyard_scene.h"

#include <functional>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/vec4.hpp>

namespace gnomon::courtyard {

glm::dmat4 localMatrix(const SceneNode& node) {
    return glm::translate(glm::dmat4(1.0), node.translation) * glm::mat4_cast(node.rotation) *
           glm::scale(glm::dmat4(1.0), node.scale);
}

int addNode(CourtyardScene& scene, SceneNode node, int parent) {
    scene.nodes.push_back(std::move(node));
    const int id = static_cast<int>(scene.nodes.size()) - 1;
    if (parent < 0)
        scene.roots.push_back(id);
    else
        scene.nodes[static_cast<std::size_t>(parent)].children.push_back(id);
    return id;
}

std::vector<glm::dmat4> worldMatrices(const CourtyardScene& scene) {
    std::vector<glm::dmat4> world(scene.nodes.size(), glm::dmat4(1.0));
    const std::function<void(int, const glm::dmat4&)> visit = [&](int n, const glm::dmat4& parent) {
        const SceneNode& node = scene.nodes[n];
        world[n] = parent * localMatrix(node);
        for (const int child : node.children)
            visit(child, world[n]);
    };
    for (const int root : scene.roots)
        visit(root, glm::dmat4(1.0));
    return world;
}

std::vector<MeshUse> meshUses(const CourtyardScene& scene) {
    std::vector<MeshUse> uses(scene.meshes.size());
    const std::vector<glm::dmat4> world = worldMatrices(scene);
    for (std::size_t n = 0; n < scene.nodes.size(); ++n) {
        const int m = scene.nodes[n].mesh;
        if (m < 0) continue;
        MeshUse& use = uses[m];
        for (const glm::vec3& p : scene.meshes[m].positions) {
            const glm::dvec3 w(world[n] * glm::dvec4(glm::dvec3(p), 1.0));
            use.worldMin = glm::min(use.worldMin, w);
            use.worldMax = glm::max(use.worldMax, w);
        }
        ++use.instances;
    }
    return uses;
}

}  // namespace gnomon::courtyard
