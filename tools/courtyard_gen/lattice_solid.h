#pragma once
// Solids made of cells of a structured lattice: boxes, stepped and notched blocks (walls with a
// gate, stairs with a platform, benches) and smoothly deformed blocks (arches).

#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "solid.h"

namespace gnomon::courtyard {

/// A coordinate axis cut at the given increasing breakpoints, each interval split into equal
/// parts no longer than `edge`. Breakpoints are kept exactly, so faces that meet on them share
/// their vertices.
struct Axis {
    std::vector<double> coords;  ///< fine lattice coordinates, breakpoints included
    std::vector<int> interval;  ///< for each fine cell (coords.size() - 1), its breakpoint interval
};
Axis subdivideAxis(const std::vector<double>& breakpoints, double edge);

/// Lattice of (nx, ny, nz) cells; `occupied(i, j, k)` says which cells are solid and `point(i,
/// j, k)` places lattice point (i, j, k) (0 <= i <= nx ...). The surface is every cell face
/// between a solid cell and an empty (or outside) one, two triangles per face, so the surface
/// is closed and free of T-junctions by construction. It is a 2-manifold as long as no two
/// solid cells meet only along an edge or a corner; closure_check.h tests that.
struct LatticeSpec {
    int nx = 1, ny = 1, nz = 1;
    std::function<bool(int, int, int)> occupied;
    std::function<glm::dvec3(int, int, int)> point;
};
Solid latticeSolid(const LatticeSpec& spec);

/// Rectilinear lattice: solid where `occupied(ix, iy, iz)` holds for the breakpoint intervals.
Solid rectilinearSolid(const std::vector<double>& xBreaks, const std::vector<double>& yBreaks,
                       const std::vector<double>& zBreaks, double edge,
                       const std::function<bool(int, int, int)>& occupied);

/// Axis-aligned box from `lo` to `hi`, faces cut into a grid of near-square quads.
Solid boxSolid(const glm::dvec3& lo, const glm::dvec3& hi, double edge);

}  // namespace gnomon::courtyard
