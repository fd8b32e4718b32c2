#pragma once
// Depth-first traversal of a scene's node hierarchy: the one definition of "node order" that
// world matrices, bounds, triangle counts and the flattened triangle array all agree on.

#include <cstddef>
#include <utility>
#include <vector>

#include "gnomon/engine/scene.h"

namespace gnomon::engine::detail {

/// Calls visit(node, parent) for every node reachable from scene.roots, parents before
/// children: roots in order, each subtree depth-first with children in order (parent is -1
/// for roots). A node is visited at most once, so a hand-built scene with a cycle, a shared
/// child or an out-of-range index cannot loop or read out of bounds.
template <class Visit>
void visitNodesDepthFirst(const Scene& scene, NodeTraversalScratch& scratch, Visit&& visit) {
    const std::size_t nodeCount = scene.nodes.size();
    scratch.seen.assign(nodeCount, 0);
    auto& stack = scratch.stack;
    stack.clear();
    for (auto root = scene.roots.rbegin(); root != scene.roots.rend(); ++root) {
        stack.push_back({*root, -1});
    }
    while (!stack.empty()) {
        const auto [node, parent] = stack.back();
        stack.pop_back();
        if (node < 0 || static_cast<std::size_t>(node) >= nodeCount) continue;
        if (scratch.seen[node]) continue;
        scratch.seen[node] = 1;
        visit(node, parent);
        const std::vector<int>& children = scene.nodes[node].children;
        for (auto child = children.rbegin(); child != children.rend(); ++child) {
            stack.push_back({*child, node});
        }
    }
}

/// The same with buffers of its own (for callers off the frame path).
template <class Visit>
void visitNodesDepthFirst(const Scene& scene, Visit&& visit) {
    NodeTraversalScratch scratch;
    visitNodesDepthFirst(scene, scratch, std::forward<Visit>(visit));
}

/// Calls instance(node, mesh) for every reachable node that carries a valid mesh, in node order.
template <class Instance>
void visitMeshInstances(const Scene& scene, NodeTraversalScratch& scratch, Instance&& instance) {
    visitNodesDepthFirst(scene, scratch, [&](int node, int /*parent*/) {
        const int mesh = scene.nodes[node].mesh;
        if (mesh >= 0 && static_cast<std::size_t>(mesh) < scene.meshes.size()) {
            instance(node, mesh);
        }
    });
}

template <class Instance>
void visitMeshInstances(const Scene& scene, Instance&& instance) {
    NodeTraversalScratch scratch;
    visitMeshInstances(scene, scratch, std::forward<Instance>(instance));
}

}  // namespace gnomon::engine::detail
