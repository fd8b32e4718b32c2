#include "gnomon/engine/skin.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "scene/scene_traversal.h"

namespace gnomon::engine {

namespace {

/// Vertices per parallelFor task: a few hundred microseconds of blending, so that a character
/// of a few thousand vertices still spreads over two workers while the per-task instance
/// lookup stays negligible.
constexpr std::size_t kSkinGrain = 1024;

template <class T>
bool onePerPosition(const std::vector<T>& attribute, const Mesh& mesh) {
    return !attribute.empty() && attribute.size() == mesh.positions.size();
}

/// The inverse transpose of m applied to n, up to a positive factor: with columns a, b, c,
/// inverse(m)^T = [b x c, c x a, a x b] / det(m), so no division (and no failure) is needed
/// until the caller normalises. Zero when m is singular.
glm::vec3 transformNormal(const glm::mat3& m, const glm::vec3& n) {
    const glm::vec3 bc = glm::cross(m[1], m[2]);
    const glm::vec3 ca = glm::cross(m[2], m[0]);
    const glm::vec3 ab = glm::cross(m[0], m[1]);
    const float det = glm::dot(m[0], bc);
    const glm::vec3 v = n.x * bc + n.y * ca + n.z * ab;
    return det < 0.0f ? -v : v;
}

glm::vec3 unitOrZero(const glm::vec3& v) {
    const float len2 = glm::dot(v, v);
    return (len2 > 0.0f && std::isfinite(len2)) ? v / std::sqrt(len2) : glm::vec3(0.0f);
}

}  // namespace

bool isSkinnedInstance(const Scene& scene, int node) {
    if (node < 0 || static_cast<std::size_t>(node) >= scene.nodes.size()) return false;
    const Node& n = scene.nodes[node];
    if (n.skin < 0 || static_cast<std::size_t>(n.skin) >= scene.skins.size()) return false;
    if (n.mesh < 0 || static_cast<std::size_t>(n.mesh) >= scene.meshes.size()) return false;
    const Mesh& mesh = scene.meshes[n.mesh];
    return onePerPosition(mesh.joints, mesh) && onePerPosition(mesh.weights, mesh);
}

void SkinnedMeshes::update(const Scene& scene, const std::vector<glm::mat4>& worldMatrices,
                           gnomon::TaskScheduler& scheduler) {
    instances_.clear();
    jointMatrices_.clear();
    instanceOfNode_.assign(scene.nodes.size(), -1);
    const glm::mat4 identity(1.0f);
    const auto world = [&](int node) -> const glm::mat4& {
        return node >= 0 && static_cast<std::size_t>(node) < worldMatrices.size()
                   ? worldMatrices[node]
                   : identity;
    };
    std::size_t vertices = 0;
    bool anyNormals = false;
    detail::visitMeshInstances(scene, traversal_, [&](int node, int mesh) {
        if (!isSkinnedInstance(scene, node)) return;
        const Mesh& m = scene.meshes[mesh];
        const int skinIndex = scene.nodes[node].skin;
        const Skin& skin = scene.skins[skinIndex];
        const bool normals = onePerPosition(m.normals, m);
        instanceOfNode_[node] = static_cast<int>(instances_.size());
        instances_.push_back({node, mesh, skinIndex, vertices, jointMatrices_.size(), normals});
        for (std::size_t j = 0; j < skin.joints.size(); ++j) {
            const glm::mat4& inverseBind =
                j < skin.inverseBindMatrices.size() ? skin.inverseBindMatrices[j] : identity;
            jointMatrices_.push_back(world(skin.joints[j]) * inverseBind);
        }
        vertices += m.positions.size();
        anyNormals = anyNormals || normals;
    });
    // resize() keeps capacity: once the largest frame has been seen nothing reallocates.
    positions_.resize(vertices);
    normals_.resize(anyNormals ? vertices : 0);
    if (vertices == 0) return;

    auto task = [&](std::size_t begin, std::size_t end, std::uint32_t /*worker*/) {
        // The instance holding `begin`: the last one starting at or before it.
        auto instance =
            std::upper_bound(instances_.begin(), instances_.end(), begin,
                             [](std::size_t v, const Instance& i) { return v < i.firstVertex; }) -
            1;
        std::size_t v = begin;
        while (v < end) {
            const Mesh& mesh = scene.meshes[instance->mesh];
            const std::size_t jointCount = scene.skins[instance->skin].joints.size();
            const glm::mat4* joints = jointMatrices_.data() + instance->firstJoint;
            const glm::mat4& nodeWorld = world(instance->node);
            const std::size_t stop = std::min(end, instance->firstVertex + mesh.positions.size());
            for (; v < stop; ++v) {
                const std::size_t local = v - instance->firstVertex;
                const glm::u16vec4 joint = mesh.joints[local];
                const glm::vec4 weight = mesh.weights[local];
                glm::mat4 blend(0.0f);
                bool influenced = false;
                for (int i = 0; i < 4; ++i) {
                    if (weight[i] == 0.0f || joint[i] >= jointCount) continue;
                    blend += weight[i] * joints[joint[i]];
                    influenced = true;
                }
                const glm::mat4& m = influenced ? blend : nodeWorld;
                positions_[v] = glm::vec3(m * glm::vec4(mesh.positions[local], 1.0f));
                if (instance->normals) {
                    normals_[v] = unitOrZero(transformNormal(glm::mat3(m), mesh.normals[local]));
                }
            }
            ++instance;
        }
    };
    scheduler.parallelFor(vertices, kSkinGrain, task);
}

const glm::vec3* SkinnedMeshes::positions(int node) const {
    if (node < 0 || static_cast<std::size_t>(node) >= instanceOfNode_.size()) return nullptr;
    const int i = instanceOfNode_[node];
    return i < 0 ? nullptr : positions_.data() + instances_[i].firstVertex;
}

const glm::vec3* SkinnedMeshes::normals(int node) const {
    if (node < 0 || static_cast<std::size_t>(node) >= instanceOfNode_.size()) return nullptr;
    const int i = instanceOfNode_[node];
    if (i < 0 || !instances_[i].normals) return nullptr;
    return normals_.data() + instances_[i].firstVertex;
}

}  // namespace gnomon::engine
