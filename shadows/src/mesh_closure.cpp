#include "gnomon/mesh_closure.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace gnomon {
namespace {

// Orders positions by value; -0 and +0 compare equal, as they are the same point.
bool lessPosition(const glm::vec3& a, const glm::vec3& b) {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    return a.z < b.z;
}

}  // namespace

bool isEdgeManifold(const glm::vec3* positions, std::size_t vertexCount,
                    const std::uint32_t* indices, std::size_t triangleCount) {
    if (triangleCount == 0 || !positions || !indices) return false;
    for (std::size_t i = 0; i < 3 * triangleCount; ++i)
        if (indices[i] >= vertexCount) return false;

    // Weld: every vertex maps to the first vertex with the same position in sorted order.
    std::vector<std::uint32_t> order(vertexCount);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return lessPosition(positions[a], positions[b]) ||
               (!lessPosition(positions[b], positions[a]) && a < b);
    });
    std::vector<std::uint32_t> weld(vertexCount);
    for (std::size_t k = 0; k < vertexCount; ++k) {
        const bool same = k > 0 && !lessPosition(positions[order[k - 1]], positions[order[k]]);
        weld[order[k]] = same ? weld[order[k - 1]] : order[k];
    }

    // Each directed edge must occur exactly once and its reverse exactly once.
    std::vector<std::uint64_t> edges;
    edges.reserve(3 * triangleCount);
    for (std::size_t t = 0; t < triangleCount; ++t) {
        const std::uint32_t v[3] = {weld[indices[3 * t]], weld[indices[3 * t + 1]],
                                    weld[indices[3 * t + 2]]};
        if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) return false;
        for (int i = 0; i < 3; ++i)
            edges.push_back(std::uint64_t(v[i]) << 32 | v[(i + 1) % 3]);
    }
    std::sort(edges.begin(), edges.end());
    if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return false;
    for (const std::uint64_t e : edges) {
        const std::uint64_t reverse = (e << 32) | (e >> 32);
        if (!std::binary_search(edges.begin(), edges.end(), reverse)) return false;
    }
    return true;
}

}  // namespace gnomon
