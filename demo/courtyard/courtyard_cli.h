#pragma once
// courtyard's command line (CLI11). Every value is checked here, so a bad one is one line
// naming the flag and the value.

#include <cstdint>
#include <filesystem>
#include <string>

#include "debug_view.h"
#include "gnomon/options.h"

namespace gnomon::walkthrough {

struct CourtyardOptions {
    std::filesystem::path scene;  ///< empty: the default assets/courtyard.glb
    std::uint32_t width = 1280;   ///< window's initial size / headless image size
    std::uint32_t height = 720;
    std::uint32_t threads = 0;  ///< 0: hardware threads (at most 8)
    bool headless = false;
    std::uint32_t frames = 0;   ///< 0: headless 120, window until closed
    std::filesystem::path out;  ///< headless: default "frames"; window: save if given
    bool ui = true;
    double timeStep = 1.0 / 30.0;  ///< headless seconds per frame
    double start = 0.0;            ///< seconds into the walkthrough of the first frame
    gnomon::ShadowMode shadows = gnomon::ShadowMode::kHard;
    std::uint32_t samples = 8;           ///< soft-shadow rays per pixel, 1..64
    DebugView view = DebugView::kColor;  ///< what is shown first (the panel can change it)
    bool vsync = false;
    bool json = false;
};

struct CourtyardParse {
    enum class Action { kRun, kExit };
    Action action = Action::kRun;
    int exitCode = 0;      ///< kExit: 0 after --help, 1 for bad input
    std::string message;   ///< kExit with exitCode 1: the stderr line
    std::string helpText;  ///< after --help
    CourtyardOptions options;
};

inline constexpr int kExitBadInput = 1;  ///< also: no GL context, a file not written
inline constexpr int kExitNoDisplay = 2;
inline constexpr std::uint32_t kDefaultHeadlessFrames = 120;
inline constexpr const char* kDefaultOutDir = "frames";

/// Never throws, never prints.
CourtyardParse parseCourtyardCommandLine(int argc, const char* const* argv);

}  // namespace gnomon::walkthrough
