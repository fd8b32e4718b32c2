#pragma once
// Open surfaces (no inside, so never closed): cloth as a bent grid, and leaf cards, the folded
// textured quads that games build foliage from. Each carries texture coordinates.

#include <cstdint>
#include <functional>
#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "render_mesh.h"

namespace gnomon::courtyard {

/// A grid of nu x nv quads (two triangles each) through point(u, v), u and v in [0, 1]; vertex
/// (i, j) gets texture coordinate (u, 1 - v) (glTF's v runs down the image, so v = 1 is the top
/// row), colour color(u, v) and the area-weighted normal of its faces. Appended to `mesh`.
void appendGrid(RenderMesh& mesh, int nu, int nv,
                const std::function<glm::dvec3(double, double)>& point,
                const std::function<glm::vec3(double, double)>& color);

/// One leaf card: a 2 x 2 grid spanning centre +- right +- up, its middle column pushed out by
/// `fold` along right x up (a shallow V, as games fold cards so they read from the side). The
/// texture's bottom (the twig's base) sits at centre - up.
void appendLeafCard(RenderMesh& mesh, const glm::dvec3& centre, const glm::dvec3& right,
                    const glm::dvec3& up, double fold, const glm::vec3& color);

/// An empty open mesh using `material`.
RenderMesh openMesh(const std::string& name, int material);

}  // namespace gnomon::courtyard
