#pragma once
// Showing traced frames: one interface, two implementations over the same OpenGL 3.3 core code
// (the platform/renderer split of Dear ImGui's backends). The window presenter (GLFW) shows
// frames on screen and reads input; the headless one (OSMesa) draws the same GL calls into an
// off-screen buffer, so screenshots include the UI. Target gnomon::present; gnomon::engine does
// not depend on OpenGL.
//
// A frame, in this order:
//   beginFrame()       events and input
//   uploadImage(...)   the traced RGBA8 image into the GL texture
//   drawUi(build)      one Dear ImGui frame (build() makes the windows), kept as draw lists
//   endFrame()         draw the image, then the UI, into the framebuffer
//   readPixels(...)    optional: what endFrame drew
//   present()          show it (window: swap buffers; headless: nothing)

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

namespace gnomon::engine {

/// Keys a presenter reports individually (what the demo binds).
enum class Key : std::uint8_t { kW, kA, kS, kD, kQ, kE, kShift, kSpace, kP, kEscape, kF1 };
inline constexpr std::size_t kKeyCount = 11;
static_assert(static_cast<std::size_t>(Key::kF1) + 1 == kKeyCount);

/// Input since the previous beginFrame(). The headless presenter reports none.
struct InputState {
    std::array<bool, kKeyCount> down{};     ///< held now
    std::array<bool, kKeyCount> pressed{};  ///< went down since the previous beginFrame()
    bool anyKeyPressed = false;             ///< any key at all went down (not only those above)
    glm::vec2 mouseDelta{0.0f};             ///< cursor movement, framebuffer pixels
    bool rightButton = false;               ///< right mouse button held
    float scroll = 0.0f;                    ///< wheel steps (positive: away from the user)
    /// Dear ImGui wants this input (a widget is hovered or being edited): do not use it
    /// for the camera.
    bool uiWantsMouse = false;
    bool uiWantsKeyboard = false;

    bool isDown(Key key) const { return down[static_cast<std::size_t>(key)]; }
    bool wasPressed(Key key) const { return pressed[static_cast<std::size_t>(key)]; }
};

struct PresenterOptions {
    std::uint32_t width = 1280;  ///< initial framebuffer size, pixels (window: may be resized)
    std::uint32_t height = 720;
    std::string title = "Gnomon";
    bool ui = true;         ///< create a Dear ImGui context; drawUi() does nothing without it
    bool vsync = false;     ///< window only: wait for the display's refresh in present()
    bool resizable = true;  ///< window only
};

struct FramebufferSize {
    std::uint32_t width = 0, height = 0;  ///< pixels; 0 x 0 while a window is minimised
};

class Presenter {
public:
    virtual ~Presenter() = default;

    /// Current framebuffer size (follows window resizes).
    virtual FramebufferSize framebufferSize() const = 0;
    /// True once the user asked to close the window (never for headless).
    virtual bool shouldClose() const = 0;
    /// "window (GLFW 3.3.8, Mesa ...)" and the like: platform, GL version and renderer.
    virtual std::string description() const = 0;

    /// Polls events and snapshots the input.
    virtual void beginFrame() = 0;
    virtual const InputState& input() const = 0;

    /// Copies a width x height sRGB-encoded RGBA8 image (row 0 at the top, as
    /// gnomon::FrameOutput::color) into the presenter's texture through the next of two pixel
    /// buffers, so filling one never waits for the transfer of the other. endFrame() stretches
    /// it over the framebuffer. Returns false (and draws black) if the image is empty.
    virtual bool uploadImage(const std::uint8_t* rgba, std::uint32_t width,
                             std::uint32_t height) = 0;
    /// Runs one Dear ImGui frame: build() calls ImGui:: functions to make windows. The draw
    /// lists are kept for endFrame(). No-op when the presenter was made with ui = false.
    virtual void drawUi(const std::function<void()>& build) = 0;
    /// Draws the uploaded image and then the UI of the last drawUi() into the framebuffer.
    virtual void endFrame() = 0;
    /// Reads what endFrame() drew: framebufferSize() pixels, RGBA8, row 0 at the top.
    virtual void readPixels(std::vector<std::uint8_t>& rgba, FramebufferSize& size) = 0;
    /// Shows the frame.
    virtual void present() = 0;
};

enum class PresenterStatus {
    kOk,
    kNoDisplay,      ///< no display to open a window on (no DISPLAY/WAYLAND_DISPLAY, or GLFW
                     ///< could not connect)
    kContextFailed,  ///< a display, but no OpenGL 3.3 core context (or a GL function missing)
    kBusy,           ///< another presenter is alive in this process (one at a time: the GL
                     ///< function table is shared with Dear ImGui's backend)
};

struct PresenterResult {
    PresenterStatus status = PresenterStatus::kOk;
    std::string message;  ///< one line when status != kOk
    std::unique_ptr<Presenter> presenter;
};

/// True when DISPLAY or WAYLAND_DISPLAY is set (a window might be possible).
bool displayAvailable();

/// A window with an OpenGL 3.3 core context (GLFW), Dear ImGui's GLFW and OpenGL 3 backends.
/// Never throws; every failure is a status and one line.
PresenterResult createWindowPresenter(const PresenterOptions& options);

/// An off-screen OpenGL 3.3 core context (OSMesa, llvmpipe) of options.width x height pixels,
/// Dear ImGui's OpenGL 3 backend. Never throws.
PresenterResult createHeadlessPresenter(const PresenterOptions& options);

}  // namespace gnomon::engine
