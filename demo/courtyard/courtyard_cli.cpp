#include "courtyard_cli.h"

#include <exception>
#include <vector>

#include <CLI/CLI.hpp>

#include "number_parse.h"

namespace gnomon::walkthrough {
namespace {

constexpr const char* kProgram = "courtyard";
constexpr std::uint32_t kMaxEdge = 16384;

struct RawOptions {
    std::string scene, width, height, threads, frames, out, ui, timeStep, start, shadows, view;
    bool headless = false, vsync = false, json = false;
};

std::string badValue(const std::string& flag, const std::string& value, const std::string& why) {
    return std::string(kProgram) + ": " + flag + " " + value + ": " + why;
}

std::string oneLine(std::string text) {
    for (char& c : text) {
        if (c == '\n' || c == '\r') c = ' ';
    }
    while (!text.empty() && text.back() == ' ')
        text.pop_back();
    return text;
}

std::string convert(const RawOptions& raw, const CLI::App& app, CourtyardOptions& out) {
    const auto given = [&app](const char* flag) { return app.count(flag) > 0; };
    const auto unsignedFlag = [&](const char* flag, const std::string& text, std::uint32_t lo,
                                  std::uint32_t hi, std::uint32_t& value) -> std::string {
        if (!given(flag)) return {};
        const std::string why = demo::parseUnsigned(text, lo, hi, value);
        return why.empty() ? why : badValue(flag, text, why);
    };
    const auto secondsFlag = [&](const char* flag, const std::string& text, bool positive,
                                 double& value) -> std::string {
        if (!given(flag)) return {};
        float seconds = 0.0f;
        if (std::string why = demo::parseFloat(text, seconds); !why.empty()) {
            return badValue(flag, text, why);
        }
        if (positive && !(seconds > 0.0f)) return badValue(flag, text, "expected seconds > 0");
        value = seconds;
        return {};
    };
    const auto onOff = [&](const char* flag, const std::string& text, const char* on,
                           const char* off, bool& value) -> std::string {
        if (!given(flag)) return {};
        if (text == on) {
            value = true;
        } else if (text == off) {
            value = false;
        } else {
            return badValue(flag, text, std::string("expected ") + on + " or " + off);
        }
        return {};
    };

    std::string error;
    if (given("--scene")) {
        if (raw.scene.empty()) return std::string(kProgram) + ": --scene: empty file name";
        out.scene = raw.scene;
    }
    if (!(error = unsignedFlag("--width", raw.width, 1, kMaxEdge, out.width)).empty()) {
        return error;
    }
    if (!(error = unsignedFlag("--height", raw.height, 1, kMaxEdge, out.height)).empty()) {
        return error;
    }
    if (!(error = unsignedFlag("--threads", raw.threads, 1, 8, out.threads)).empty()) {
        return error;
    }
    if (!(error = unsignedFlag("--frames", raw.frames, 1, 1000000, out.frames)).empty()) {
        return error;
    }
    if (given("--out")) {
        if (raw.out.empty()) return std::string(kProgram) + ": --out: empty directory name";
        out.out = raw.out;
    }
    if (!(error = onOff("--ui", raw.ui, "on", "off", out.ui)).empty()) return error;
    if (!(error = onOff("--shadows", raw.shadows, "hard", "off", out.shadows)).empty()) {
        return error;
    }
    if (given("--view")) {
        const struct {
            const char* name;
            DebugView view;
        } views[] = {{"colour", DebugView::kColor},
                     {"depth", DebugView::kDepth},
                     {"mask", DebugView::kMask},
                     {"ids", DebugView::kTriangleId}};
        bool known = false;
        for (const auto& v : views) {
            if (raw.view == v.name) {
                out.view = v.view;
                known = true;
            }
        }
        if (!known) return badValue("--view", raw.view, "expected colour, depth, mask or ids");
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
    app.add_option("--shadows", raw.shadows, "hard | off (default hard)");
    app.add_option("--view", raw.view,
                   "colour | depth | mask (first light's shadow mask) | ids (triangle ids in "
                   "false colour); default colour");
    app.add_flag("--vsync", raw.vsync, "window: wait for the display refresh");
    app.add_flag("--json", raw.json, "print one JSON object on the last stdout line");

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        outcome.action = CourtyardParse::Action::kExit;
        outcome.exitCode = 0;
        outcome.helpText = app.help();
        return outcome;
    } catch (const std::exception& e) {
        outcome.action = CourtyardParse::Action::kExit;
        outcome.exitCode = kExitBadInput;
        outcome.message = oneLine(std::string(kProgram) + ": " + e.what());
        return outcome;
    }
    if (std::string error = convert(raw, app, outcome.options); !error.empty()) {
        outcome.action = CourtyardParse::Action::kExit;
        outcome.exitCode = kExitBadInput;
        outcome.message = error;
    }
    return outcome;
}

}  // namespace gnomon::walkthrough
