#include "closure_check.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>
#include <unordered_map>

#include <glm/geometric.hpp>

namespace gnomon::courtyard {
namespace {

struct PositionKey {
    std::uint32_t x, y, z;
    bool operator==(const PositionKey&) const = default;
};
struct PositionKeyHash {
    std::size_t operator()(const PositionKey& k) const {
        std::uint64_t h = k.x;
        h = h * 0x9E3779B97F4A7C15ull ^ k.y;
        h = h * 0x9E3779B97F4A7C15ull ^ k.z;
        return static_cast<std::size_t>(h ^ (h >> 29));
    }
};

std::string fmt(const glm::vec3& p) {
    std::ostringstream s;
    s << "(" << p.x << ", " << p.y << ", " << p.z << ")";
    return s.str();
}

std::size_t findRoot(std::vector<std::size_t>& parent, std::size_t x) {
    while (parent[x] != x) {
        parent[x] = parent[parent[x]];
        x = parent[x];
    }
    return x;
}

// Crossings of the ray o + t d (t > 0) with the triangles; nullopt when a hit is too close to
// an edge, a vertex or the origin to count reliably (the caller then tries another direction).
std::optional<int> crossings(const glm::dvec3& o, const glm::dvec3& d,
                             const std::vector<std::array<glm::dvec3, 3>>& tris) {
    constexpr double kMargin = 1e-9;
    int count = 0;
    for (const auto& t : tris) {
        const glm::dvec3 e1 = t[1] - t[0];
        const glm::dvec3 e2 = t[2] - t[0];
        const glm::dvec3 p = glm::cross(d, e2);
        const double det = glm::dot(e1, p);
        const double scale = glm::length(e1) * glm::length(e2);
        if (std::abs(det) <= 1e-12 * scale) {
            // Ray parallel to the plane: harmless unless the origin lies in that plane.
            if (std::abs(glm::dot(o - t[0], glm::normalize(glm::cross(e1, e2)))) < 1e-9) {
                return std::nullopt;
            }
            continue;
        }
        const double inv = 1.0 / det;
        const glm::dvec3 s = o - t[0];
        const double u = glm::dot(s, p) * inv;
        const glm::dvec3 q = glm::cross(s, e1);
        const double v = glm::dot(d, q) * inv;
        const double w = glm::dot(e2, q) * inv;
        const double bary = std::min({u, v, 1.0 - u - v});
        if (bary < -kMargin || w < -kMargin) continue;
        if (bary <= kMargin || w <= kMargin) return std::nullopt;
        ++count;
    }
    return count;
}

// Odd crossings = inside. Tries a few unrelated directions until one is unambiguous.
std::optional<bool> insideByParity(const glm::dvec3& o,
                                   const std::vector<std::array<glm::dvec3, 3>>& tris) {
    static const glm::dvec3 kDirections[] = {
        {0.3141592653, 0.8271828182, 0.4665201},   {-0.5772156649, 0.2247448714, 0.7853981},
        {0.6180339887, -0.4142135623, -0.2718281}, {-0.1234567891, -0.9876543211, 0.3333333},
        {0.7071067811, 0.1732050807, -0.6931471},
    };
    for (const auto& d : kDirections) {
        if (const auto n = crossings(o, glm::normalize(d), tris)) return (*n % 2) == 1;
    }
    return std::nullopt;
}

}  // namespace

ClosureReport checkClosure(const RenderMesh& mesh, std::size_t paritySamples) {
    ClosureReport report;
    const auto fail = [&](std::string why) {
        report.ok = false;
        report.error = mesh.name + ": " + std::move(why);
        return report;
    };
    if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) {
        return fail("index count " + std::to_string(mesh.indices.size()) +
                    " is not a positive multiple of 3");
    }
    std::unordered_map<PositionKey, std::uint32_t, PositionKeyHash> weldIds;
    std::vector<std::uint32_t> weld(mesh.positions.size());
    std::vector<glm::vec3> weldedPos;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        // -0 and +0 are one point, as for gnomon::isEdgeManifold.
        const glm::vec3 p = mesh.positions[i] + 0.0f;
        const PositionKey key{std::bit_cast<std::uint32_t>(p.x), std::bit_cast<std::uint32_t>(p.y),
                              std::bit_cast<std::uint32_t>(p.z)};
        const auto [it, fresh] =
            weldIds.try_emplace(key, static_cast<std::uint32_t>(weldedPos.size()));
        if (fresh) weldedPos.push_back(p);
        weld[i] = it->second;
    }
    report.weldedVertices = weldedPos.size();

    const std::size_t triCount = mesh.triangleCount();
    std::vector<std::array<std::uint32_t, 3>> tris(triCount);
    double edgeSum = 0.0;
    report.minEdge = INFINITY;
    for (std::size_t t = 0; t < triCount; ++t) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t index = mesh.indices[3 * t + k];
            if (index >= mesh.positions.size()) {
                return fail("triangle " + std::to_string(t) + ": index out of range");
            }
            tris[t][k] = weld[index];
        }
        const auto& w = tris[t];
        if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) {
            return fail("triangle " + std::to_string(t) + " is degenerate (corners weld)");
        }
        const glm::dvec3 a(weldedPos[w[0]]), b(weldedPos[w[1]]), c(weldedPos[w[2]]);
        if (glm::length(glm::cross(b - a, c - a)) == 0.0) {
            return fail("triangle " + std::to_string(t) + " has zero area at " +
                        fmt(weldedPos[w[0]]));
        }
        for (const double e : {glm::length(b - a), glm::length(c - b), glm::length(a - c)}) {
            report.minEdge = std::min(report.minEdge, e);
            report.maxEdge = std::max(report.maxEdge, e);
            edgeSum += e;
        }
    }
    report.meanEdge = edgeSum / (3.0 * triCount);

    // Each directed edge once; its reverse once.
    std::unordered_map<std::uint64_t, std::uint32_t> directed;
    directed.reserve(3 * triCount);
    for (std::size_t t = 0; t < triCount; ++t) {
        for (int k = 0; k < 3; ++k) {
            const std::uint64_t key = (std::uint64_t{tris[t][k]} << 32) | tris[t][(k + 1) % 3];
            if (++directed[key] > 1) {
                return fail("edge " + fmt(weldedPos[tris[t][k]]) + " -> " +
                            fmt(weldedPos[tris[t][(k + 1) % 3]]) +
                            " is used twice in the same direction (non-manifold or flipped)");
            }
        }
    }
    for (const auto& [key, count] : directed) {
        const std::uint64_t reverse = (key << 32) | (key >> 32);
        if (directed.find(reverse) == directed.end()) {
            return fail("edge " + fmt(weldedPos[key >> 32]) + " -> " +
                        fmt(weldedPos[key & 0xFFFFFFFFu]) +
                        " has no opposite edge (open boundary or T-junction)");
        }
    }

    // Components through shared welded vertices.
    std::vector<std::size_t> parent(weldedPos.size());
    std::iota(parent.begin(), parent.end(), std::size_t{0});
    for (const auto& w : tris) {
        parent[findRoot(parent, w[1])] = findRoot(parent, w[0]);
        parent[findRoot(parent, w[2])] = findRoot(parent, w[0]);
    }
    std::map<std::size_t, std::vector<std::size_t>> componentTris;
    for (std::size_t t = 0; t < triCount; ++t) {
        componentTris[findRoot(parent, tris[t][0])].push_back(t);
    }
    report.components = componentTris.size();

    for (const auto& [root, members] : componentTris) {
        std::vector<std::array<glm::dvec3, 3>> geometry;
        geometry.reserve(members.size());
        double sixV = 0.0;
        for (const std::size_t t : members) {
            const glm::dvec3 a(weldedPos[tris[t][0]]), b(weldedPos[tris[t][1]]),
                c(weldedPos[tris[t][2]]);
            geometry.push_back({a, b, c});
            sixV += glm::dot(a, glm::cross(b, c));
        }
        if (!(sixV > 0.0)) {
            return fail("component of triangle " + std::to_string(members[0]) +
                        " encloses non-positive volume " + std::to_string(sixV / 6.0) +
                        " (faces inward)");
        }
        const std::size_t samples = std::min(paritySamples, members.size());
        for (std::size_t s = 0; s < samples; ++s) {
            const std::size_t local = s * members.size() / samples;
            const auto& g = geometry[local];
            const glm::dvec3 cross = glm::cross(g[1] - g[0], g[2] - g[0]);
            const glm::dvec3 n = glm::normalize(cross);
            const glm::dvec3 centroid = (g[0] + g[1] + g[2]) / 3.0;
            // Off the surface by a small fraction of the triangle's size: far above float
            // rounding at courtyard scale, far below the thinnest part (0.1 m).
            const double h = 1e-3 * std::sqrt(glm::length(cross));
            const auto outside = insideByParity(centroid + h * n, geometry);
            const auto inside = insideByParity(centroid - h * n, geometry);
            if (!outside || !inside) {
                return fail("triangle " + std::to_string(members[local]) +
                            ": ray parity ambiguous in every test direction");
            }
            if (*outside || !*inside) {
                return fail("triangle " + std::to_string(members[local]) + " at " +
                            fmt(glm::vec3(centroid)) + " faces inward (ray parity)");
            }
            ++report.parityTested;
        }
    }
    report.ok = true;
    return report;
}

}  // namespace gnomon::courtyard
