// gnomon-render: one headless frame (or many, for timing) of CONTRACT.md. This file only
// orchestrates: parse -> check outputs -> load -> choose camera and lights -> render -> write
// -> report. Every failure is one stderr line and a non-zero exit status.

#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli_options.h"
#include "gnomon/engine/frame_loop.h"
#include "gnomon/engine/job_system.h"
#include "gnomon/engine/scene_loader.h"
#include "json_report.h"
#include "output_files.h"
#include "scene_defaults.h"

#ifndef GNOMON_SOURCE_DIR
#define GNOMON_SOURCE_DIR ""
#endif

namespace gnomon::demo {
namespace {

constexpr const char* kPrefix = "gnomon-render: ";

int fail(int status, const std::string& line) {
    std::cerr << kPrefix << line << '\n';
    return status;
}

std::string formatVec3(const glm::vec3& v) {
    char text[96];
    std::snprintf(text, sizeof text, "%g,%g,%g", v.x, v.y, v.z);
    return text;
}

// The scene's camera (or a view of its bounds), with each camera flag overriding its part.
gnomon::Camera chooseCamera(const RenderOptions& options, const engine::Scene& scene,
                            const engine::Bounds& bounds, std::string& source) {
    gnomon::Camera camera;
    if (sceneCamera(scene, camera)) {
        source = "scene camera";
    } else {
        camera = boundsCamera(bounds, options.fovYDegrees.value_or(60.0f), options.width,
                              options.height);
        source = "view of the scene bounds";
    }
    if (options.eye) camera.eye = *options.eye;
    if (options.target) camera.target = *options.target;
    if (options.up) camera.up = *options.up;
    if (options.fovYDegrees) camera.fovYDegrees = *options.fovYDegrees;
    camera.width = options.width;
    camera.height = options.height;
    return camera;
}

std::string cameraFlags(const RenderOptions& options, const gnomon::Camera& camera,
                        const std::string& source) {
    std::string flags;
    if (options.eye) flags += " --eye " + formatVec3(camera.eye);
    if (options.target) flags += " --target " + formatVec3(camera.target);
    if (options.up) flags += " --up " + formatVec3(camera.up);
    return flags.empty() ? source : flags.substr(1);
}

int run(int argc, char** argv) {
    ParseOutcome parsed = parseCommandLine(argc, argv);
    if (parsed.action == ParseOutcome::Action::kExit) {
        if (parsed.exitCode == 0) {
            std::cout << parsed.helpText;
        } else {
            std::cerr << parsed.message << '\n';
        }
        return parsed.exitCode;
    }
    const RenderOptions& options = parsed.options;
    if (std::string message = unsupportedRequest(options); !message.empty()) {
        std::cerr << message << '\n';
        return kExitUnsupported;
    }

    const std::size_t lightCount = options.lights.empty() ? 1 : options.lights.size();
    const std::vector<OutputRequest> outputs =
        outputRequests(options.outColor, options.outDepth, options.outMask, lightCount);
    if (std::string problem = checkOutputs(outputs); !problem.empty()) {
        return fail(kExitBadInput, problem);
    }

    std::vector<std::filesystem::path> tried;
    const std::filesystem::path scenePath =
        resolveScenePath(options.scene, GNOMON_SOURCE_DIR, tried);
    std::error_code ec;
    if (options.scene.empty() && !std::filesystem::exists(scenePath, ec)) {
        std::string where;
        for (const auto& path : tried)
            where += (where.empty() ? "" : ", ") + path.string();
        return fail(kExitBadInput, std::string(kDefaultScene) +
                                       ": default scene not found (looked at " + where +
                                       "); pass --scene FILE");
    }
    engine::LoadOptions loadOptions;
    loadOptions.closure = options.closure;
    engine::LoadResult loaded = engine::loadScene(scenePath, loadOptions);
    if (!loaded.ok) return fail(kExitBadInput, loaded.error);
    engine::Scene& scene = loaded.scene;
    if (scene.instancedTriangleCount() == 0) {
        // Still one line: the loader's warnings usually say why nothing was left.
        std::string line = scenePath.string() + ": the scene has no triangles to render";
        if (!loaded.warnings.empty()) {
            line += " (" + std::to_string(loaded.warnings.size()) +
                    " loader warning(s), first: " + loaded.warnings.front() + ")";
        }
        return fail(kExitBadInput, line);
    }
    const engine::Bounds bounds = scene.worldBounds();

    std::string cameraSource;
    gnomon::Camera camera = chooseCamera(options, scene, bounds, cameraSource);
    // Only an up given with --up is kept when the view runs straight along it (an error);
    // a default up is a convention, replaced (docs/robustness.md).
    const bool upReplaced = !options.up && replaceParallelUp(camera);
    if (std::string problem = cameraProblem(camera); !problem.empty()) {
        return fail(kExitBadInput, cameraFlags(options, camera, cameraSource) + ": " + problem);
    }
    // Printed once every input check has passed, so a rejected run stays one stderr line.
    if (upReplaced) {
        std::cerr << kPrefix << "note: the view runs along the default up; using --up "
                  << formatVec3(camera.up) << '\n';
    }
    for (const std::string& warning : loaded.warnings) {
        std::cerr << kPrefix << "warning: " << warning << '\n';
    }
    std::vector<gnomon::Light> lights;
    for (const LightSpec& spec : options.lights) {
        gnomon::Light light;
        toModuleLight(spec, light);  // every form was checked by unsupportedRequest
        lights.push_back(light);
    }
    if (lights.empty()) lights.push_back(defaultLight(bounds));

    engine::JobSystem jobs(options.threads);
    gnomon::Options moduleOptions;
    moduleOptions.shadows = options.shadows == ShadowRequest::kOff    ? gnomon::ShadowMode::kOff
                            : options.shadows == ShadowRequest::kSoft ? gnomon::ShadowMode::kSoft
                                                                      : gnomon::ShadowMode::kHard;
    moduleOptions.softSamples = options.samples;
    if (options.softResolution) moduleOptions.softGridResolution = *options.softResolution;
    if (options.softSlices) moduleOptions.softGridSlices = *options.softSlices;
    if (options.softSeed) moduleOptions.softSeed = *options.softSeed;
    moduleOptions.softDenoise = options.denoise;
    moduleOptions.softTemporal = options.temporal;
    moduleOptions.softRegularGridStats = options.softRegularGrid;
    if (options.tileSize) moduleOptions.eyeTileSize = *options.tileSize;
    if (options.cubeResolution) moduleOptions.cubeFaceResolution = *options.cubeResolution;
    if (options.spotResolution) moduleOptions.spotResolution = *options.spotResolution;
    moduleOptions.adaptLightResolution = !options.fixedLightRes;
    engine::FrameLoop loop(scene, jobs, moduleOptions);
    // --time: every frame shows the same pose, so the outputs do not depend on --frames.
    loop.playAnimations = options.timeSeconds.has_value();
    loop.animationWrap = engine::AnimationWrap::kLoop;
    const double poseSeconds = options.timeSeconds.value_or(0.0);

    const std::size_t pixels = std::size_t{options.width} * options.height;
    std::vector<std::uint8_t> color(pixels * 4);
    std::vector<float> depth(pixels);
    std::vector<std::uint8_t> masks(pixels * lights.size());
    gnomon::FrameOutput frame;
    frame.color = color.data();
    frame.depth = depth.data();
    frame.masks = masks.data();

    RunReport report;
    report.frames.resize(options.frames);
    for (std::uint32_t i = 0; i < options.frames; ++i) {
        const gnomon::RenderResult result =
            loop.runFrame(poseSeconds, camera, lights, frame, report.frames[i]);
        if (!result.ok()) return fail(kExitBadInput, result.message);
        if (i == 0 && !result.message.empty())
            std::cerr << kPrefix << "note: " << result.message << '\n';
    }
    // Copied now: FrameStats::lights points into the shadow system, valid until its next frame.
    for (const gnomon::LightStats& light : report.frames.back().module.lights)
        report.lightResolutions.push_back(light.resolution);
    if (std::string error = writeOutputs(outputs, frame, options.width, options.height);
        !error.empty()) {
        return fail(kExitBadInput, error);
    }

    const gnomon::Options& used = loop.shadowSystem().options();
    report.scene = scenePath.string();
    report.triangles = loop.triangleCount();
    report.width = options.width;
    report.height = options.height;
    report.threads = jobs.workerCount();
    report.lights = lights.size();
    report.shadows = used.shadows == gnomon::ShadowMode::kOff    ? "off"
                     : used.shadows == gnomon::ShadowMode::kSoft ? "soft"
                                                                 : "hard";
    report.softSamples = used.softSamples;
    report.tileSize = used.eyeTileSize;
    report.lightGridResolution = used.cubeFaceResolution;
    report.spotGridResolution = used.spotResolution;
    report.warnings = loaded.warnings.size();
    if (options.json) {
        std::cout << jsonReport(report).dump() << std::endl;
    } else {
        const bool allFlags = options.eye && options.target && options.up && options.fovYDegrees;
        const bool someFlags = options.eye || options.target || options.up || options.fovYDegrees;
        std::cout << humanSummary(report) << "camera: "
                  << (allFlags    ? std::string("from the flags")
                      : someFlags ? cameraSource + " with flag overrides"
                                  : cameraSource)
                  << " (eye " << formatVec3(camera.eye) << ", target " << formatVec3(camera.target)
                  << ", fov " << camera.fovYDegrees << ")\n";
        if (!loaded.warnings.empty()) {
            std::cout << loaded.warnings.size() << " loader warning(s), printed on stderr\n";
        }
        for (const OutputRequest& output : outputs) {
            std::cout << "wrote " << output.path.string() << '\n';
        }
    }
    return 0;
}

}  // namespace
}  // namespace gnomon::demo

int main(int argc, char** argv) {
    try {
        return gnomon::demo::run(argc, argv);
    } catch (const std::exception& e) {
        std::cerr << "gnomon-render: error: " << e.what() << '\n';
    } catch (...) {
        std::cerr << "gnomon-render: error: unknown exception\n";
    }
    return 1;
}
