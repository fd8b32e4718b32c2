#pragma once
// The walkthrough's adjustable state: what the panel edits and the command line sets first.

#include "debug_view.h"

namespace gnomon::walkthrough {

enum class CameraMode { kPath, kFly };

/// What the panel edits (and the command line sets first).
struct Settings {
    int threads = 1;           ///< 1..8
    bool shadows = true;       ///< hard shadows, else off
    int cubeResolution = 200;  ///< cells per cube-face edge of point lights
    int spotResolution = 200;  ///< cells per edge of spot grids
    int tileSize = 64;         ///< eye tile edge, pixels
    DebugView view = DebugView::kColor;
    int maskLight = 0;         ///< enabled light shown by DebugView::kMask
    float renderScale = 1.0f;  ///< traced size / framebuffer size (window), 0.25..1
    bool paused = false;       ///< lights, props and the walk stop
    bool showUi = true;
};

}  // namespace gnomon::walkthrough
