#pragma once
// The tracing side of the walkthrough: the job system, the frame loop over the scene (playing
// its glTF animations) and the output buffers, sized to whatever the presenter shows. The worker
// count can change between frames: the pool is rebuilt (a JobSystem's threads are fixed for its
// lifetime), and the frame loop with it, so the next frame's tone-mapping range starts afresh.

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "debug_view.h"
#include "gnomon/engine/frame_loop.h"
#include "gnomon/engine/job_system.h"
#include "gnomon/engine/scene.h"

namespace gnomon::walkthrough {

class TraceSession {
public:
    TraceSession(engine::Scene& scene, std::uint32_t threads, const gnomon::Options& options,
                 std::function<void(engine::Scene&, double)> onUpdate);

    /// Rebuilds the job system with `threads` (1 or more) and the frame loop on it.
    void setThreads(std::uint32_t threads);
    std::uint32_t threads() const { return jobs_->workerCount(); }
    void setOptions(const gnomon::Options& options);
    /// Traces `scene` from the next frame on (it must outlive the session or the next
    /// setScene): the frame loop is rebuilt over it, with the same workers and options, so its
    /// caches and tone-mapping range start afresh. Nothing of the previous scene is kept.
    void setScene(engine::Scene& scene);
    /// In effect (after the module's clamping).
    const gnomon::Options& options() const { return loop_->shadowSystem().options(); }

    /// Traces one frame of camera.width x camera.height pixels and makes the image for `view`
    /// (for the per-light views, perLightView(), those of enabled light `maskLight`, clamped to
    /// the lights given).
    gnomon::RenderResult render(double seconds, const gnomon::Camera& camera,
                                std::span<const gnomon::Light> lights, DebugView view,
                                std::size_t maskLight, engine::FrameTimings& timings);

    /// The last frame's image to show, RGBA8, width() x height().
    const std::uint8_t* image() const { return shown_; }
    std::uint32_t width() const { return width_; }
    std::uint32_t height() const { return height_; }
    /// The heat views' largest count in the last frame (the legend's top; 0 for other views).
    std::uint32_t heatTop() const { return heatTop_; }
    std::size_t triangleCount() const { return loop_->triangleCount(); }
    std::size_t animationCount() const { return scene_->animations.size(); }
    /// Skinned mesh instances deformed in the last frame.
    std::size_t skinnedCount() const { return loop_->skinnedMeshes().instanceCount(); }

private:
    void makeLoop(const gnomon::Options& options);

    engine::Scene* scene_;
    std::function<void(engine::Scene&, double)> onUpdate_;
    std::unique_ptr<engine::JobSystem> jobs_;
    std::unique_ptr<engine::FrameLoop> loop_;
    std::vector<std::uint8_t> color_, masks_, debug_, kinds_;
    std::vector<std::uint16_t> cellRefs_;
    std::vector<float> depth_;
    std::vector<std::uint32_t> triangleIds_;
    const std::uint8_t* shown_ = nullptr;
    std::uint32_t width_ = 0, height_ = 0, heatTop_ = 0;
};

}  // namespace gnomon::walkthrough
