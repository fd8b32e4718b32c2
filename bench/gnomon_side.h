#pragma once
// Gnomon's side: gnomon::ShadowSystem driven by the engine's JobSystem on the flattened scene,
// one ShadowSystem per mode so each keeps its own steady-state grids and scratch.

#include <span>
#include <string>

#include "frame_images.h"
#include "gnomon/engine/job_system.h"
#include "gnomon/shadow_system.h"
#include "phase_times.h"
#include "scenes.h"

namespace gnomon::bench {

class GnomonSide {
public:
    /// `options` (shadows set per mode) and `lights` (empty: the scene's one light; else the
    /// caller keeps them alive) default to what the comparison with the other sides uses.
    GnomonSide(const BenchScene& scene, engine::JobSystem& jobs,
               const gnomon::Options& options = {}, std::span<const gnomon::Light> lights = {});

    /// Renders one frame; false with `error` set if the module rejects it.
    bool renderFrame(Mode mode, PhaseTimes& times, std::string& error);
    const FrameImages& images() const { return images_; }
    /// The last frame's statistics; its spans are valid until the next frame.
    const gnomon::FrameStats& lastStats() const { return stats_; }

private:
    const BenchScene& scene_;
    engine::JobSystem& jobs_;
    std::span<const gnomon::Light> lights_;
    gnomon::ShadowSystem eyeOnly_;
    gnomon::ShadowSystem hard_;
    FrameImages images_;
    gnomon::FrameStats stats_;
};

}  // namespace gnomon::bench
