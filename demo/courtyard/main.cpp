// courtyard: the walkthrough demo. This file only orchestrates: parse -> (no display? say so)
// -> load the scene -> run in a window or headless. Every failure is one stderr line and a
// non-zero exit status (2: no display for a window).

#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "courtyard_cli.h"
#include "gnomon/engine/presenter.h"
#include "gnomon/engine/scene_loader.h"
#include "run_modes.h"
#include "scene_defaults.h"

#ifndef GNOMON_SOURCE_DIR
#define GNOMON_SOURCE_DIR ""
#endif

namespace gnomon::walkthrough {
namespace {

int run(int argc, char** argv) {
    const CourtyardParse parsed = parseCourtyardCommandLine(argc, argv);
    if (parsed.action == CourtyardParse::Action::kExit) {
        if (parsed.exitCode == 0) {
            std::cout << parsed.helpText;
        } else {
            std::cerr << parsed.message << '\n';
        }
        return parsed.exitCode;
    }
    const CourtyardOptions& options = parsed.options;
    // Before the scene loads, so the answer is immediate.
    if (!options.headless && !engine::displayAvailable()) {
        std::cerr << kNoDisplayLine << '\n';
        return kExitNoDisplay;
    }

    std::vector<std::filesystem::path> tried;
    const std::filesystem::path scenePath =
        demo::resolveScenePath(options.scene, GNOMON_SOURCE_DIR, tried);
    std::error_code ec;
    if (options.scene.empty() && !std::filesystem::exists(scenePath, ec)) {
        std::string where;
        for (const auto& path : tried)
            where += (where.empty() ? "" : ", ") + path.string();
        std::cerr << "courtyard: " << demo::kDefaultScene << ": default scene not found (looked at "
                  << where << "); pass --scene FILE\n";
        return kExitBadInput;
    }
    engine::LoadResult loaded = engine::loadScene(scenePath);
    if (!loaded.ok) {
        std::cerr << "courtyard: " << loaded.error << '\n';
        return kExitBadInput;
    }
    if (loaded.scene.instancedTriangleCount() == 0) {
        std::cerr << "courtyard: " << scenePath.string() << ": the scene has no triangles\n";
        return kExitBadInput;
    }
    for (const std::string& warning : loaded.warnings) {
        std::cerr << "courtyard: warning: " << warning << '\n';
    }
    const std::string sceneName = scenePath.filename().string();
    return options.headless ? runHeadless(loaded.scene, options, sceneName)
                            : runWindow(loaded.scene, options, sceneName);
}

}  // namespace
}  // namespace gnomon::walkthrough

int main(int argc, char** argv) {
    try {
        return gnomon::walkthrough::run(argc, argv);
    } catch (const std::exception& e) {
        std::cerr << "courtyard: error: " << e.what() << '\n';
    } catch (...) {
        std::cerr << "courtyard: error: unknown exception\n";
    }
    return 1;
}
