#pragma once
// Gnomon's side: gnomon::ShadowSystem driven by the engine's JobSystem on the flattened scene,
// one ShadowSystem per mode so each keeps its own steady-state grids and scratch.

#include <string>

#include "frame_images.h"
#include "gnomon/engine/job_system.h"
#include "gnomon/shadow_system.h"
#include "phase_times.h"
#include "scenes.h"

namespace gnomon::bench {

class GnomonSide {
public:
    GnomonSide(const BenchScene& scene, engine::JobSystem& jobs);

    /// Renders one frame; false with `error` set if the module rejects it.
    bool renderFrame(Mode mode, PhaseTimes& times, std::string& error);
    const FrameImages& images() const { return images_; }

private:
    const BenchScene& scene_;
    engine::JobSystem& jobs_;
    gnomon::ShadowSystem eyeOnly_;
    gnomon::ShadowSystem hard_;
    FrameImages images_;
};

}  // namespace gnomon::bench
