#include "headless_frame.h"

#include <gtest/gtest.h>

#include "gnomon/engine/frame_loop.h"
#include "gnomon/engine/job_system.h"

namespace gnomon::screenshot {

namespace {

// Buffers filled with values the module never writes, so a pixel it skipped shows.
FrameOutput allocate(TracedFrame& f, const Camera& camera, std::size_t lights) {
    f.width = camera.width;
    f.height = camera.height;
    const std::size_t n = std::size_t(f.width) * f.height;
    f.color.assign(4 * n, 0);
    f.depth.assign(n, -1.0f);
    f.masks.assign(lights * n, 77);
    f.ids.assign(n, 0xdeadbeefu);
    FrameOutput out;
    out.color = f.color.data();
    out.depth = f.depth.data();
    out.masks = lights == 0 ? nullptr : f.masks.data();
    out.triangleIds = f.ids.data();
    return out;
}

}  // namespace

TracedFrame traceFrame(engine::Scene& scene, const Camera& camera, std::span<const Light> lights,
                       const Options& options, std::uint32_t threads) {
    TracedFrame f;
    const FrameOutput out = allocate(f, camera, lights.size());
    engine::JobSystem jobs(threads);
    engine::FrameLoop loop(scene, jobs, options);
    engine::FrameTimings timings;
    f.result = loop.runFrame(0.0, camera, lights, out, timings);
    EXPECT_TRUE(f.result.ok()) << f.result.message;
    return f;
}

TracedFrame traceTriangles(const TriangleInput& triangles, const Camera& camera,
                           std::span<const Light> lights, const Options& options,
                           std::uint32_t threads) {
    TracedFrame f;
    const FrameOutput out = allocate(f, camera, lights.size());
    engine::JobSystem jobs(threads);
    ShadowSystem system(options);
    FrameInput input;
    input.triangles = triangles;
    input.camera = camera;
    input.lights = lights;
    f.result = system.renderFrame(input, jobs, out);
    EXPECT_TRUE(f.result.ok()) << f.result.message;
    return f;
}

std::unique_ptr<engine::Presenter> headlessPresenter(std::uint32_t width, std::uint32_t height,
                                                     bool ui) {
    engine::PresenterOptions options;
    options.width = width;
    options.height = height;
    options.ui = ui;
    engine::PresenterResult made = engine::createHeadlessPresenter(options);
    EXPECT_EQ(made.status, engine::PresenterStatus::kOk) << made.message;
    return std::move(made.presenter);
}

Image readBack(engine::Presenter& presenter) {
    Image image;
    engine::FramebufferSize size;
    presenter.readPixels(image.rgba, size);
    image.width = size.width;
    image.height = size.height;
    return image;
}

Image compose(engine::Presenter& presenter, const std::uint8_t* rgba, std::uint32_t width,
              std::uint32_t height, const std::function<void()>& ui) {
    presenter.beginFrame();
    EXPECT_TRUE(presenter.uploadImage(rgba, width, height));
    if (ui) presenter.drawUi(ui);
    presenter.endFrame();
    Image image = readBack(presenter);
    presenter.present();
    return image;
}

Image present(const std::uint8_t* rgba, std::uint32_t width, std::uint32_t height) {
    std::unique_ptr<engine::Presenter> presenter = headlessPresenter(width, height, false);
    if (!presenter) return {};
    return compose(*presenter, rgba, width, height);
}

}  // namespace gnomon::screenshot
