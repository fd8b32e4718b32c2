#pragma once
// Trees as games build them: a trunk and branches that are closed solids (so they cast exact,
// front-face-culled shadows), and a crown of alpha-tested leaf cards.

#include <cstdint>
#include <string>

#include <glm/vec3.hpp>

#include "render_mesh.h"

namespace gnomon::courtyard {

struct TreeShape {
    double trunkHeight = 3.6;   ///< metres, ground to where the trunk closes
    double trunkRadius = 0.22;  ///< above the root flare
    int branches = 6;
    double crownCentre = 4.2;  ///< height of the crown's centre
    double crownRadius = 2.0;  ///< horizontal, to the branch ends' cluster centres (about)
    double crownSquash = 0.8;  ///< vertical radius / horizontal
    int cardsPerCluster = 36;
    double cardSize = 0.95;  ///< card edge, metres
    glm::vec3 bark{0.20f, 0.13f, 0.07f};
    glm::vec3 leaf{0.16f, 0.30f, 0.07f};
};

struct TreeMeshes {
    RenderMesh wood;     ///< closed: trunk with root flare, and the branches
    RenderMesh foliage;  ///< open leaf cards, material `leafMaterial`
};

/// A tree standing at the origin on y = 0 (its root flare sunk 0.1 m). Leaf clusters sit at the
/// branch ends and around the crown top; inner cards are darker (a cheap ambient occlusion).
TreeMeshes makeTree(const std::string& name, const TreeShape& shape, std::uint64_t seed,
                    int leafMaterial);

/// A bush: one cluster of `cards` leaf cards of edge `cardSize` in an ellipsoid of radius
/// `radius` (vertical radius 0.8 x) centred at the origin.
RenderMesh makeBush(const std::string& name, double radius, int cards, double cardSize,
                    const glm::vec3& leaf, std::uint64_t seed, int leafMaterial);

}  // namespace gnomon::courtyard
