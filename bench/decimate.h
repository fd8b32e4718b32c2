#pragma once
// Triangle-count scaling (paper Table 1's Bunny-69k ... Bunny-1k) by mesh simplification.

#include <cstddef>

#include "gnomon/engine/scene.h"

namespace gnomon::bench {

struct DecimateResult {
    std::size_t triangles = 0;  ///< triangles left in the mesh
    bool sloppy = false;        ///< meshopt_simplify stalled above the target; finished sloppily
};

/// Simplifies `mesh` in place towards `targetTriangles` with meshoptimizer: vertices are welded
/// by position first (so attribute seams do not pin edges), then meshopt_simplify collapses
/// edges with no error limit; if that stalls more than 10% above the target (topology it will
/// not collapse), meshopt_simplifySloppy finishes the job. Normals and colours are dropped: the
/// decimated mesh is shaded with geometric normals. The closed flag is kept only if the result
/// is still edge-manifold.
DecimateResult decimateMesh(engine::Mesh& mesh, std::size_t targetTriangles);

}  // namespace gnomon::bench
