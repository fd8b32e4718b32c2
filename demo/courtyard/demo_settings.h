#pragma once
// The walkthrough's adjustable state: what the panel edits and the command line sets first.

#include "debug_view.h"
#include "gnomon/options.h"

namespace gnomon::walkthrough {

/// kPath: the walkthrough's loop (the courtyard's); kView: the still view of a scene loaded
/// while running (its camera, else a view of its bounds), which replaces the loop; kFly: free
/// flight.
enum class CameraMode { kPath, kView, kFly };

/// What the panel edits (and the command line sets first).
struct Settings {
    int threads = 1;  ///< 1..8
    gnomon::ShadowMode shadows = gnomon::ShadowMode::kHard;
    int softSamples = 8;        ///< soft-shadow rays per pixel and area light, 1..64
    bool softDenoise = false;   ///< Options::softDenoise
    bool softTemporal = false;  ///< Options::softTemporal
    int cubeResolution = 150;   ///< cells per cube-face edge of point lights (Options default)
    int spotResolution = 200;   ///< cells per edge of spot grids
    int tileSize = 64;          ///< eye tile edge, pixels
    DebugView view = DebugView::kColor;
    int maskLight = 0;         ///< enabled light shown by the per-light views (perLightView)
    float renderScale = 1.0f;  ///< traced size / framebuffer size (window), 0.25..1
    bool paused = false;       ///< lights, props and the walk stop
    bool showUi = true;
};

}  // namespace gnomon::walkthrough
