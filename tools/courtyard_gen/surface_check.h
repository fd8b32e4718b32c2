#pragma once
// Checks every emitted mesh, open or closed, for sound triangles and attribute arrays.

#include "closure_check.h"
#include "render_mesh.h"

namespace gnomon::courtyard {

/// Indices in range; no triangle with two corners at the same float position or with zero
/// area; normals and colours (and uvs, joints, weights where present) one per position; unit
/// skin weights. Fills ok/error and the edge-length statistics (components stays 0: open
/// surfaces are not split into pieces).
ClosureReport checkSurface(const RenderMesh& mesh);

}  // namespace gnomon::courtyard
