#pragma once
// The posed scene flattened into one world-space triangle array (what the module traces).

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "gnomon/engine/job_system.h"
#include "gnomon/engine/scene.h"
#include "gnomon/engine/skin.h"
#include "gnomon/triangle_input.h"

namespace gnomon::engine {

/// Owns the flattened arrays: two sets, written in turn, each reused every other frame (grown,
/// never shrunk).
class WorldTriangles {
public:
    /// Writes every mesh instance's triangles, transformed by its node's world matrix (normals
    /// by the inverse transpose), in node order then index order — deterministic. Runs in
    /// parallel over triangles. If any instanced mesh has normals, every triangle gets them
    /// (the geometric normal for meshes without); if none has, view().normals is null.
    /// Likewise colours: white for meshes without, view().colors null when no mesh has any.
    /// A mirroring transform (det < 0) swaps two corners so front faces stay counter-clockwise.
    /// Alpha masks: if any instanced mesh has an alpha-tested triangle, every triangle gets its
    /// mask index (kOpaque for opaque ones, and for an index past Scene::alphaMasks or to an
    /// AlphaImage whose pixels do not fill width x height) and three
    /// texture coordinates (zeros for meshes without); otherwise view().uvs and .alphaMask are
    /// null and .alphaMasks empty, so opaque scenes carry nothing extra.
    /// Skinned instances (isSkinnedInstance) come out deformed by their joints, skinned first
    /// by a SkinnedMeshes this object owns.
    void flatten(const Scene& scene, const std::vector<glm::mat4>& worldMatrices, JobSystem& jobs);
    /// The same with skinned instances taken from `skinned`, which must have been updated for
    /// this scene and these world matrices (so a caller can time skinning on its own).
    void flatten(const Scene& scene, const std::vector<glm::mat4>& worldMatrices,
                 const SkinnedMeshes& skinned, JobSystem& jobs);

    /// Valid until the next flatten(). alphaMasks point into the Scene's AlphaImage pixels: the
    /// Scene given to flatten() must outlive the view and keep its alphaMasks unchanged.
    gnomon::TriangleInput view() const;
    std::size_t count() const { return arrays_[current_].flags.size(); }

private:
    /// What one flatten() writes. Two sets in turn: the module reads a frame's triangles from
    /// every worker, so the next frame's stores into the same lines waited for the other cores'
    /// copies to be invalidated; written every other frame, the lines have left those cores'
    /// caches. Courtyard 1920x1200, 2 threads, 11 interleaved rounds: flatten 1.13 -> 0.97 ms
    /// (1 thread: unchanged), for 8.6 MB more.
    struct Arrays {
        std::vector<glm::vec3> positions, normals, colors;
        std::vector<std::uint8_t> flags;
        std::vector<glm::vec2> uvs;
        std::vector<std::uint16_t> alphaMask;
    };
    Arrays arrays_[2];
    unsigned current_ = 0;
    std::vector<gnomon::AlphaMask> masks_;
    bool hasNormals_ = false;
    struct Instance {
        int mesh;
        int node;
        std::size_t firstTriangle;
    };
    std::vector<Instance> instances_;
    NodeTraversalScratch traversal_;
    SkinnedMeshes skinned_;
};

}  // namespace gnomon::engine
