#pragma once
// Verifies that an emitted mesh is closed and faces outward, the way the engine will see it.

#include <cstddef>
#include <string>
#include <vector>

#include "render_mesh.h"

namespace gnomon::courtyard {

struct ClosureReport {
    bool ok = false;
    std::string error;  ///< first failure, naming the triangle or edge; empty when ok
    std::size_t weldedVertices = 0;
    std::size_t components = 0;    ///< connected closed surfaces
    std::size_t parityTested = 0;  ///< triangles whose outward side was tested by ray parity
    double minEdge = 0.0, maxEdge = 0.0, meanEdge = 0.0;  ///< triangle edge lengths, metres
};

/// Checks, after welding vertices by exact float position (as gnomon::isEdgeManifold does):
///  - no triangle has two welded corners in common or zero area;
///  - every directed edge is used by exactly one triangle and its reverse by exactly one other
///    (closed, edge-manifold, consistently oriented, hence no T-junctions);
///  - every connected component encloses positive volume, and points just off sampled
///    triangles (up to `paritySamples` per component, spread evenly; all when fewer) lie
///    outside the component on the normal's side and inside on the other, by ray-crossing
///    parity. With consistent orientation one outward triangle implies all are, so the sample
///    is a cross-check of the volume sign, not a substitute for it.
ClosureReport checkClosure(const RenderMesh& mesh, std::size_t paritySamples = 1024);

}  // namespace gnomon::courtyard
