#include "gl_presenter.h"

#include <imgui.h>

#include "backends/imgui_impl_opengl3.h"

namespace gnomon::engine {

std::atomic<bool>& PresenterSlot::alive() {
    static std::atomic<bool> flag{false};
    return flag;
}

// The subclass has called shutdownGl() while its context was current, and destroyed the
// context: no GL call is possible here.
GlPresenter::~GlPresenter() = default;

std::string GlPresenter::initGl(gl::GetProcAddress getProc, bool ui, const std::string& platform) {
    if (std::string missing = gl::loadFunctions(getProc); !missing.empty()) return missing;
    if (!gl::versionAtLeast(3, 3)) {
        return "the OpenGL context is " + gl::versionString() + "; 3.3 core or newer is needed";
    }
    std::string error;
    renderer_ = GlImageRenderer::create(error);
    if (!renderer_) return error;
    description_ = platform + ", OpenGL " + gl::versionString();
    if (!ui) return {};

    IMGUI_CHECKVERSION();
    imgui_ = ImGui::CreateContext();
    ImGui::SetCurrentContext(imgui_);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini in whatever directory the program runs from
    io.LogFilename = nullptr;
    ImGui::StyleColorsDark();
    if (std::string platformError = initPlatformUi(); !platformError.empty()) {
        return platformError;
    }
    platformUi_ = true;
    if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
        return "Dear ImGui's OpenGL 3 backend did not start";
    }
    rendererUi_ = true;
    return {};
}

void GlPresenter::shutdownGl() {
    if (imgui_ != nullptr) {
        ImGui::SetCurrentContext(imgui_);
        if (rendererUi_) ImGui_ImplOpenGL3_Shutdown();
        if (platformUi_) shutdownPlatformUi();
        ImGui::DestroyContext(imgui_);
        imgui_ = nullptr;
        rendererUi_ = platformUi_ = false;
    }
    renderer_.reset();
}

bool GlPresenter::uploadImage(const std::uint8_t* rgba, std::uint32_t width, std::uint32_t height) {
    return renderer_->upload(rgba, width, height);
}

void GlPresenter::drawUi(const std::function<void()>& build) {
    if (imgui_ == nullptr) return;
    ImGui::SetCurrentContext(imgui_);
    ImGui_ImplOpenGL3_NewFrame();
    platformNewFrame();
    ImGui::NewFrame();
    if (build) build();
    ImGui::Render();
    uiPending_ = true;
}

void GlPresenter::endFrame() {
    const FramebufferSize size = framebufferSize();
    renderer_->draw(size.width, size.height);
    if (uiPending_) {
        ImGui::SetCurrentContext(imgui_);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        uiPending_ = false;
    }
}

void GlPresenter::readPixels(std::vector<std::uint8_t>& rgba, FramebufferSize& size) {
    size = framebufferSize();
    GlImageRenderer::readFramebuffer(size.width, size.height, rgba);
}

}  // namespace gnomon::engine
