#pragma once
// The walkthrough's Dear ImGui panel: timings, worker threads, shadow and grid settings, the
// lights, the camera, the debug views. Call inside Presenter::drawUi().

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "demo_settings.h"
#include "frame_record.h"
#include "gnomon/camera.h"
#include "gnomon/options.h"
#include "light_rig.h"

namespace gnomon::walkthrough {

struct PanelModel {
    Settings& settings;
    LightRig& rig;
    CameraMode& mode;
    const FrameHistory& history;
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
};

/// Widgets write straight into model.settings, model.rig (enable flags and the light editor's
/// base values) and model.mode.
void drawPanel(PanelModel& model);

/// Panel placement: the left edge, kPanelWidth wide (tests/present rely on nothing outside it
/// changing).
inline constexpr float kPanelMargin = 8.0f;
inline constexpr float kPanelWidth = 380.0f;

}  // namespace gnomon::walkthrough
