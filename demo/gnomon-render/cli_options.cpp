#include "cli_options.h"

#include <CLI/CLI.hpp>

#include "cli_parse.h"
#include "gnomon/options.h"
#include "number_parse.h"

namespace gnomon::demo {
namespace {

constexpr const char* kProgram = "gnomon-render";

// The raw strings CLI11 collects; converted and checked afterwards so every message has the
// same "flag value: reason" shape.
struct RawOptions {
    std::string scene, width, height, eye, target, up, fov, shadows, samples, threads, frames, time;
    std::string tileSize, cubeResolution, spotResolution, closure;
    std::string softResolution, softSlices, softSeed;
    bool denoise = false, temporal = false, softRegularGrid = false, fixedLightRes = false;
    std::vector<std::string> lights;
    std::string outColor, outDepth, outMask;
    bool json = false;
};

// Converts each given raw value; returns the first error line or "".
std::string convert(const RawOptions& raw, const FlagReader& flags, RenderOptions& out) {
    const auto given = [&flags](const char* flag) { return flags.given(flag); };
    const auto unsignedFlag = [&flags](const char* flag, const std::string& text, std::uint32_t lo,
                                       std::uint32_t hi, std::uint32_t& value) {
        return flags.unsignedValue(flag, text, lo, hi, value);
    };
    const auto badValue = [&flags](const std::string& flag, const std::string& value,
                                   const std::string& why) { return flags.bad(flag, value, why); };
    auto vecFlag = [&](const char* flag, const std::string& text,
                       std::optional<glm::vec3>& value) -> std::string {
        if (!given(flag)) return {};
        glm::vec3 v(0.0f);
        if (std::string error = parseVec3(text, v); !error.empty()) {
            return badValue(flag, text, error);
        }
        value = v;
        return {};
    };
    auto pathFlag = [&](const char* flag, const std::string& text,
                        std::filesystem::path& value) -> std::string {
        if (!given(flag)) return {};
        if (text.empty()) return std::string(kProgram) + ": " + flag + ": empty file name";
        value = text;
        return {};
    };

    std::string error;
    if (given("--scene")) {
        if (raw.scene.empty()) return std::string(kProgram) + ": --scene: empty file name";
        out.scene = raw.scene;
    }
    if (!(error = unsignedFlag("--width", raw.width, 1, kMaxImageEdge, out.width)).empty()) {
        return error;
    }
    if (!(error = unsignedFlag("--height", raw.height, 1, kMaxImageEdge, out.height)).empty()) {
        return error;
    }
    if (!(error = vecFlag("--eye", raw.eye, out.eye)).empty()) return error;
    if (!(error = vecFlag("--target", raw.target, out.target)).empty()) return error;
    if (!(error = vecFlag("--up", raw.up, out.up)).empty()) return error;
    if (out.up && out.up->x == 0.0f && out.up->y == 0.0f && out.up->z == 0.0f) {
        return badValue("--up", raw.up, "the up vector is zero");
    }
    if (out.eye && out.target && *out.eye == *out.target) {
        return badValue("--eye", raw.eye, "same point as --target " + raw.target);
    }
    if (given("--fov")) {
        float fov = 0.0f;
        if (!(error = flags.floatValue("--fov", raw.fov, false, fov)).empty()) return error;
        if (!(fov > 0.0f && fov < 180.0f)) {
            return badValue("--fov", raw.fov, "expected degrees in (0, 180)");
        }
        out.fovYDegrees = fov;
    }
    for (const std::string& text : raw.lights) {
        LightSpec spec;
        if (std::string why = parseLightSpec(text, spec); !why.empty()) {
            return badValue("--light", text, why);
        }
        out.lightTexts.push_back(text);
        out.lights.push_back(spec);
    }
    if (!(error = flags.choice<ShadowRequest>("--shadows", raw.shadows,
                                              {{"off", ShadowRequest::kOff},
                                               {"hard", ShadowRequest::kHard},
                                               {"soft", ShadowRequest::kSoft}},
                                              out.shadows))
             .empty()) {
        return error;
    }
    if (!(error = unsignedFlag("--samples", raw.samples, 1, 65536, out.samples)).empty()) {
        return error;
    }
    if (!(error = unsignedFlag("--threads", raw.threads, 1, kMaxThreads, out.threads)).empty()) {
        return error;
    }
    if (!(error = unsignedFlag("--frames", raw.frames, 1, 1000000, out.frames)).empty()) {
        return error;
    }
    if (given("--time")) {
        float seconds = 0.0f;
        if (!(error = flags.floatValue("--time", raw.time, false, seconds)).empty()) return error;
        if (seconds < 0.0f) return badValue("--time", raw.time, "expected seconds >= 0");
        out.timeSeconds = seconds;
    }
    // Grid settings: an extension of the CONTRACT, for measuring cell sizes.
    const struct {
        const char* flag;
        const std::string& raw;
        std::uint32_t lo, hi;
        std::optional<std::uint32_t>& out;
    } grids[] = {{"--tile-size", raw.tileSize, 4, 512, out.tileSize},
                 {"--light-res", raw.cubeResolution, 1, 4096, out.cubeResolution},
                 {"--spot-res", raw.spotResolution, 1, 4096, out.spotResolution},
                 {"--soft-res", raw.softResolution, 1, 4096, out.softResolution},
                 {"--soft-slices", raw.softSlices, 1, 64, out.softSlices},
                 {"--soft-seed", raw.softSeed, 0, 0xffffffffu, out.softSeed}};
    for (const auto& g : grids) {
        if (!given(g.flag)) continue;
        std::uint32_t value = 0;
        if (!(error = unsignedFlag(g.flag, g.raw, g.lo, g.hi, value)).empty()) return error;
        g.out = value;
    }
    if (!(error = pathFlag("--out-color", raw.outColor, out.outColor)).empty()) return error;
    if (!(error = pathFlag("--out-depth", raw.outDepth, out.outDepth)).empty()) return error;
    if (!(error = pathFlag("--out-mask", raw.outMask, out.outMask)).empty()) return error;
    if (!(error =
              flags.choice<engine::ClosureOverride>("--closed", raw.closure,
                                                    {{"auto", engine::ClosureOverride::kAuto},
                                                     {"all", engine::ClosureOverride::kForceClosed},
                                                     {"none", engine::ClosureOverride::kForceOpen}},
                                                    out.closure))
             .empty()) {
        return error;
    }
    out.json = raw.json;
    out.denoise = raw.denoise;
    out.fixedLightRes = raw.fixedLightRes;
    out.temporal = raw.temporal;
    out.softRegularGrid = raw.softRegularGrid;
    return {};
}

}  // namespace

ParseOutcome parseCommandLine(int argc, const char* const* argv) {
    ParseOutcome outcome;
    RawOptions raw;
    CLI::App app{
        "Gnomon: exact hard shadows by ray tracing perspective grids (one headless frame, "
        "or many for timing).",
        kProgram};
    app.add_option("--scene", raw.scene, ".glb, .gltf or .obj (default: assets/courtyard.glb)");
    app.add_option("--width", raw.width, "image width in pixels (default 1920)");
    app.add_option("--height", raw.height, "image height in pixels (default 1200)");
    app.add_option("--eye", raw.eye, "camera position X,Y,Z (default: scene camera or bounds)");
    app.add_option("--target", raw.target, "point the camera looks at, X,Y,Z");
    app.add_option("--up", raw.up, "image up direction X,Y,Z");
    app.add_option("--fov", raw.fov, "vertical field of view in degrees");
    app.add_option("--light", raw.lights,
                   "repeatable: point:X,Y,Z | spot:X,Y,Z:DX,DY,DZ:ANGLE_DEG | dir:DX,DY,DZ | "
                   "rect:X,Y,Z:UX,UY,UZ:VX,VY,VZ | disk:X,Y,Z:NX,NY,NZ:RADIUS | "
                   "sphere:X,Y,Z:RADIUS, each optionally "
                   "ending :R,G,B (default: one point light above the scene)")
        ->allow_extra_args(false);
    app.add_option("--shadows", raw.shadows, "off | hard | soft (default hard)");
    app.add_option("--samples", raw.samples, "soft-shadow rays per pixel (default 8)");
    app.add_option("--threads", raw.threads, "worker threads (default: hardware threads)");
    app.add_option("--frames", raw.frames, "frames to render; outputs hold the last (default 1)");
    app.add_option("--time", raw.time,
                   "seconds >= 0: pose the scene's glTF animations at this time, each looped on "
                   "its own duration (default: the nodes as stored, no animation played)");
    // Defaults as the module states them (gnomon/options.h), so the help cannot fall behind.
    const gnomon::Options defaults;
    auto withDefault = [](const char* what, std::uint32_t value) {
        return std::string(what) + " (default " + std::to_string(value) + ")";
    };
    app.add_option("--tile-size", raw.tileSize,
                   withDefault("eye grid tile edge in pixels, 4..512", defaults.eyeTileSize));
    app.add_option("--light-res", raw.cubeResolution,
                   withDefault("cells per cube-face edge of point-light grids, 1..4096, where "
                               "adaptation starts (see --fixed-light-res)",
                               defaults.cubeFaceResolution));
    app.add_option("--spot-res", raw.spotResolution,
                   withDefault("cells per edge of spot-light grids, 1..4096, where adaptation "
                               "starts",
                               defaults.spotResolution));
    app.add_flag("--fixed-light-res", raw.fixedLightRes,
                 "build point and spot grids at exactly --light-res / --spot-res (default: down "
                 "to half of it where the triangles are large against the cells, up to twice it "
                 "where they are small)");
    app.add_option("--soft-res", raw.softResolution,
                   withDefault("cells per face edge of area-light soft-shadow grids, 1..4096",
                               defaults.softGridResolution));
    app.add_option("--soft-slices", raw.softSlices,
                   withDefault("fewest depth slices of area-light soft-shadow grids, 1..64 "
                               "(more, up to 16, where the casters reach deep)",
                               defaults.softGridSlices));
    app.add_option("--soft-seed", raw.softSeed, "soft-shadow sample scramble seed (default 0)");
    app.add_flag("--denoise", raw.denoise,
                 "edge-aware filter of the soft-shadow visibility (depth and normal guided)");
    app.add_flag("--temporal", raw.temporal,
                 "accumulate soft-shadow visibility over frames while nothing moves");
    app.add_flag("--soft-regular-grid", raw.softRegularGrid,
                 "also count the soft rays' cells in a regular grid of as many cells (Table 5)");
    app.add_option("--closed", raw.closure,
                   "auto | all | none: meshes treated as closed (front-face culled shadow "
                   "casters, back-face culled for eye rays); auto = edge-manifold check");
    app.add_option("--out-color", raw.outColor, "8-bit RGBA PNG");
    app.add_option("--out-depth", raw.outDepth, "one-channel PFM of eye distances");
    app.add_option("--out-mask", raw.outMask,
                   "binary PGM of light 0's shadow mask (light i: F_i.pgm beside it)");
    app.add_flag("--json", raw.json, "print one JSON object on the last stdout line");

    if (const CliExit exit = parseCli(app, argc, argv, kProgram, kExitBadInput); exit.exit) {
        outcome.action = ParseOutcome::Action::kExit;
        outcome.exitCode = exit.exitCode;
        outcome.message = exit.message;
        outcome.helpText = exit.helpText;
        return outcome;
    }
    if (std::string error = convert(raw, FlagReader(app, kProgram), outcome.options);
        !error.empty()) {
        outcome.action = ParseOutcome::Action::kExit;
        outcome.exitCode = kExitBadInput;
        outcome.message = oneLine(error);
    }
    return outcome;
}

std::string unsupportedRequest(const RenderOptions& options) {
    for (std::size_t i = 0; i < options.lights.size(); ++i) {
        gnomon::Light light;
        if (std::string why = toModuleLight(options.lights[i], light); !why.empty()) {
            return std::string(kProgram) + ": --light " + options.lightTexts[i] + ": " + why;
        }
    }
    return {};
}

}  // namespace gnomon::demo
