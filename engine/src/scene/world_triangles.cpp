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

/// One mask index per triangle, as Mesh::alphaMask promises (a broken array counts as opaque).
bool hasAlphaMask(const Mesh& mesh) {
    return !mesh.alphaMask.empty() && mesh.alphaMask.size() == mesh.triangleCount();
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
    skinned_.update(scene, worldMatrices, jobs);
    flatten(scene, worldMatrices, skinned_, jobs);
}

void WorldTriangles::flatten(const Scene& scene, const std::vector<glm::mat4>& worldMatrices,
                             const SkinnedMeshes& skinned, JobSystem& jobs) {
    current_ ^= 1u;
    Arrays& a = arrays_[current_];
    instances_.clear();
    std::size_t total = 0;
    bool anyNormals = false, anyColors = false, anyAlpha = false;
    detail::visitMeshInstances(scene, traversal_, [&](int node, int mesh) {
        const Mesh& m = scene.meshes[mesh];
        if (m.triangleCount() == 0) return;
        instances_.push_back({mesh, node, total});
        total += m.triangleCount();
        anyNormals = anyNormals || hasPerVertex(m.normals, m);
        anyColors = anyColors || hasPerVertex(m.colors, m);
        anyAlpha = anyAlpha || hasAlphaMask(m);
    });

    // resize() keeps capacity: once the largest frame has been seen nothing reallocates.
    hasNormals_ = anyNormals;
    a.positions.resize(3 * total);
    a.flags.resize(total);
    if (anyNormals)
        a.normals.resize(3 * total);
    else
        a.normals.clear();
    if (anyColors)
        a.colors.resize(3 * total);
    else
        a.colors.clear();
    if (anyAlpha) {
        a.uvs.resize(3 * total);
        a.alphaMask.resize(total);
        masks_.resize(scene.alphaMasks.size());
        for (std::size_t i = 0; i < masks_.size(); ++i) {
            const AlphaImage& image = scene.alphaMasks[i];
            // A hand-built mask whose pixels do not cover width x height (or cover nothing)
            // would be read out of bounds: its triangles go out opaque instead (below).
            const bool valid = image.width > 0 && image.height > 0 &&
                               image.alpha.size() == std::size_t(image.width) * image.height;
            masks_[i] = {valid ? image.alpha.data() : nullptr, image.width, image.height,
                         image.cutoff};
        }
    } else {
        a.uvs.clear();
        a.alphaMask.clear();
        masks_.clear();
    }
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
            // A skinned instance is already in world space (its node's transform is ignored).
            const glm::vec3* skinnedPositions = skinned.positions(instance->node);
            const glm::vec3* positions =
                skinnedPositions ? skinnedPositions : mesh.positions.data();
            const glm::vec3* normals =
                skinnedPositions ? skinned.normals(instance->node) : mesh.normals.data();
            const InstanceTransform xf = makeTransform(
                !skinnedPositions && node < worldMatrices.size() ? worldMatrices[node] : identity,
                mesh);
            const bool meshNormals = hasPerVertex(mesh.normals, mesh);
            const bool meshColors = hasPerVertex(mesh.colors, mesh);
            const bool meshUvs = mesh.uvs.size() == mesh.positions.size();
            const bool meshAlpha = hasAlphaMask(mesh);
            const std::uint8_t flags = xf.closed ? gnomon::kTriangleClosed : 0;
            const std::size_t stop = std::min(end, instance->firstTriangle + mesh.triangleCount());
            for (; t < stop; ++t) {
                const std::size_t local = t - instance->firstTriangle;
                std::uint32_t corner[3] = {mesh.indices[3 * local], mesh.indices[3 * local + 1],
                                           mesh.indices[3 * local + 2]};
                glm::vec3* p = &a.positions[3 * t];
                a.flags[t] = flags;
                if (corner[0] >= mesh.positions.size() || corner[1] >= mesh.positions.size() ||
                    corner[2] >= mesh.positions.size()) {
                    // A hand-built mesh broke its index invariant: emit a triangle the module
                    // skips (and counts) as non-finite rather than read out of bounds.
                    const float nan = std::numeric_limits<float>::quiet_NaN();
                    for (int k = 0; k < 3; ++k)
                        p[k] = glm::vec3(nan);
                    if (anyNormals) std::fill_n(&a.normals[3 * t], 3, glm::vec3(0.0f));
                    if (anyColors) std::fill_n(&a.colors[3 * t], 3, glm::vec3(1.0f));
                    if (anyAlpha) {
                        std::fill_n(&a.uvs[3 * t], 3, glm::vec2(0.0f));
                        a.alphaMask[t] = gnomon::kOpaque;
                    }
                    continue;
                }
                // A mirroring transform turns counter-clockwise into clockwise; swapping two
                // corners restores the front face (and with it the closed-mesh culling).
                if (xf.mirrored) std::swap(corner[1], corner[2]);
                for (int k = 0; k < 3; ++k) {
                    p[k] = glm::vec3(xf.world * glm::vec4(positions[corner[k]], 1.0f));
                }
                if (anyNormals) {
                    glm::vec3* n = &a.normals[3 * t];
                    // Corners without a usable normal of their own take the face normal, made
                    // only then: its cross product, length and division were 13% of flatten's
                    // time on the courtyard (every corner has a normal there).
                    std::uint32_t faceCorners = meshNormals ? 0u : 7u;
                    for (int k = 0; k < 3 && meshNormals; ++k) {
                        const glm::vec3 v = xf.normalMatrix * normals[corner[k]];
                        const float len2 = glm::dot(v, v);
                        if (len2 > 0.0f && std::isfinite(len2))
                            n[k] = v / std::sqrt(len2);
                        else
                            faceCorners |= 1u << k;
                    }
                    if (faceCorners != 0) {
                        const glm::vec3 face = geometricNormal(p[0], p[1], p[2]);
                        for (int k = 0; k < 3; ++k)
                            if (faceCorners >> k & 1u) n[k] = face;
                    }
                }
                if (anyColors) {
                    glm::vec3* c = &a.colors[3 * t];
                    for (int k = 0; k < 3; ++k) {
                        c[k] = meshColors ? mesh.colors[corner[k]] : glm::vec3(1.0f);
                    }
                }
                if (anyAlpha) {
                    glm::vec2* uv = &a.uvs[3 * t];
                    for (int k = 0; k < 3; ++k)
                        uv[k] = meshUvs ? mesh.uvs[corner[k]] : glm::vec2(0.0f);
                    const std::uint16_t m = meshAlpha ? mesh.alphaMask[local] : gnomon::kOpaque;
                    const bool usable = m < masks_.size() && masks_[m].alpha != nullptr;
                    a.alphaMask[t] = usable ? m : gnomon::kOpaque;
                }
            }
            ++instance;
        }
    };
    jobs.parallelFor(total, kFlattenGrain, task);
}

gnomon::TriangleInput WorldTriangles::view() const {
    const Arrays& a = arrays_[current_];
    gnomon::TriangleInput input;
    input.positions = a.positions.data();
    input.normals = hasNormals_ ? a.normals.data() : nullptr;
    input.colors = a.colors.empty() ? nullptr : a.colors.data();
    input.flags = a.flags.data();
    input.count = a.flags.size();
    if (!a.alphaMask.empty()) {
        input.uvs = a.uvs.data();
        input.alphaMask = a.alphaMask.data();
        input.alphaMasks = masks_;
    }
    return input;
}

}  // namespace gnomon::engine
