#pragma once
// What the window and headless presenters share once their context is current: the GL function
// table, the image renderer, and Dear ImGui with its OpenGL 3 backend. A subclass makes the
// context, then calls initGl(); its destructor calls shutdownGl() while the context is still
// current, then destroys the context.

#include <atomic>
#include <memory>
#include <string>

#include "gl_api.h"
#include "gl_image_renderer.h"
#include "gnomon/engine/presenter.h"

struct ImGuiContext;

namespace gnomon::engine {

/// One presenter at a time per process: the GL table and Dear ImGui's backend are global.
class PresenterSlot {
public:
    PresenterSlot() : held_(!alive().exchange(true)) {}
    ~PresenterSlot() {
        if (held_) alive().store(false);
    }
    PresenterSlot(const PresenterSlot&) = delete;
    PresenterSlot& operator=(const PresenterSlot&) = delete;
    bool held() const { return held_; }
    static constexpr const char* kBusyMessage =
        "another presenter is already open in this process (only one at a time)";

private:
    static std::atomic<bool>& alive();
    bool held_;
};

class GlPresenter : public Presenter {
public:
    ~GlPresenter() override;

    std::string description() const override { return description_; }
    const InputState& input() const override { return input_; }
    bool uploadImage(const std::uint8_t* rgba, std::uint32_t width, std::uint32_t height) override;
    void drawUi(const std::function<void()>& build) override;
    void endFrame() override;
    void readPixels(std::vector<std::uint8_t>& rgba, FramebufferSize& size) override;

protected:
    GlPresenter() = default;

    /// Loads the GL table through `getProc`, checks for GL 3.3, makes the image renderer and,
    /// if `ui`, the Dear ImGui context and its OpenGL 3 backend. `platform` starts
    /// description(). Returns "" or one line.
    std::string initGl(gl::GetProcAddress getProc, bool ui, const std::string& platform);
    /// Releases everything initGl() made; the context must be current. Idempotent.
    void shutdownGl();

    /// The platform half of a Dear ImGui frame (display size, time step, input), called with
    /// this presenter's ImGui context current, before ImGui::NewFrame().
    virtual void platformNewFrame() = 0;
    /// After the ImGui context exists (initGl with ui), before the OpenGL 3 backend starts:
    /// the window installs its GLFW backend here. Returns "" or one line.
    virtual std::string initPlatformUi() { return {}; }
    virtual void shutdownPlatformUi() {}

    ImGuiContext* imgui() const { return imgui_; }

    InputState input_;

private:
    ImGuiContext* imgui_ = nullptr;
    bool platformUi_ = false, rendererUi_ = false;
    bool uiPending_ = false;  // drawUi() ran since the last endFrame()
    std::unique_ptr<GlImageRenderer> renderer_;
    std::string description_;
};

}  // namespace gnomon::engine
