#pragma once
// Solids of revolution about the +Y axis: column shafts, barrels, bowls, spheres, basin rings.

#include <vector>

#include <glm/vec2.hpp>

#include "solid.h"

namespace gnomon::courtyard {

/// A profile in (radius, height) revolved about the Y axis.
struct LatheProfile {
    /// Either an open path whose first and last points lie on the axis (radius exactly 0, all
    /// others > 0; sphere topology), or, with `closedLoop`, a loop with every radius > 0 (torus
    /// topology, e.g. a basin ring). Either direction of travel.
    std::vector<glm::dvec2> points;
    bool closedLoop = false;
};

/// Each profile segment is cut into parts no longer than `edge`. The widest ring gets
/// max(minSegments, 2 pi r / edge) segments (a multiple of 4); rings at half the radius get
/// half as many and so on, so that triangles keep a similar size towards the axis. Rings with
/// different counts are joined by a strip that merges both by angle (no T-junctions).
Solid latheSolid(const LatheProfile& profile, double edge, int minSegments);

/// Conveniences built on latheSolid.
Solid cylinderSolid(double radius, double y0, double y1, double edge, int minSegments);
Solid sphereSolid(double radius, double edge, int minSegments);

}  // namespace gnomon::courtyard
