#pragma once
// The posed scene flattened into one world-space triangle array (what the module traces).

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "gnomon/engine/job_system.h"
#include "gnomon/engine/scene.h"
#include "gnomon/triangle_input.h"

namespace gnomon::engine {

/// Owns the flattened arrays; buffers are reused across frames (grown, never shrunk).
class WorldTriangles {
public:
    /// Writes every mesh instance's triangles, transformed by its node's world matrix (normals
    /// by the inverse transpose), in node order then index order — deterministic. Runs in
    /// parallel over triangles. If any instanced mesh has normals, every triangle gets them
    /// (the geometric normal for meshes without); if none has, view().normals is null.
    /// Likewise colours: white for meshes without, view().colors null when no mesh has any.
    /// A mirroring transform (det < 0) swaps two corners so front faces stay counter-clockwise.
    void flatten(const Scene& scene, const std::vector<glm::mat4>& worldMatrices, JobSystem& jobs);

    gnomon::TriangleInput view() const;
    std::size_t count() const { return flags_.size(); }

private:
    std::vector<glm::vec3> positions_, normals_, colors_;
    std::vector<std::uint8_t> flags_;
    bool hasNormals_ = false;
    struct Instance {
        int mesh;
        int node;
        std::size_t firstTriangle;
    };
    std::vector<Instance> instances_;
    NodeTraversalScratch traversal_;
};

}  // namespace gnomon::engine
