#pragma once
// One frame of the host engine: animate -> update -> skin and flatten posed meshes (parallel) ->
// shadow module -> output, with a timer per phase.

#include <functional>
#include <span>
#include <vector>

#include "gnomon/engine/animation.h"
#include "gnomon/engine/job_system.h"
#include "gnomon/engine/scene.h"
#include "gnomon/engine/skin.h"
#include "gnomon/engine/world_triangles.h"
#include "gnomon/shadow_system.h"

namespace gnomon::engine {

struct FrameTimings {
    double animateMs = 0.0;  ///< glTF animations sampled into the nodes (playAnimations)
    double updateMs = 0.0;
    double skinMs = 0.0;  ///< joint matrices and skinned vertices (SkinnedMeshes::update)
    double flattenMs = 0.0;
    double shadowsMs = 0.0;  ///< the whole ShadowSystem::renderFrame call
    double outputMs = 0.0;
    double frameMs = 0.0;
    gnomon::FrameStats module;  ///< the module's own breakdown
};

class FrameLoop {
public:
    FrameLoop(Scene& scene, JobSystem& jobs, const gnomon::Options& options = {});

    /// Plays scene.animations at each frame's time, first in the frame (before onUpdate, so
    /// the host's hook may still override a node), each animation wrapped on its own
    /// duration. Off by default: a still render shows the scene as loaded.
    bool playAnimations = false;
    AnimationWrap animationWrap = AnimationWrap::kLoop;
    /// Update hook, called each frame (after the animations) with the frame's time in seconds.
    std::function<void(Scene&, double seconds)> onUpdate;
    /// Output hook, called last each frame (write files, present); skipped when the module
    /// rejects the frame, whose buffers then hold nothing defined.
    std::function<void(const gnomon::FrameOutput&)> onOutput;

    /// Runs one frame. Returns the module's result; timings of the frame in `timings`.
    gnomon::RenderResult runFrame(double seconds, const gnomon::Camera& camera,
                                  std::span<const gnomon::Light> lights,
                                  const gnomon::FrameOutput& output, FrameTimings& timings);

    std::size_t triangleCount() const { return world_.count(); }
    gnomon::ShadowSystem& shadowSystem() { return shadows_; }
    const WorldTriangles& worldTriangles() const { return world_; }
    const SkinnedMeshes& skinnedMeshes() const { return skinned_; }

private:
    Scene& scene_;
    JobSystem& jobs_;
    gnomon::ShadowSystem shadows_;
    SkinnedMeshes skinned_;
    WorldTriangles world_;
    std::vector<glm::mat4> worldMatrices_;
    NodeTraversalScratch traversal_;
};

}  // namespace gnomon::engine
