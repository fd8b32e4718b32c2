#pragma once
// One walkthrough frame, the same in a window and headless: input -> camera (path or free
// flight) -> lights and props at the frame's time -> trace -> upload -> panel -> compose ->
// present. The settings the panel edits are applied between frames.

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "camera_path.h"
#include "debug_view.h"
#include "demo_settings.h"
#include "fly_camera.h"
#include "frame_record.h"
#include "gnomon/engine/presenter.h"
#include "gnomon/engine/scene.h"
#include "light_rig.h"
#include "prop_animation.h"
#include "scene_switch.h"
#include "trace_session.h"

namespace gnomon::walkthrough {

struct WalkthroughConfig {
    Settings settings;
    double startSeconds = 0.0;  ///< time of the first frame on the walk and for the lights
    float fovYDegrees = 60.0f;
    bool window = false;       ///< window-only controls and the key help in the panel
    bool keepRecords = false;  ///< keep each frame's record (up to kMaxRecords) for the report
    std::string sceneName;
};

class Walkthrough {
public:
    static constexpr std::size_t kMaxRecords = 1 << 20;

    Walkthrough(engine::Scene& scene, const WalkthroughConfig& config);

    /// Moves time on by `seconds` (walk, lights, props; not while paused).
    void advance(double seconds);

    /// Runs one frame on `presenter`. `capture`, if set, runs after the frame is composed and
    /// before it is presented (readPixels there sees this frame); its time is not in the
    /// frame's record. Returns the module's result (on failure nothing new is shown). A light
    /// the module rejects (its message names lights[i]) does not stop the frame: that light's
    /// last accepted value is traced instead (or it is left out if it never had one), and the
    /// module's message is kept in lightErrors() for the panel.
    gnomon::RenderResult frame(engine::Presenter& presenter,
                               const std::function<void(engine::Presenter&)>& capture = {});

    /// Loads `path` now and, if it loads and has triangles, shows it from the next frame on:
    /// the frame loop traces the new scene (its glTF animations playing), the camera is its
    /// still view (CameraMode::kView: its first camera, else a view of its bounds) instead of
    /// the courtyard's loop, and the light rig is moved and scaled from the old scene's bounds
    /// onto the new one's (placementBetween). If it fails (the loader's error, or no
    /// triangles), nothing changes: the same scene, lights, camera and image as before, and the
    /// error in sceneStatus(). Returns sceneStatus().ok.
    bool loadScene(const std::filesystem::path& path);
    /// The panel's Load button: loadScene(path) at the start of the next frame.
    void requestScene(const std::string& path) { requested_ = path; }
    const SceneLoadStatus& sceneStatus() const { return sceneStatus_; }
    /// The scene being traced (the constructor's, or the last one loaded).
    const engine::Scene& scene() const { return *scene_; }
    const std::string& sceneName() const { return config_.sceneName; }
    /// The camera of the last frame (traced or not).
    const gnomon::Camera& lastCamera() const { return lastCamera_; }

    bool quitRequested() const { return quit_; }
    const FrameHistory& history() const { return history_; }
    const std::vector<FrameRecord>& records() const { return records_; }
    /// Each light's grid resolution in the last traced frame (LightStats::resolution), copied
    /// out of the module's stats, which records do not keep.
    const std::vector<std::uint32_t>& lightResolutions() const { return lightResolutions_; }
    std::size_t triangleCount() const { return session_.triangleCount(); }
    const TraceSession& session() const { return session_; }
    const PropAnimator& props() const { return props_; }
    const LightRig& lights() const { return rig_; }
    /// The panel's light editor writes here (base values; the next frame animates them).
    LightRig& lights() { return rig_; }
    /// Per rig light: the module's message from the last frame that rejected it, or "".
    const std::vector<std::string>& lightErrors() const { return lightErrors_; }
    /// The lights traced in the last frame (after any replacement) and each one's rig index.
    const std::vector<gnomon::Light>& frameLights() const { return frameLights_; }
    const std::vector<std::size_t>& frameRigIndex() const { return frameRigIndex_; }
    CameraMode mode() const { return mode_; }

private:
    void handleInput(const engine::InputState& input);
    void applySettings();
    void drawPanel(const engine::Presenter& presenter, const gnomon::Camera& camera,
                   const gnomon::FrameStats* frameStats);
    /// The camera mode P and the panel's button go back to: the loop, or a loaded scene's view.
    CameraMode homeMode() const { return sceneView_ ? CameraMode::kView : CameraMode::kPath; }
    gnomon::Camera stillCamera(std::uint32_t width, std::uint32_t height) const;
    /// The frame's camera for the current mode; also kept as lastCamera().
    gnomon::Camera currentCamera(std::uint32_t width, std::uint32_t height);
    /// Lights at the frame's time, traced with the rejected-light fallback (see frame()).
    gnomon::RenderResult traceFrame(const gnomon::Camera& camera, FrameRecord& record);
    /// Back to previous_ after the new scene's first frame failed with `moduleMessage`.
    void restorePrevious(const std::string& moduleMessage);

    /// What a scene load replaces, kept until the new scene's first frame succeeds.
    struct SceneState {
        engine::Scene* scene;
        std::unique_ptr<engine::Scene> owned;
        engine::Bounds bounds;
        std::optional<gnomon::Camera> view;
        CameraMode mode;
        std::string name;
        LightRig rig;
        std::vector<std::optional<gnomon::Light>> lastGood;
        PropAnimator props;
        float flySpeedScale;
    };

    WalkthroughConfig config_;
    Settings settings_;
    engine::Scene* scene_;                     // the constructor's, or owned_
    std::unique_ptr<engine::Scene> owned_;     // a scene loaded while running
    engine::Bounds sceneBounds_;               // scene_'s at rest: where the rig was placed
    std::optional<gnomon::Camera> sceneView_;  // a loaded scene's still view
    SceneLoadStatus sceneStatus_;
    std::optional<SceneState> previous_;
    std::optional<std::string> requested_;
    std::array<char, 1024> scenePathField_{};  // the panel's text field
    gnomon::Camera lastCamera_;
    PropAnimator props_;
    TraceSession session_;
    LightRig rig_;
    CameraPath path_;
    FlyCamera fly_;
    CameraMode mode_ = CameraMode::kPath;
    double walkSeconds_, animSeconds_;
    double lastStep_ = 0.0;
    bool quit_ = false;
    FrameHistory history_;
    std::vector<std::uint32_t> lightResolutions_;  // reused: no allocation per frame
    std::vector<FrameRecord> records_;
    std::string moduleMessage_;
    std::vector<std::optional<gnomon::Light>> lastGood_;  // per rig light, last accepted
    std::vector<std::string> lightErrors_;                // per rig light
    std::vector<gnomon::Light> frameLights_;
    std::vector<std::size_t> frameRigIndex_;
};

/// The light index i of a module message "lights[i]...", if it begins so.
std::optional<std::size_t> rejectedLight(const std::string& moduleMessage);

}  // namespace gnomon::walkthrough
