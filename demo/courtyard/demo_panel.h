#pragma once
// The walkthrough's Dear ImGui panel: timings, worker threads, shadow and grid settings, the
// lights, the camera, the debug views. Call inside Presenter::drawUi().

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "demo_settings.h"
#include "frame_record.h"
#include "gnomon/camera.h"
#include "gnomon/options.h"
#include "light_rig.h"
#include "scene_switch.h"

namespace gnomon::walkthrough {

struct PanelModel {
    Settings& settings;
    LightRig& rig;
    CameraMode& mode;
    CameraMode home = CameraMode::kPath;  ///< what "back" (P) returns to: the loop or a view
    const FrameHistory& history;
    /// This frame's module statistics, null when nothing was traced. Not history.last(): its
    /// FrameStats::lights points into the ShadowSystem, which rewrites (and may reallocate) it
    /// every frame and is rebuilt with the worker count or a new scene.
    const gnomon::FrameStats* frameStats = nullptr;
    const gnomon::Options& options;  ///< in effect (after the module's clamping)
    std::uint32_t threadsInUse = 0;
    std::size_t triangles = 0;
    std::size_t animatedProps = 0;
    std::size_t animations = 0;     ///< glTF animations playing
    std::size_t skinnedMeshes = 0;  ///< skinned mesh instances deformed each frame
    const gnomon::Camera& camera;
    double walkSeconds = 0.0, walkPeriod = 0.0;
    std::string scene, presenter, moduleMessage;
    bool window = false;  ///< show window-only controls and the key help
    /// Rig index of each light of the last frame (FrameStats::lights is in that order).
    std::span<const std::size_t> frameRigIndex;
    std::span<const std::string> lightErrors;  ///< per rig light: the module's message, or ""
    std::uint32_t heatTop = 0;                 ///< the heat views' largest count (legend)
    std::span<char> scenePath;                 ///< the scene field's text (NUL-terminated)
    std::optional<std::string>& sceneRequest;  ///< set by Load: the walkthrough loads it
    const SceneLoadStatus& sceneStatus;        ///< the last load attempted
};

/// Widgets write straight into model.settings, model.rig (enable flags and the light editor's
/// base values), model.mode, model.scenePath and model.sceneRequest.
void drawPanel(PanelModel& model);

/// Panel placement: the left edge, kPanelWidth wide (tests/present rely on nothing outside it
/// changing).
inline constexpr float kPanelMargin = 8.0f;
inline constexpr float kPanelWidth = 380.0f;

}  // namespace gnomon::walkthrough
