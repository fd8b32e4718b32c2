#pragma once
// One frame of the host engine: update -> flatten posed meshes (parallel) -> shadow module ->
// output, with a timer per phase.

#include <functional>
#include <span>
#include <vector>

#include "gnomon/engine/job_system.h"
#include "gnomon/engine/scene.h"
#include "gnomon/engine/world_triangles.h"
#include "gnomon/shadow_system.h"

namespace gnomon::engine {

struct FrameTimings {
    double updateMs = 0.0;
    double flattenMs = 0.0;
    double shadowsMs = 0.0;  ///< the whole ShadowSystem::renderFrame call
    double outputMs = 0.0;
    double frameMs = 0.0;
    gnomon::FrameStats module;  ///< the module's own breakdown
};

class FrameLoop {
public:
    FrameLoop(Scene& scene, JobSystem& jobs, const gnomon::Options& options = {});

    /// Update hook, called first each frame with the frame's time in seconds (animation later).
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

private:
    Scene& scene_;
    JobSystem& jobs_;
    gnomon::ShadowSystem shadows_;
    WorldTriangles world_;
    std::vector<glm::mat4> worldMatrices_;
    NodeTraversalScratch traversal_;
};

}  // namespace gnomon::engine
