#include "lattice_solid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

namespace gnomon::courtyard {

Axis subdivideAxis(const std::vector<double>& breakpoints, double edge) {
    if (breakpoints.size() < 2) throw std::invalid_argument("axis needs two breakpoints");
    Axis axis;
    axis.coords.push_back(breakpoints[0]);
    for (std::size_t b = 0; b + 1 < breakpoints.size(); ++b) {
        const double lo = breakpoints[b];
        const double hi = breakpoints[b + 1];
        if (!(hi > lo)) throw std::invalid_argument("axis breakpoints must increase");
        const int parts = std::max(1, static_cast<int>(std::ceil((hi - lo) / edge - 1e-9)));
        for (int p = 1; p <= parts; ++p) {
            // The last part ends exactly on the breakpoint, never on lo + (hi - lo) * 1.
            axis.coords.push_back(p == parts ? hi : lo + (hi - lo) * p / parts);
            axis.interval.push_back(static_cast<int>(b));
        }
    }
    return axis;
}

Solid latticeSolid(const LatticeSpec& spec) {
    Solid solid;
    const auto inside = [&](int i, int j, int k) {
        return i >= 0 && j >= 0 && k >= 0 && i < spec.nx && j < spec.ny && k < spec.nz &&
               spec.occupied(i, j, k);
    };
    // Only surface points are created, each once, keyed by lattice position.
    std::unordered_map<std::int64_t, std::uint32_t> ids;
    const auto id = [&](int i, int j, int k) {
        const std::int64_t key =
            (static_cast<std::int64_t>(i) * (spec.ny + 1) + j) * (spec.nz + 1) + k;
        const auto [it, fresh] = ids.try_emplace(key, 0u);
        if (fresh) it->second = solid.addPoint(spec.point(i, j, k));
        return it->second;
    };
    // Face across axis d of cell c on the high side (+1) or low side (-1). With (u, v, d)
    // cyclic, u x v = d, so corners (0,0) (1,0) (1,1) (0,1) in (u, v) run counter-clockwise
    // seen from +d.
    const auto emitFace = [&](const int c[3], int d, int side) {
        const int u = (d + 1) % 3;
        const int v = (d + 2) % 3;
        int corner[4][3];
        const int uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (int q = 0; q < 4; ++q) {
            corner[q][d] = c[d] + (side > 0 ? 1 : 0);
            corner[q][u] = c[u] + uv[q][0];
            corner[q][v] = c[v] + uv[q][1];
        }
        std::uint32_t p[4];
        for (int q = 0; q < 4; ++q)
            p[q] = id(corner[q][0], corner[q][1], corner[q][2]);
        if (side > 0) {
            solid.addQuad(p[0], p[1], p[2], p[3]);
        } else {
            solid.addQuad(p[0], p[3], p[2], p[1]);
        }
    };
    for (int i = 0; i < spec.nx; ++i) {
        for (int j = 0; j < spec.ny; ++j) {
            for (int k = 0; k < spec.nz; ++k) {
                if (!spec.occupied(i, j, k)) continue;
                const int c[3] = {i, j, k};
                for (int d = 0; d < 3; ++d) {
                    for (int side : {-1, 1}) {
                        int n[3] = {i, j, k};
                        n[d] += side;
                        if (!inside(n[0], n[1], n[2])) emitFace(c, d, side);
                    }
                }
            }
        }
    }
    orientOutward(solid);
    return solid;
}

Solid rectilinearSolid(const std::vector<double>& xBreaks, const std::vector<double>& yBreaks,
                       const std::vector<double>& zBreaks, double edge,
                       const std::function<bool(int, int, int)>& occupied) {
    const Axis ax = subdivideAxis(xBreaks, edge);
    const Axis ay = subdivideAxis(yBreaks, edge);
    const Axis az = subdivideAxis(zBreaks, edge);
    LatticeSpec spec;
    spec.nx = static_cast<int>(ax.interval.size());
    spec.ny = static_cast<int>(ay.interval.size());
    spec.nz = static_cast<int>(az.interval.size());
    spec.occupied = [&](int i, int j, int k) {
        return occupied(ax.interval[i], ay.interval[j], az.interval[k]);
    };
    spec.point = [&](int i, int j, int k) {
        return glm::dvec3(ax.coords[i], ay.coords[j], az.coords[k]);
    };
    return latticeSolid(spec);
}

Solid boxSolid(const glm::dvec3& lo, const glm::dvec3& hi, double edge) {
    return rectilinearSolid({lo.x, hi.x}, {lo.y, hi.y}, {lo.z, hi.z}, edge,
                            [](int, int, int) { return true; });
}

}  // namespace gnomon::courtyard
