#include "render_mesh.h"

#include <bit>
#include <map>
#include <numeric>
#include <unordered_map>
#include <utility>

#include <glm/geometric.hpp>

#include "rng.h"

namespace gnomon::courtyard {
namespace {

// Coplanar neighbours differ by float rounding only (~1e-7); the coarsest intended crease in
// the courtyard is 360/64 = 5.6 degrees, so 1e-6 on the cosine separates the two cleanly.
constexpr double kCoplanarCos = 1.0 - 1e-6;

std::size_t findRoot(std::vector<std::size_t>& parent, std::size_t x) {
    while (parent[x] != x) {
        parent[x] = parent[parent[x]];
        x = parent[x];
    }
    return x;
}

std::uint64_t positionHash(const glm::vec3& p, std::uint64_t seed) {
    std::uint64_t h = mix64(seed);
    for (int a = 0; a < 3; ++a)
        h = mix64(h ^ std::bit_cast<std::uint32_t>(p[a]));
    return h;
}

}  // namespace

RenderMesh makeRenderMesh(const std::string& name, const Solid& solid, const glm::vec3& baseColor,
                          double variation, std::uint64_t seed) {
    const std::size_t triCount = solid.triangles.size();
    // Rounded once here; every later use reads these.
    std::vector<glm::vec3> fpos(solid.points.size());
    // Adding +0 turns -0 into +0: the engine welds the two as one point, so emit only one.
    for (std::size_t i = 0; i < fpos.size(); ++i)
        fpos[i] = glm::vec3(solid.points[i]) + 0.0f;

    std::vector<glm::dvec3> triNormal(triCount);  // area-weighted (cross product)
    for (std::size_t t = 0; t < triCount; ++t) {
        const auto& tri = solid.triangles[t];
        const glm::dvec3 a(fpos[tri[0]]), b(fpos[tri[1]]), c(fpos[tri[2]]);
        triNormal[t] = glm::cross(b - a, c - a);
    }

    // Faces: union of edge-adjacent, coplanar triangles.
    std::vector<std::size_t> parent(triCount);
    std::iota(parent.begin(), parent.end(), std::size_t{0});
    std::unordered_map<std::uint64_t, std::size_t> edgeOwner;
    for (std::size_t t = 0; t < triCount; ++t) {
        const auto& tri = solid.triangles[t];
        for (int e = 0; e < 3; ++e) {
            std::uint32_t a = tri[e], b = tri[(e + 1) % 3];
            if (a > b) std::swap(a, b);
            const std::uint64_t key = (std::uint64_t{a} << 32) | b;
            const auto [it, fresh] = edgeOwner.try_emplace(key, t);
            if (fresh) continue;
            const std::size_t u = it->second;
            const glm::dvec3 nu = glm::normalize(triNormal[u]);
            const glm::dvec3 nt = glm::normalize(triNormal[t]);
            if (glm::dot(nu, nt) > kCoplanarCos) parent[findRoot(parent, t)] = findRoot(parent, u);
        }
    }
    std::vector<glm::dvec3> faceNormal(triCount, glm::dvec3(0.0));
    for (std::size_t t = 0; t < triCount; ++t)
        faceNormal[findRoot(parent, t)] += triNormal[t];

    RenderMesh mesh;
    mesh.name = name;
    // Ordered map: vertex order, hence the file's bytes, depends only on the solid.
    std::map<std::pair<std::uint32_t, std::size_t>, std::uint32_t> vertexOf;
    for (std::size_t t = 0; t < triCount; ++t) {
        const std::size_t face = findRoot(parent, t);
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t p = solid.triangles[t][k];
            const auto [it, fresh] = vertexOf.try_emplace({p, face}, 0u);
            if (fresh) {
                it->second = static_cast<std::uint32_t>(mesh.positions.size());
                mesh.positions.push_back(fpos[p]);
                mesh.normals.push_back(glm::vec3(glm::normalize(faceNormal[face])));
                const double shade =
                    1.0 + variation * (2.0 * unitFromHash(positionHash(fpos[p], seed)) - 1.0);
                mesh.colors.push_back(glm::vec3(glm::dvec3(baseColor) * shade));
            }
            mesh.indices.push_back(it->second);
        }
    }
    return mesh;
}

void appendMesh(RenderMesh& mesh, const RenderMesh& part) {
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), part.positions.begin(), part.positions.end());
    mesh.normals.insert(mesh.normals.end(), part.normals.begin(), part.normals.end());
    mesh.colors.insert(mesh.colors.end(), part.colors.begin(), part.colors.end());
    mesh.uvs.insert(mesh.uvs.end(), part.uvs.begin(), part.uvs.end());
    mesh.joints.insert(mesh.joints.end(), part.joints.begin(), part.joints.end());
    mesh.weights.insert(mesh.weights.end(), part.weights.begin(), part.weights.end());
    for (const std::uint32_t i : part.indices)
        mesh.indices.push_back(base + i);
}

}  // namespace gnomon::courtyard
