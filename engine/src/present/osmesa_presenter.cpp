// The headless presenter: an OSMesa OpenGL 3.3 core context (Mesa's llvmpipe) drawing into a
// buffer in memory, with the same GL code as the window (GlPresenter). Dear ImGui gets its
// display size and time step from here instead of a platform backend, and no input.

#include <cstdint>
#include <string>

#include <imgui.h>

#include "gl_presenter.h"
#include "osmesa_context.h"

namespace gnomon::engine {
namespace {

// Frames are rendered at fixed steps; the UI's own animations (cursor blink, fades) only need
// a plausible one.
constexpr float kUiTimeStep = 1.0f / 30.0f;
// Mesa's software framebuffers are limited to this on each side (OSMESA_MAX_WIDTH/HEIGHT).
constexpr std::uint32_t kMaxSize = 16384;

class OsmesaPresenter final : public GlPresenter {
public:
    static PresenterResult create(const PresenterOptions& options);

    ~OsmesaPresenter() override {
        if (context_ && context_->makeCurrent()) shutdownGl();
    }

    FramebufferSize framebufferSize() const override { return {width_, height_}; }
    bool shouldClose() const override { return false; }
    void beginFrame() override { input_ = InputState{}; }
    // Nothing to show; readPixels() waits for the drawing itself.
    void present() override {}

protected:
    void platformNewFrame() override {
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(static_cast<float>(width_), static_cast<float>(height_));
        io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
        io.DeltaTime = kUiTimeStep;
    }

private:
    PresenterSlot slot_;
    std::unique_ptr<OsmesaContext> context_;
    std::uint32_t width_ = 0, height_ = 0;
};

PresenterResult OsmesaPresenter::create(const PresenterOptions& options) {
    PresenterResult result;
    std::unique_ptr<OsmesaPresenter> presenter(new OsmesaPresenter());
    if (!presenter->slot_.held()) {
        result.status = PresenterStatus::kBusy;
        result.message = PresenterSlot::kBusyMessage;
        return result;
    }
    if (options.width == 0 || options.height == 0 || options.width > kMaxSize ||
        options.height > kMaxSize) {
        result.status = PresenterStatus::kContextFailed;
        result.message = "headless framebuffer " + std::to_string(options.width) + " x " +
                         std::to_string(options.height) + ": each side must be in 1.." +
                         std::to_string(kMaxSize);
        return result;
    }
    std::string error;
    presenter->context_ = OsmesaContext::create(options.width, options.height, error);
    if (!presenter->context_) {
        result.status = PresenterStatus::kContextFailed;
        result.message = error;
        return result;
    }
    presenter->width_ = options.width;
    presenter->height_ = options.height;
    error = presenter->initGl(OsmesaContext::procAddress(), options.ui, "headless (OSMesa)");
    if (!error.empty()) {
        result.status = PresenterStatus::kContextFailed;
        result.message = error;
        return result;
    }
    result.presenter = std::move(presenter);
    return result;
}

}  // namespace

PresenterResult createHeadlessPresenter(const PresenterOptions& options) {
    try {
        return OsmesaPresenter::create(options);
    } catch (const std::exception& e) {
        PresenterResult result;
        result.status = PresenterStatus::kContextFailed;
        result.message = std::string("headless presenter: ") + e.what();
        return result;
    }
}

}  // namespace gnomon::engine
