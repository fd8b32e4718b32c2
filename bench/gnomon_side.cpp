#include "gnomon_side.h"

namespace gnomon::bench {
namespace {

gnomon::Options withMode(gnomon::Options o, gnomon::ShadowMode mode) {
    o.shadows = mode;  // by default the module's (gnomon/options.h, chosen by --sweep-defaults)
    return o;
}

}  // namespace

GnomonSide::GnomonSide(const BenchScene& scene, engine::JobSystem& jobs,
                       const gnomon::Options& options, std::span<const gnomon::Light> lights)
    : scene_(scene),
      jobs_(jobs),
      lights_(lights.empty() ? std::span<const gnomon::Light>(&scene.light, 1) : lights),
      eyeOnly_(withMode(options, gnomon::ShadowMode::kOff)),
      hard_(withMode(options, gnomon::ShadowMode::kHard)) {
    images_.resize(scene.camera.width, scene.camera.height, std::uint32_t(lights_.size()));
}

bool GnomonSide::renderFrame(Mode mode, PhaseTimes& times, std::string& error) {
    gnomon::FrameInput input;
    input.triangles = scene_.input();
    input.camera = scene_.camera;
    input.lights = lights_;
    stats_ = {};
    gnomon::ShadowSystem& system = mode == Mode::kEye ? eyeOnly_ : hard_;
    const gnomon::FrameOutput output =
        mode == Mode::kEye ? images_.visibilityOutput() : images_.output();
    const gnomon::RenderResult result = system.renderFrame(input, jobs_, output, &stats_);
    if (!result.ok()) {
        error = "gnomon: " + result.message;
        return false;
    }
    times.buildMs = stats_.buildMs;
    times.eyeMs = stats_.eyeMs;
    times.shadowMs = stats_.shadowMs;
    times.shadeMs = stats_.shadeMs;
    times.frameMs = stats_.totalMs;
    times.eyeRays = stats_.eyeRays;
    // Eye-only frames are visibility frames: no shadow query, no shading (frame_images.h).
    times.shadowRays = mode == Mode::kHard ? stats_.shadowQueries : 0;
    return true;
}

}  // namespace gnomon::bench
