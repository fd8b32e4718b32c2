// The window presenter: GLFW window with an OpenGL 3.3 core context, Dear ImGui's GLFW backend
// for the UI's input and the shared GL code (GlPresenter) for everything drawn.

#include <algorithm>
#include <array>
#include <cstdlib>
#include <string>

#include "gl_presenter.h"  // before GLFW: the GL declarations come from glcorearb.h only
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "backends/imgui_impl_glfw.h"

namespace gnomon::engine {
namespace {

// GLFW reports errors through a callback without a user pointer; GLFW is used from the main
// thread only, so one string holds the latest message.
std::string& lastGlfwError() {
    static std::string message;
    return message;
}

void onGlfwError(int code, const char* description) {
    lastGlfwError() = description != nullptr ? description : "GLFW error " + std::to_string(code);
}

std::string glfwErrorOr(const std::string& fallback) {
    return lastGlfwError().empty() ? fallback : lastGlfwError();
}

// Indexed by gnomon::engine::Key.
constexpr std::array<int, kKeyCount> kGlfwKeys = {
    GLFW_KEY_W,          GLFW_KEY_A,     GLFW_KEY_S, GLFW_KEY_D,      GLFW_KEY_Q, GLFW_KEY_E,
    GLFW_KEY_LEFT_SHIFT, GLFW_KEY_SPACE, GLFW_KEY_P, GLFW_KEY_ESCAPE, GLFW_KEY_F1};

gl::Proc toProc(GLFWglproc proc) {
    return reinterpret_cast<gl::Proc>(proc);
}

class GlfwPresenter final : public GlPresenter {
public:
    static PresenterResult create(const PresenterOptions& options);

    ~GlfwPresenter() override {
        if (window_ != nullptr) {
            glfwMakeContextCurrent(window_);
            shutdownGl();
            glfwDestroyWindow(window_);
        }
        if (initialised_) glfwTerminate();
    }

    FramebufferSize framebufferSize() const override {
        int width = 0, height = 0;
        glfwGetFramebufferSize(window_, &width, &height);
        return {static_cast<std::uint32_t>(std::max(width, 0)),
                static_cast<std::uint32_t>(std::max(height, 0))};
    }

    bool shouldClose() const override { return glfwWindowShouldClose(window_) != 0; }

    void beginFrame() override {
        pressed_ = {};
        anyKeyPressed_ = false;
        scroll_ = 0.0;
        glfwPollEvents();

        InputState state;
        for (std::size_t i = 0; i < kKeyCount; ++i) {
            state.down[i] = glfwGetKey(window_, kGlfwKeys[i]) == GLFW_PRESS;
        }
        const std::size_t shift = static_cast<std::size_t>(Key::kShift);
        state.down[shift] =
            state.down[shift] || glfwGetKey(window_, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
        state.pressed = pressed_;
        state.anyKeyPressed = anyKeyPressed_;
        state.scroll = static_cast<float>(scroll_);
        state.rightButton = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;

        double x = 0.0, y = 0.0;
        glfwGetCursorPos(window_, &x, &y);
        int windowWidth = 1;
        glfwGetWindowSize(window_, &windowWidth, nullptr);
        const FramebufferSize size = framebufferSize();
        // Cursor positions are in screen coordinates; the camera wants framebuffer pixels.
        const double scale = windowWidth > 0 ? double(size.width) / windowWidth : 1.0;
        if (haveCursor_) {
            state.mouseDelta = glm::vec2(static_cast<float>((x - cursorX_) * scale),
                                         static_cast<float>((y - cursorY_) * scale));
        }
        cursorX_ = x;
        cursorY_ = y;
        haveCursor_ = true;

        if (imgui() != nullptr) {
            ImGui::SetCurrentContext(imgui());
            state.uiWantsMouse = ImGui::GetIO().WantCaptureMouse;
            state.uiWantsKeyboard = ImGui::GetIO().WantCaptureKeyboard;
        }
        input_ = state;
    }

    void present() override { glfwSwapBuffers(window_); }

protected:
    void platformNewFrame() override { ImGui_ImplGlfw_NewFrame(); }

    std::string initPlatformUi() override {
        // Our callbacks are installed already: the backend chains to them.
        return ImGui_ImplGlfw_InitForOpenGL(window_, true) ? std::string()
                                                           : "Dear ImGui's GLFW backend did not "
                                                             "start";
    }

    void shutdownPlatformUi() override { ImGui_ImplGlfw_Shutdown(); }

private:
    static GlfwPresenter* self(GLFWwindow* window) {
        return static_cast<GlfwPresenter*>(glfwGetWindowUserPointer(window));
    }

    static void onKey(GLFWwindow* window, int key, int, int action, int) {
        if (action != GLFW_PRESS) return;
        GlfwPresenter* presenter = self(window);
        presenter->anyKeyPressed_ = true;
        for (std::size_t i = 0; i < kKeyCount; ++i) {
            if (kGlfwKeys[i] == key) presenter->pressed_[i] = true;
        }
        if (key == GLFW_KEY_RIGHT_SHIFT) presenter->pressed_[std::size_t(Key::kShift)] = true;
    }

    static void onScroll(GLFWwindow* window, double, double y) { self(window)->scroll_ += y; }

    PresenterSlot slot_;
    bool initialised_ = false;
    GLFWwindow* window_ = nullptr;
    std::array<bool, kKeyCount> pressed_{};
    bool anyKeyPressed_ = false;
    double scroll_ = 0.0;
    double cursorX_ = 0.0, cursorY_ = 0.0;
    bool haveCursor_ = false;
};

PresenterResult GlfwPresenter::create(const PresenterOptions& options) {
    PresenterResult result;
    std::unique_ptr<GlfwPresenter> presenter(new GlfwPresenter());
    if (!presenter->slot_.held()) {
        result.status = PresenterStatus::kBusy;
        result.message = PresenterSlot::kBusyMessage;
        return result;
    }
    lastGlfwError().clear();
    glfwSetErrorCallback(onGlfwError);
    if (glfwInit() != GLFW_TRUE) {
        result.status = PresenterStatus::kNoDisplay;
        result.message = "GLFW could not start: " + glfwErrorOr("no reason given");
        return result;
    }
    presenter->initialised_ = true;

    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_RESIZABLE, options.resizable ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);  // see shaders/present.frag
    glfwWindowHint(GLFW_DEPTH_BITS, 0);
    glfwWindowHint(GLFW_STENCIL_BITS, 0);
    const int width = static_cast<int>(std::max<std::uint32_t>(options.width, 1));
    const int height = static_cast<int>(std::max<std::uint32_t>(options.height, 1));
    presenter->window_ = glfwCreateWindow(width, height, options.title.c_str(), nullptr, nullptr);
    if (presenter->window_ == nullptr) {
        result.status = PresenterStatus::kContextFailed;
        result.message = "could not open a window with an OpenGL 3.3 core context: " +
                         glfwErrorOr("no reason given");
        return result;
    }
    glfwMakeContextCurrent(presenter->window_);
    glfwSwapInterval(options.vsync ? 1 : 0);
    glfwSetWindowUserPointer(presenter->window_, presenter.get());
    glfwSetKeyCallback(presenter->window_, onKey);
    glfwSetScrollCallback(presenter->window_, onScroll);

    int major = 0, minor = 0, revision = 0;
    glfwGetVersion(&major, &minor, &revision);
    const std::string platform = "window (GLFW " + std::to_string(major) + "." +
                                 std::to_string(minor) + "." + std::to_string(revision) + ")";
    auto getProc = [](const char* name) { return toProc(glfwGetProcAddress(name)); };
    if (std::string error = presenter->initGl(getProc, options.ui, platform); !error.empty()) {
        result.status = PresenterStatus::kContextFailed;
        result.message = error;
        return result;
    }
    result.presenter = std::move(presenter);
    return result;
}

}  // namespace

bool displayAvailable() {
    const auto set = [](const char* name) {
        const char* value = std::getenv(name);
        return value != nullptr && value[0] != '\0';
    };
    return set("DISPLAY") || set("WAYLAND_DISPLAY");
}

PresenterResult createWindowPresenter(const PresenterOptions& options) {
    if (!displayAvailable()) {
        PresenterResult result;
        result.status = PresenterStatus::kNoDisplay;
        result.message = "no display: DISPLAY and WAYLAND_DISPLAY are not set";
        return result;
    }
    try {
        return GlfwPresenter::create(options);
    } catch (const std::exception& e) {
        PresenterResult result;
        result.status = PresenterStatus::kContextFailed;
        result.message = std::string("window presenter: ") + e.what();
        return result;
    }
}

}  // namespace gnomon::engine
