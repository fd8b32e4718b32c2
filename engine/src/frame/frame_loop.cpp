#include "gnomon/engine/frame_loop.h"

#include <chrono>

namespace gnomon::engine {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start, Clock::time_point end) {
    return std::chrono::duration<double, std::milli>(end - start).count();
}

}  // namespace

FrameLoop::FrameLoop(Scene& scene, JobSystem& jobs, const gnomon::Options& options)
    : scene_(scene), jobs_(jobs), shadows_(options) {}

gnomon::RenderResult FrameLoop::runFrame(double seconds, const gnomon::Camera& camera,
                                         std::span<const gnomon::Light> lights,
                                         const gnomon::FrameOutput& output, FrameTimings& timings) {
    timings = FrameTimings{};
    const Clock::time_point start = Clock::now();

    if (playAnimations) applyAnimations(scene_, seconds, animationWrap);
    const Clock::time_point animated = Clock::now();

    if (onUpdate) onUpdate(scene_, seconds);
    const Clock::time_point updated = Clock::now();

    // World matrices are part of posing the scene, so they count as flattening.
    scene_.computeWorldMatrices(worldMatrices_, traversal_);
    const Clock::time_point posed = Clock::now();
    skinned_.update(scene_, worldMatrices_, jobs_);
    const Clock::time_point skinned = Clock::now();
    world_.flatten(scene_, worldMatrices_, skinned_, jobs_);
    const Clock::time_point flattened = Clock::now();

    gnomon::FrameInput input;
    input.triangles = world_.view();
    input.camera = camera;
    input.lights = lights;
    gnomon::RenderResult result = shadows_.renderFrame(input, jobs_, output, &timings.module);
    const Clock::time_point shadowed = Clock::now();

    // A frame the module rejected has no defined pixels: nothing to write or present.
    if (onOutput && result.ok()) onOutput(output);
    const Clock::time_point end = Clock::now();

    timings.animateMs = millisecondsSince(start, animated);
    timings.updateMs = millisecondsSince(animated, updated);
    timings.skinMs = millisecondsSince(posed, skinned);
    timings.flattenMs = millisecondsSince(updated, posed) + millisecondsSince(skinned, flattened);
    timings.shadowsMs = millisecondsSince(flattened, shadowed);
    timings.outputMs = millisecondsSince(shadowed, end);
    timings.frameMs = millisecondsSince(start, end);
    return result;
}

}  // namespace gnomon::engine
