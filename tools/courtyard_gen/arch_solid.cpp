#include "arch_solid.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "lattice_solid.h"

namespace gnomon::courtyard {
namespace {

int partsFor(double length, double edge) {
    return std::max(1, static_cast<int>(std::ceil(length / edge - 1e-9)));
}

// Lattice axis i runs along the paths (inner[i] to outer[i] is a radial step line), j from
// inner (0) to outer (radialParts), k along z.
Solid extrudeBetween(const std::vector<glm::dvec2>& inner, const std::vector<glm::dvec2>& outer,
                     double z0, double z1, double edge) {
    double radial = 0.0;
    for (std::size_t i = 0; i < inner.size(); ++i) {
        radial = std::max(radial, glm::length(outer[i] - inner[i]));
    }
    const int radialParts = partsFor(radial, edge);
    const Axis depth = subdivideAxis({z0, z1}, edge);
    LatticeSpec spec;
    spec.nx = static_cast<int>(inner.size()) - 1;
    spec.ny = radialParts;
    spec.nz = static_cast<int>(depth.interval.size());
    spec.occupied = [](int, int, int) { return true; };
    spec.point = [&](int i, int j, int k) {
        // Exact endpoints at j = 0 and j = radialParts, so the paths' corners are kept.
        const glm::dvec2 p = j == 0 ? inner[i]
                             : j == radialParts
                                 ? outer[i]
                                 : inner[i] + (outer[i] - inner[i]) * (double(j) / radialParts);
        return glm::dvec3(p.x, p.y, depth.coords[k]);
    };
    return latticeSolid(spec);
}

std::vector<glm::dvec2> arcPath(double radius, int parts) {
    std::vector<glm::dvec2> path;
    for (int i = 0; i <= parts; ++i) {
        const double a = std::numbers::pi * (1.0 - double(i) / parts);
        // Both ends exactly on y = 0 so the footings are flat.
        if (i == 0) {
            path.push_back({-radius, 0.0});
        } else if (i == parts) {
            path.push_back({radius, 0.0});
        } else {
            path.push_back({radius * std::cos(a), radius * std::sin(a)});
        }
    }
    return path;
}

// Parts along the arc: at most `edge` long, and at least 12 so the curve reads as round.
int arcParts(double radius, double edge) {
    return std::max(12, partsFor(std::numbers::pi * radius, edge));
}

}  // namespace

Solid halfAnnulusArch(double innerRadius, double outerRadius, double z0, double z1, double edge) {
    if (!(innerRadius > 0.0 && outerRadius > innerRadius)) {
        throw std::invalid_argument("half annulus: need 0 < inner < outer radius");
    }
    const int parts = arcParts(outerRadius, edge);
    return extrudeBetween(arcPath(innerRadius, parts), arcPath(outerRadius, parts), z0, z1, edge);
}

Solid spandrelArch(double innerRadius, double width, double height, double z0, double z1,
                   double edge) {
    const double hw = width / 2.0;
    if (!(innerRadius > 0.0 && innerRadius < hw && innerRadius < height)) {
        throw std::invalid_argument("spandrel arch: need 0 < inner radius < width/2, height");
    }
    // The outer path climbs the left side, crosses the top and descends the right side; its
    // parts are shared out by length, and each corner is a path point so the faces stay flat.
    const int parts = arcParts(innerRadius, edge);
    int side = std::max(1, static_cast<int>(std::lround(parts * height / (2 * height + width))));
    int top = parts - 2 * side;
    if (top < 1) {
        side = (parts - 1) / 2;
        top = parts - 2 * side;
    }
    std::vector<glm::dvec2> outer;
    for (int i = 0; i < side; ++i)
        outer.push_back({-hw, height * i / side});
    for (int i = 0; i < top; ++i)
        outer.push_back({-hw + width * i / top, height});
    for (int i = 0; i < side; ++i)
        outer.push_back({hw, height - height * i / side});
    outer.push_back({hw, 0.0});
    return extrudeBetween(arcPath(innerRadius, parts), outer, z0, z1, edge);
}

}  // namespace gnomon::courtyard
