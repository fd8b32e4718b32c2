#pragma once
// Arches: the region between two paths in the XY plane (an intrados and an extrados), filled by
// straight radial steps and extruded along Z — a deformed lattice block, hence closed.

#include "solid.h"

namespace gnomon::courtyard {

/// Half annulus centred on the origin, from angle pi to 0 over the top: inner and outer radius,
/// extruded from z0 to z1. Its two flat ends rest on y = 0.
Solid halfAnnulusArch(double innerRadius, double outerRadius, double z0, double z1, double edge);

/// An arch block of an arcade: the rectangle [-width/2, width/2] x [0, height] less the half
/// disc of `innerRadius` at the origin (innerRadius < width/2, < height), extruded from z0 to
/// z1. Side by side, such blocks make a wall pierced by round-headed openings; each rests on
/// two footings of width width/2 - innerRadius.
Solid spandrelArch(double innerRadius, double width, double height, double z0, double z1,
                   double edge);

}  // namespace gnomon::courtyard
