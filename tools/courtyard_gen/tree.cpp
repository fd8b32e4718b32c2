#include "tree.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "lathe_solid.h"
#include "open_mesh.h"
#include "rng.h"

namespace gnomon::courtyard {
namespace {

constexpr double kEdge = 0.4;
constexpr double kPi = std::numbers::pi;

/// A unit vector uniformly distributed in direction.
glm::dvec3 randomDirection(Rng& rng) {
    const double z = rng.uniform(-1.0, 1.0);
    const double a = rng.uniform(0.0, 2.0 * kPi);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    return {r * std::cos(a), z, r * std::sin(a)};
}

/// Rotation taking +Y to `dir` (unit).
glm::dmat4 alignY(const glm::dvec3& dir) {
    const glm::dvec3 y(0.0, 1.0, 0.0);
    const glm::dvec3 axis = glm::cross(y, dir);
    const double s = glm::length(axis);
    if (s < 1e-12) return glm::dmat4(1.0);
    return glm::rotate(glm::dmat4(1.0), std::atan2(s, glm::dot(y, dir)), axis / s);
}

/// A cluster of cards in an ellipsoid around `centre`, facing roughly away from `crownCentre`
/// so the crown reads as a mass of leaves from outside.
void appendCluster(RenderMesh& mesh, Rng& rng, const glm::dvec3& centre, double radius,
                   double squash, int cards, double cardSize, const glm::vec3& leaf,
                   const glm::dvec3& crownCentre, double crownRadius) {
    for (int c = 0; c < cards; ++c) {
        // Uniform in the ellipsoid: direction times cube-root radius.
        const glm::dvec3 d = randomDirection(rng);
        const double r = radius * std::cbrt(rng.uniform(0.0, 1.0));
        const glm::dvec3 at = centre + r * glm::dvec3(d.x, d.y * squash, d.z);
        glm::dvec3 outward = at - crownCentre;
        if (glm::length(outward) < 1e-6) outward = glm::dvec3(0.0, 1.0, 0.0);
        // The card's up (its twig's direction): outward, tipped at random.
        const glm::dvec3 up = glm::normalize(glm::normalize(outward) + 0.7 * randomDirection(rng));
        glm::dvec3 side = glm::cross(up, randomDirection(rng));
        if (glm::length(side) < 1e-6) side = glm::cross(up, glm::dvec3(1.0, 0.0, 0.0));
        side = glm::normalize(side);
        const double size = cardSize * rng.uniform(0.8, 1.15);
        // Inner cards darker; +-8% per card.
        const double depth = std::clamp(glm::length(at - crownCentre) / crownRadius, 0.0, 1.0);
        const double shade = (0.55 + 0.45 * depth) * rng.uniform(0.92, 1.08);
        appendLeafCard(mesh, at + 0.5 * size * up, 0.5 * size * side, 0.5 * size * up, 0.12 * size,
                       glm::vec3(glm::dvec3(leaf) * shade));
    }
}

}  // namespace

TreeMeshes makeTree(const std::string& name, const TreeShape& shape, std::uint64_t seed,
                    int leafMaterial) {
    Rng rng(mix64(seed ^ 0x7EEull));
    const double r = shape.trunkRadius;
    const double h = shape.trunkHeight;
    LatheProfile trunk;
    trunk.points = {{0.0, -0.1},          {1.7 * r, -0.1}, {1.45 * r, 0.12},
                    {1.1 * r, 0.4},       {r, 0.9},        {0.85 * r, 0.55 * h},
                    {0.62 * r, 0.85 * h}, {0.35 * r, h},   {0.0, h + 0.05}};
    Solid wood = latheSolid(trunk, kEdge, 16);

    std::vector<glm::dvec3> tips;
    const double firstAzimuth = rng.uniform(0.0, 2.0 * kPi);
    for (int b = 0; b < shape.branches; ++b) {
        const double azimuth =
            firstAzimuth + 2.0 * kPi * b / shape.branches + rng.uniform(-0.3, 0.3);
        const double elevation = glm::radians(rng.uniform(28.0, 52.0));
        const glm::dvec3 dir(std::cos(elevation) * std::cos(azimuth), std::sin(elevation),
                             std::cos(elevation) * std::sin(azimuth));
        const double startY = h * rng.uniform(0.55, 0.82);
        const double length = shape.crownRadius * rng.uniform(0.6, 0.8) / std::cos(elevation);
        const double r0 = 0.55 * r * (1.0 - 0.3 * startY / h);
        LatheProfile branch;
        branch.points = {{0.0, 0.0}, {r0, 0.0}, {0.35 * r0, length}, {0.0, length}};
        const glm::dmat4 place =
            glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, startY, 0.0)) * alignY(dir);
        // Three rings along every branch whatever its length: triangle counts stay seed-free.
        wood.append(transformed(latheSolid(branch, length / 3.0, 8), place));
        tips.push_back(glm::dvec3(0.0, startY, 0.0) + length * dir);
    }

    TreeMeshes out;
    out.wood = makeRenderMesh(name + "_wood", wood, shape.bark, 0.08, mix64(seed ^ 0xBA4Cull));
    out.foliage = openMesh(name + "_leaves", leafMaterial);
    const glm::dvec3 crown(0.0, shape.crownCentre, 0.0);
    const double clusterRadius = 0.45 * shape.crownRadius;
    for (const glm::dvec3& tip : tips) {
        appendCluster(out.foliage, rng, tip, clusterRadius, shape.crownSquash,
                      shape.cardsPerCluster, shape.cardSize, shape.leaf, crown, shape.crownRadius);
    }
    // The top and the middle of the crown, so it has no hole over the trunk.
    appendCluster(out.foliage, rng, crown + glm::dvec3(0.0, 0.45 * shape.crownRadius, 0.0),
                  clusterRadius, shape.crownSquash, shape.cardsPerCluster, shape.cardSize,
                  shape.leaf, crown, shape.crownRadius);
    appendCluster(out.foliage, rng, crown, clusterRadius, shape.crownSquash,
                  shape.cardsPerCluster / 2, shape.cardSize, shape.leaf, crown, shape.crownRadius);
    return out;
}

RenderMesh makeBush(const std::string& name, double radius, int cards, double cardSize,
                    const glm::vec3& leaf, std::uint64_t seed, int leafMaterial) {
    Rng rng(mix64(seed ^ 0xB058ull));
    RenderMesh mesh = openMesh(name, leafMaterial);
    appendCluster(mesh, rng, glm::dvec3(0.0), radius, 0.8, cards, cardSize, leaf,
                  glm::dvec3(0.0, -0.3 * radius, 0.0), radius);
    return mesh;
}

}  // namespace gnomon::courtyard
