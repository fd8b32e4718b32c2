#include "open_mesh.h"

#include <array>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

namespace gnomon::courtyard {

void appendGrid(RenderMesh& mesh, int nu, int nv,
                const std::function<glm::dvec3(double, double)>& point,
                const std::function<glm::vec3(double, double)>& color) {
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    const auto at = [&](int i, int j) {
        return base + static_cast<std::uint32_t>(j * (nu + 1) + i);
    };
    std::vector<glm::dvec3> p;
    for (int j = 0; j <= nv; ++j) {
        for (int i = 0; i <= nu; ++i) {
            const double u = double(i) / nu, v = double(j) / nv;
            p.push_back(point(u, v));
            mesh.positions.push_back(glm::vec3(p.back()));
            mesh.uvs.push_back(glm::vec2(static_cast<float>(u), static_cast<float>(1.0 - v)));
            mesh.colors.push_back(color(u, v));
        }
    }
    std::vector<glm::dvec3> normal(p.size(), glm::dvec3(0.0));
    for (int j = 0; j < nv; ++j) {
        for (int i = 0; i < nu; ++i) {
            const std::uint32_t q[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
            for (const auto& tri : {std::array{q[0], q[1], q[2]}, std::array{q[0], q[2], q[3]}}) {
                const glm::dvec3 a = p[tri[0] - base], b = p[tri[1] - base], c = p[tri[2] - base];
                const glm::dvec3 n = glm::cross(b - a, c - a);
                for (const std::uint32_t k : tri) {
                    mesh.indices.push_back(k);
                    normal[k - base] += n;
                }
            }
        }
    }
    for (const glm::dvec3& n : normal)
        mesh.normals.push_back(glm::vec3(glm::normalize(n)));
}

void appendLeafCard(RenderMesh& mesh, const glm::dvec3& centre, const glm::dvec3& right,
                    const glm::dvec3& up, double fold, const glm::vec3& color) {
    const glm::dvec3 out = glm::normalize(glm::cross(right, up));
    appendGrid(
        mesh, 2, 2,
        [&](double u, double v) {
            const double s = 2.0 * u - 1.0;
            return centre + s * right + (2.0 * v - 1.0) * up + fold * (1.0 - std::abs(s)) * out;
        },
        [&](double, double) { return color; });
}

RenderMesh openMesh(const std::string& name, int material) {
    RenderMesh mesh;
    mesh.name = name;
    mesh.material = material;
    mesh.closed = false;
    return mesh;
}

}  // namespace gnomon::courtyard
