#pragma once
// The two ways to run the walkthrough. Each returns the process exit status and prints its
// own errors (one stderr line each).

#include <filesystem>
#include <string>

#include "courtyard_cli.h"
#include "gnomon/engine/scene.h"

namespace gnomon::walkthrough {

/// The one line printed (exit status 2) when a window is asked for but there is no display.
inline constexpr const char* kNoDisplayLine =
    "courtyard: no display found; run with --headless (e.g. courtyard --headless --frames 120 "
    "--out frames/)";

/// DIR/frame_0000.png for frame 0 and so on (four digits, more when needed).
std::filesystem::path framePath(const std::filesystem::path& dir, std::size_t frame);

/// N frames at fixed time steps through OSMesa, to numbered PNGs; prints the medians.
int runHeadless(engine::Scene& scene, const CourtyardOptions& options,
                const std::string& sceneName);

/// The interactive window until closed (or --frames N); prints the medians at the end.
int runWindow(engine::Scene& scene, const CourtyardOptions& options, const std::string& sceneName);

}  // namespace gnomon::walkthrough
