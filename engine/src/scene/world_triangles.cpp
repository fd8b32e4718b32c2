#include "gnomon/engine/world_triangles.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "scene/scene_traversal.h"

namespace gnomon::engine {

namespace {

/// Triangles per parallelFor task: large enough that the per-task instance lookup and matrix
/// inverse vanish, small enough that 2-64 workers still balance on a 100k-triangle scene.
constexpr std::size_t kFlattenGrain = 4096;

bool hasPerVertex(const std::vector<glm::vec3>& attribute, const Mesh& mesh) {
    return !attribute.empty() && attribute.size() == mesh.positions.size();
}

/// What every triangle of one instance shares.
struct InstanceTransform {
    glm::mat4 world;
    glm::mat3 normalMatrix;  ///< inverse transpose of world's upper 3x3
    bool mirrored;           ///< det < 0: the transform flips winding
    bool closed;             ///< the mesh is closed and the transform keeps it a solid
};

InstanceTransform makeTransform(const glm::mat4& world, const Mesh& mesh) {
    InstanceTransform xf;
    xf.world = world;
    const glm::mat3 linear(world);
    const float det = glm::determinant(linear);
    const bool invertible = std::isfinite(det) && det != 0.0f;
    xf.normalMatrix = invertible ? glm::transpose(glm::inverse(linear)) : linear;
    xf.mirrored = det < 0.0f;
    // Mirroring keeps a solid a solid once the winding is restored (the swap below); a
    // singular transform flattens it, so nothing encloses a volume any more.
    xf.closed = mesh.closed && invertible;
    return xf;
}

glm::vec3 geometricNormal(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2) {
    const glm::vec3 n = glm::cross(p1 - p0, p2 - p0);
    const float len = glm::length(n);
    return (len > 0.0f && std::isfinite(len)) ? n / len : glm::vec3(0.0f);
}

}  // namespace

void WorldTriangles::flatten(const Scene& scene, const std::vector<glm::mat4>& worldMatrices,
                             JobSystem& jobs) {
    instances_.clear();
    std::size_t total = 0;
    bool anyNormals = false, anyColors = false;
    detail::visitMeshInstances(scene, traversal_, [&](int node, int mesh) {
        const Mesh& m = scene.meshes[mesh];
        if (m.triangleCount() == 0) return;
        instances_.push_back({mesh, node, total});
        total += m.triangleCount();
        anyNormals = anyNormals || hasPerVertex(m.normals, m);
        anyColors = anyColors || hasPerVertex(m.colors, m);
    });

    // resize() keeps capacity: once the largest frame has been seen nothing reallocates.
    hasNormals_ = anyNormals;
    positions_.resize(3 * total);
    flags_.resize(total);
    if (anyNormals)
        normals_.resize(3 * total);
    else
        normals_.clear();
    if (anyColors)
        colors_.resize(3 * total);
    else
        colors_.clear();
    if (total == 0) return;

    const glm::mat4 identity(1.0f);
    auto task = [&](std::size_t begin, std::size_t end, std::uint32_t /*worker*/) {
        // The instance holding `begin`: the last one starting at or before it.
        auto instance =
            std::upper_bound(instances_.begin(), instances_.end(), begin,
                             [](std::size_t t, const Instance& i) { return t < i.firstTriangle; }) -
            1;
        std::size_t t = begin;
        while (t < end) {
            const Mesh& mesh = scene.meshes[instance->mesh];
            const std::size_t node = static_cast<std::size_t>(instance->node);
            const InstanceTransform xf =
                makeTransform(node < worldMatrices.size() ? worldMatrices[node] : identity, mesh);
            const bool meshNormals = hasPerVertex(mesh.normals, mesh);
            const bool meshColors = hasPerVertex(mesh.colors, mesh);
            const std::uint8_t flags = xf.closed ? gnomon::kTriangleClosed : 0;
            const std::size_t stop = std::min(end, instance->firstTriangle + mesh.triangleCount());
            for (; t < stop; ++t) {
                const std::size_t local = t - instance->firstTriangle;
                std::uint32_t corner[3] = {mesh.indices[3 * local], mesh.indices[3 * local + 1],
                                           mesh.indices[3 * local + 2]};
                glm::vec3* p = &positions_[3 * t];
                flags_[t] = flags;
                if (corner[0] >= mesh.positions.size() || corner[1] >= mesh.positions.size() ||
                    corner[2] >= mesh.positions.size()) {
                    // A hand-built mesh broke its index invariant: emit a triangle the module
                    // skips (and counts) as non-finite rather than read out of bounds.
                    const float nan = std::numeric_limits<float>::quiet_NaN();
                    for (int k = 0; k < 3; ++k)
                        p[k] = glm::vec3(nan);
                    if (anyNormals) std::fill_n(&normals_[3 * t], 3, glm::vec3(0.0f));
                    if (anyColors) std::fill_n(&colors_[3 * t], 3, glm::vec3(1.0f));
                    continue;
                }
                // A mirroring transform turns counter-clockwise into clockwise; swapping two
                // corners restores the front face (and with it the closed-mesh culling).
                if (xf.mirrored) std::swap(corner[1], corner[2]);
                for (int k = 0; k < 3; ++k) {
                    p[k] = glm::vec3(xf.world * glm::vec4(mesh.positions[corner[k]], 1.0f));
                }
                if (anyNormals) {
                    glm::vec3* n = &normals_[3 * t];
                    const glm::vec3 face = geometricNormal(p[0], p[1], p[2]);
                    for (int k = 0; k < 3; ++k) {
                        if (!meshNormals) {
                            n[k] = face;
                            continue;
                        }
                        const glm::vec3 v = xf.normalMatrix * mesh.normals[corner[k]];
                        const float len2 = glm::dot(v, v);
                        n[k] = (len2 > 0.0f && std::isfinite(len2)) ? v / std::sqrt(len2) : face;
                    }
                }
                if (anyColors) {
                    glm::vec3* c = &colors_[3 * t];
                    for (int k = 0; k < 3; ++k) {
                        c[k] = meshColors ? mesh.colors[corner[k]] : glm::vec3(1.0f);
                    }
                }
            }
            ++instance;
        }
    };
    jobs.parallelFor(total, kFlattenGrain, task);
}

gnomon::TriangleInput WorldTriangles::view() const {
    gnomon::TriangleInput input;
    input.positions = positions_.data();
    input.normals = hasNormals_ ? normals_.data() : nullptr;
    input.colors = colors_.empty() ? nullptr : colors_.data();
    input.flags = flags_.data();
    input.count = flags_.size();
    return input;
}

}  // namespace gnomon::engine
