#pragma once
// Hand-built meshes shared by the scene and loader tests.

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace gnomon::engine::testing {

struct IndexedMesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<std::uint32_t> indices;
};

/// Unit cube centred at the origin with 24 vertices (4 per face, split for flat normals) and 12
/// triangles wound counter-clockwise seen from outside: face normal n, tangents u, v with
/// u x v = n, corners n/2 + (-u-v)/2, (u-v)/2, (u+v)/2, (-u+v)/2.
inline IndexedMesh splitCube() {
    struct Face {
        glm::vec3 n, u, v;
    };
    const std::array<Face, 6> faces = {{
        {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
        {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
        {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}},
    }};
    IndexedMesh mesh;
    for (const Face& f : faces) {
        const auto base = static_cast<std::uint32_t>(mesh.positions.size());
        const glm::vec3 c = 0.5f * f.n;
        mesh.positions.push_back(c + 0.5f * (-f.u - f.v));
        mesh.positions.push_back(c + 0.5f * (f.u - f.v));
        mesh.positions.push_back(c + 0.5f * (f.u + f.v));
        mesh.positions.push_back(c + 0.5f * (-f.u + f.v));
        for (int k = 0; k < 4; ++k)
            mesh.normals.push_back(f.n);
        for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u})
            mesh.indices.push_back(base + i);
    }
    return mesh;
}

}  // namespace gnomon::engine::testing
