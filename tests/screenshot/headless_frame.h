#pragma once
// The two halves of a screenshot: tracing a frame with the host engine (FrameLoop, every
// output buffer kept for the cases' own checks) and composing an image through the headless
// OSMesa presenter, the window's GL code, then reading it back.

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "gnomon/camera.h"
#include "gnomon/engine/presenter.h"
#include "gnomon/engine/scene.h"
#include "gnomon/light.h"
#include "gnomon/options.h"
#include "gnomon/shadow_system.h"
#include "gnomon/triangle_input.h"
#include "golden_image.h"

namespace gnomon::screenshot {

/// Everything one FrameLoop frame wrote, row 0 at the top.
struct TracedFrame {
    RenderResult result;
    std::uint32_t width = 0, height = 0;
    std::vector<std::uint8_t> color;  ///< RGBA8
    std::vector<float> depth;
    std::vector<std::uint8_t> masks;  ///< light i at offset i * width * height
    std::vector<std::uint32_t> ids;
    std::uint8_t mask(std::size_t light, std::uint32_t x, std::uint32_t y) const {
        return masks[light * std::size_t(width) * height + std::size_t(y) * width + x];
    }
    std::size_t index(std::uint32_t x, std::uint32_t y) const { return std::size_t(y) * width + x; }
};

/// One frame of `scene` at time 0 on a fresh JobSystem of `threads` workers (so the
/// tone-mapping range is the first frame's, as in a fresh run of the demo).
TracedFrame traceFrame(engine::Scene& scene, const Camera& camera, std::span<const Light> lights,
                       const Options& options, std::uint32_t threads = 2);

/// The same straight through a ShadowSystem, for input the host engine cannot express yet
/// (alpha-tested triangles).
TracedFrame traceTriangles(const TriangleInput& triangles, const Camera& camera,
                           std::span<const Light> lights, const Options& options,
                           std::uint32_t threads = 2);

/// A headless presenter of width x height; fails the test (returns null) if OSMesa cannot
/// make one.
std::unique_ptr<engine::Presenter> headlessPresenter(std::uint32_t width, std::uint32_t height,
                                                     bool ui);

/// What the presenter's last endFrame() drew.
Image readBack(engine::Presenter& presenter);

/// One frame on `presenter`, in the demo's order: upload the image, draw the UI (if `ui`),
/// compose, read back, present.
Image compose(engine::Presenter& presenter, const std::uint8_t* rgba, std::uint32_t width,
              std::uint32_t height, const std::function<void()>& ui = {});

/// A traced image through a fresh presenter of its own size, without UI.
Image present(const std::uint8_t* rgba, std::uint32_t width, std::uint32_t height);
inline Image present(const TracedFrame& frame) {
    return present(frame.color.data(), frame.width, frame.height);
}

}  // namespace gnomon::screenshot
