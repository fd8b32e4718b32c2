#include "courtyard_cli.h"

#include <CLI/CLI.hpp>

#include "cli_parse.h"

namespace gnomon::walkthrough {
namespace {

constexpr const char* kProgram = "courtyard";
constexpr std::uint32_t kMaxEdge = 16384;

struct RawOptions {
    std::string scene, width, height, threads, frames, out, ui, timeStep, start, shadows, samples;
    std::string view;
    bool headless = false, vsync = false, json = false;
};

std::string convert(const RawOptions& raw, const demo::FlagReader& flags, CourtyardOptions& out) {
    const auto secondsFlag = [&](const char* flag, const std::string& text, bool positive,
                                 double& value) -> std::string {
        if (!flags.given(flag)) return {};
        float seconds = 0.0f;
        if (std::string error = flags.floatValue(flag, text, false, seconds); !error.empty()) {
            return error;
        }
        if (positive && !(seconds > 0.0f)) return flags.bad(flag, text, "expected seconds > 0");
        value = seconds;
        return {};
    };

    std::string error;
    if (flags.given("--scene")) {
        if (raw.scene.empty()) return std::string(kProgram) + ": --scene: empty file name";
        out.scene = raw.scene;
    }
    if (!(error = flags.unsignedValue("--width", raw.width, 1, kMaxEdge, out.width)).empty() ||
        !(error = flags.unsignedValue("--height", raw.height, 1, kMaxEdge, out.height)).empty() ||
        !(error = flags.unsignedValue("--threads", raw.threads, 1, 8, out.threads)).empty() ||
        !(error = flags.unsignedValue("--frames", raw.frames, 1, 1000000, out.frames)).empty()) {
        return error;
    }
    if (flags.given("--out")) {
        if (raw.out.empty()) return std::string(kProgram) + ": --out: empty directory name";
        out.out = raw.out;
    }
    if (!(error = flags.choice<bool>("--ui", raw.ui, {{"on", true}, {"off", false}}, out.ui))
             .empty() ||
        !(error = flags.shadowMode("--shadows", raw.shadows, out.shadows)).empty() ||
        !(error = flags.unsignedValue("--samples", raw.samples, 1, 64, out.samples)).empty() ||
        !(error = flags.choice<DebugView>("--view", raw.view,
                                          {{"colour", DebugView::kColor},
                                           {"depth", DebugView::kDepth},
                                           {"mask", DebugView::kMask},
                                           {"ids", DebugView::kTriangleId},
                                           {"queries", DebugView::kQueryKinds},
                                           {"early-out", DebugView::kEarlyOut},
                                           {"back-facing", DebugView::kBackFacing},
                                           {"cells", DebugView::kCellOccupancy},
                                           {"tiles", DebugView::kEyeTiles}},
                                          out.view))
             .empty()) {
        return error;
    }
    if (!(error = secondsFlag("--time-step", raw.timeStep, true, out.timeStep)).empty()) {
        return error;
    }
    if (!(error = secondsFlag("--start", raw.start, false, out.start)).empty()) return error;
    out.headless = raw.headless;
    out.vsync = raw.vsync;
    out.json = raw.json;
    return {};
}

}  // namespace

CourtyardParse parseCourtyardCommandLine(int argc, const char* const* argv) {
    CourtyardParse outcome;
    RawOptions raw;
    CLI::App app{
        "Gnomon's courtyard walkthrough: exact hard shadows traced every frame, in a window "
        "(WASD + right mouse to fly, P back to the walk) or headless to numbered PNGs.",
        kProgram};
    app.add_option("--scene", raw.scene, ".glb, .gltf or .obj (default: assets/courtyard.glb)");
    app.add_option("--width", raw.width, "window / image width in pixels (default 1280)");
    app.add_option("--height", raw.height, "window / image height in pixels (default 720)");
    app.add_option("--threads", raw.threads,
                   "worker threads 1..8 (default: hardware threads, at most 8)");
    app.add_flag("--headless", raw.headless,
                 "render through OSMesa to DIR/frame_0000.png ... instead of a window");
    app.add_option("--frames", raw.frames,
                   "frames to render (headless default 120; window: until closed)");
    app.add_option("--out", raw.out,
                   "directory for the frames (headless default: frames; window: save only if "
                   "given)");
    app.add_option("--ui", raw.ui, "on | off: draw the panel (default on)");
    app.add_option("--time-step", raw.timeStep, "headless seconds between frames (default 0.0333)");
    app.add_option("--start", raw.start, "seconds into the walkthrough of the first frame");
    app.add_option("--shadows", raw.shadows,
                   "off | hard | soft (default hard; soft: area lights cast soft shadows)");
    app.add_option("--samples", raw.samples,
                   "soft-shadow rays per pixel and area light, 1..64 (default 8)");
    app.add_option("--view", raw.view,
                   "colour | depth | mask (first light's shadow mask) | ids (triangle ids in "
                   "false colour) | queries | early-out | back-facing (first light's shadow "
                   "queries) | cells (its light-cell occupancy) | tiles (eye-tile occupancy); "
                   "default colour");
    app.add_flag("--vsync", raw.vsync, "window: wait for the display refresh");
    app.add_flag("--json", raw.json, "print one JSON object on the last stdout line");

    if (const demo::CliExit exit = demo::parseCli(app, argc, argv, kProgram, kExitBadInput);
        exit.exit) {
        outcome.action = CourtyardParse::Action::kExit;
        outcome.exitCode = exit.exitCode;
        outcome.message = exit.message;
        outcome.helpText = exit.helpText;
        return outcome;
    }
    if (std::string error = convert(raw, demo::FlagReader(app, kProgram), outcome.options);
        !error.empty()) {
        outcome.action = CourtyardParse::Action::kExit;
        outcome.exitCode = kExitBadInput;
        outcome.message = error;
    }
    return outcome;
}

}  // namespace gnomon::walkthrough
