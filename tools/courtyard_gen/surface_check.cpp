#include "surface_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <glm/geometric.hpp>

namespace gnomon::courtyard {

ClosureReport checkSurface(const RenderMesh& mesh) {
    ClosureReport r;
    const std::string name = "mesh " + mesh.name + ": ";
    const std::size_t n = mesh.positions.size();
    const auto sized = [&](std::size_t size, bool optional) {
        return size == n || (optional && size == 0);
    };
    if (!sized(mesh.normals.size(), false) || !sized(mesh.colors.size(), false) ||
        !sized(mesh.uvs.size(), true) || !sized(mesh.joints.size(), true) ||
        mesh.weights.size() != mesh.joints.size()) {
        r.error = name + "an attribute array does not have one element per position";
        return r;
    }
    for (std::size_t i = 0; i < mesh.weights.size(); ++i) {
        const glm::vec4& w = mesh.weights[i];
        if (std::abs(w.x + w.y + w.z + w.w - 1.0f) > 1e-6f) {
            r.error = name + "skin weights of vertex " + std::to_string(i) + " do not sum to 1";
            return r;
        }
    }
    if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) {
        r.error = name + "index count is not a positive multiple of 3";
        return r;
    }
    double sum = 0.0;
    r.minEdge = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        glm::dvec3 p[3];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = mesh.indices[3 * t + k];
            if (i >= n) {
                r.error = name + "triangle " + std::to_string(t) + " indexes vertex " +
                          std::to_string(i) + " of " + std::to_string(n);
                return r;
            }
            p[k] = glm::dvec3(mesh.positions[i]);
        }
        if (p[0] == p[1] || p[1] == p[2] || p[0] == p[2] ||
            glm::length(glm::cross(p[1] - p[0], p[2] - p[0])) == 0.0) {
            r.error = name + "triangle " + std::to_string(t) + " is degenerate";
            return r;
        }
        for (int k = 0; k < 3; ++k) {
            const double e = glm::length(p[(k + 1) % 3] - p[k]);
            r.minEdge = std::min(r.minEdge, e);
            r.maxEdge = std::max(r.maxEdge, e);
            sum += e;
        }
    }
    r.meanEdge = sum / (3.0 * mesh.triangleCount());
    r.ok = true;
    return r;
}

}  // namespace gnomon::courtyard
