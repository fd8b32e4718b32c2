#pragma once
// The module's one stateful object. It owns the per-frame grids and scratch, reused from
// frame to frame, and the tone-mapping range carried from the previous frame (paper 5.1).

#include <cstddef>
#include <memory>
#include <span>
#include <string>

#include "gnomon/camera.h"
#include "gnomon/frame_output.h"
#include "gnomon/hybrid.h"
#include "gnomon/light.h"
#include "gnomon/mesh_input.h"
#include "gnomon/options.h"
#include "gnomon/task_scheduler.h"
#include "gnomon/triangle_input.h"

namespace gnomon {

enum class Status {
    kOk,
    kInvalidArgument,  ///< the frame could not be rendered; message says which field
    kOutOfMemory,      ///< a grid or scratch buffer could not be allocated
};

/// Result of a frame: status plus a human-readable message (empty when nothing to say).
struct RenderResult {
    Status status = Status::kOk;
    std::string message;
    bool ok() const { return status == Status::kOk; }
};

/// Everything one frame is traced from. The frame's triangles are `triangles` followed by
/// every mesh's, in order; triangle ids in the outputs number them so.
struct FrameInput {
    TriangleInput triangles;  ///< world-space triangles (may be empty)
    Camera camera;
    std::span<const Light> lights;
    std::span<const MeshInput> meshes;  ///< engine meshes, gathered by the module
};

namespace detail {
class ShadowSystemImpl;
}

/// Builds the eye grid and one grid per light from the frame's triangles, traces eye and
/// shadow rays tile by tile and writes the requested outputs. Not thread-safe: one frame at a
/// time per object; use several objects for several views.
class ShadowSystem {
public:
    explicit ShadowSystem(const Options& options = {});
    ~ShadowSystem();
    ShadowSystem(ShadowSystem&&) noexcept;
    ShadowSystem& operator=(ShadowSystem&&) noexcept;

    /// Current options (after clamping).
    const Options& options() const;
    /// Replaces the options; takes effect on the next frame.
    void setOptions(const Options& options);

    /// Renders one frame. Every parallel step goes through `scheduler`; nothing is left
    /// running on return. Never throws. `*stats` is written only when the frame succeeds; its
    /// spans point into this system and last until its next frame (FrameStats::lights).
    RenderResult renderFrame(const FrameInput& input, TaskScheduler& scheduler,
                             const FrameOutput& output, FrameStats* stats = nullptr) noexcept;

    /// Hybrid mode (gnomon/hybrid.h): shadow masks for the engine's own depth buffer. Builds
    /// the light grids from the triangles, reconstructs each pixel's world point from its depth
    /// and traces one shadow ray per surface pixel and light; no eye rays, no shading. The
    /// statistics count the shadow queries as renderFrame's do; eyeMs is the time spent reading
    /// the depth (and normals) back into points. Same threading and error rules as
    /// renderFrame; shares its grids and scratch, so alternating the two allocates nothing
    /// once both have run.
    RenderResult renderShadowMasks(const HybridInput& input, TaskScheduler& scheduler,
                                   const HybridOutput& output,
                                   FrameStats* stats = nullptr) noexcept;

    /// Forgets the previous frame's tone-mapping range (the next frame uses the analytic one).
    void resetHistory();

    /// Internal access for tests and debug views (gnomon::detail types, not a stable API).
    const detail::ShadowSystemImpl& impl() const { return *impl_; }

private:
    std::unique_ptr<detail::ShadowSystemImpl> impl_;
};

}  // namespace gnomon
