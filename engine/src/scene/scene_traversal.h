#pragma once
// Depth-first traversal of a scene's node hierarchy: the one definition of "node order" that
// world matrices, bounds, triangle counts and the flattened triangle array all agree on.

#include <cstddef>
#include <vector>

#include "gnomon/engine/scene.h"

namespace gnomon::engine::detail {

/// Calls visit(node, parent) for every node reachable from scene.roots, parents before
/// children: roots in order, each subtree depth-first with children in order (parent is -1
/// for roots). A node is visited at most once, so a hand-built scene with a cycle, a shared
/// child or an out-of-range index cannot loop or read out of bounds.
template <class Visit>
void visitNodesDepthFirst(const Scene& scene, Visit&& visit) {
    const std::size_t nodeCount = scene.nodes.size();
    std::vector<bool> seen(nodeCount, false);
    struct Entry {
        int node;
        int parent;
    };
    std::vector<Entry> stack;
    for (auto root = scene.roots.rbegin(); root != scene.roots.rend(); ++root) {
        stack.push_back({*root, -1});
    }
    while (!stack.empty()) {
        const Entry entry = stack.back();
        stack.pop_back();
        if (entry.node < 0 || static_cast<std::size_t>(entry.node) >= nodeCount) continue;
        if (seen[entry.node]) continue;
        seen[entry.node] = true;
        visit(entry.node, entry.parent);
        const std::vector<int>& children = scene.nodes[entry.node].children;
        for (auto child = children.rbegin(); child != children.rend(); ++child) {
            stack.push_back({*child, entry.node});
        }
    }
}

/// Calls instance(node, mesh) for every reachable node that carries a valid mesh, in node order.
template <class Instance>
void visitMeshInstances(const Scene& scene, Instance&& instance) {
    visitNodesDepthFirst(scene, [&](int node, int /*parent*/) {
        const int mesh = scene.nodes[node].mesh;
        if (mesh >= 0 && static_cast<std::size_t>(mesh) < scene.meshes.size()) {
            instance(node, mesh);
        }
    });
}

}  // namespace gnomon::engine::detail
