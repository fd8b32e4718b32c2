#include "gnomon_side.h"

#include <span>

namespace gnomon::bench {
namespace {

gnomon::Options optionsFor(gnomon::ShadowMode mode) {
    gnomon::Options o;  // the module's defaults: 64-pixel tiles, 200x200 cube faces (paper 5.2)
    o.shadows = mode;
    return o;
}

}  // namespace

GnomonSide::GnomonSide(const BenchScene& scene, engine::JobSystem& jobs)
    : scene_(scene),
      jobs_(jobs),
      eyeOnly_(optionsFor(gnomon::ShadowMode::kOff)),
      hard_(optionsFor(gnomon::ShadowMode::kHard)) {
    images_.resize(scene.camera.width, scene.camera.height);
}

bool GnomonSide::renderFrame(Mode mode, PhaseTimes& times, std::string& error) {
    gnomon::FrameInput input;
    input.triangles = scene_.input();
    input.camera = scene_.camera;
    input.lights = std::span<const gnomon::Light>(&scene_.light, 1);
    gnomon::FrameStats stats;
    gnomon::ShadowSystem& system = mode == Mode::kEye ? eyeOnly_ : hard_;
    const gnomon::RenderResult result = system.renderFrame(input, jobs_, images_.output(), &stats);
    if (!result.ok()) {
        error = "gnomon: " + result.message;
        return false;
    }
    times.buildMs = stats.buildMs;
    times.eyeMs = stats.eyeMs;
    times.shadowMs = stats.shadowMs;
    times.shadeMs = stats.shadeMs;
    times.frameMs = stats.totalMs;
    times.eyeRays = stats.eyeRays;
    // With shadows off the module still classifies facing per pixel; only hard mode traces.
    times.shadowRays = mode == Mode::kHard ? stats.shadowQueries : 0;
    return true;
}

}  // namespace gnomon::bench
