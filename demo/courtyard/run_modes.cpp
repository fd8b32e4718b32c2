#include "run_modes.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <thread>
#include <vector>

#include "cli_parse.h"
#include "gnomon/engine/image_io.h"
#include "gnomon/engine/presenter.h"
#include "run_report.h"
#include "walkthrough.h"

namespace gnomon::walkthrough {
namespace {

using Clock = std::chrono::steady_clock;

constexpr const char* kPrefix = "courtyard: ";

int fail(int status, const std::string& line) {
    std::cerr << kPrefix << line << '\n';
    return status;
}

std::uint32_t defaultThreads() {
    const unsigned hardware = std::thread::hardware_concurrency();
    return std::clamp<std::uint32_t>(hardware == 0 ? 1 : hardware, 1, 8);
}

WalkthroughConfig makeConfig(const CourtyardOptions& options, const std::string& sceneName,
                             bool window) {
    WalkthroughConfig config;
    config.settings.threads =
        static_cast<int>(options.threads != 0 ? options.threads : defaultThreads());
    config.settings.shadows = options.shadows;
    config.settings.softSamples = static_cast<int>(options.samples);
    config.settings.showUi = options.ui;
    config.settings.view = options.view;
    config.startSeconds = options.start;
    config.window = window;
    config.keepRecords = true;
    config.sceneName = sceneName;
    return config;
}

// Reads each composed frame back and writes it as DIR/frame_NNNN.png.
class FrameWriter {
public:
    explicit FrameWriter(std::filesystem::path dir) : dir_(std::move(dir)) {}

    // "" or the reason the directory cannot be used.
    std::string prepare() const {
        std::error_code ec;
        std::filesystem::create_directories(dir_, ec);
        if (ec) return "--out " + dir_.string() + ": cannot create the directory: " + ec.message();
        return {};
    }

    void capture(engine::Presenter& presenter) {
        const Clock::time_point start = Clock::now();
        engine::FramebufferSize size;
        presenter.readPixels(pixels_, size);
        if (error_.empty()) {
            error_ = engine::writePng(framePath(dir_, written_), pixels_.data(), size.width,
                                      size.height);
            if (error_.empty()) ++written_;
        }
        times_.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    }

    const std::string& error() const { return error_; }
    std::size_t written() const { return written_; }
    double medianMs() const {
        std::vector<double> t = times_;
        if (t.empty()) return 0.0;
        std::sort(t.begin(), t.end());
        return t[t.size() / 2];
    }

private:
    std::filesystem::path dir_;
    std::vector<std::uint8_t> pixels_;
    std::size_t written_ = 0;
    std::string error_;
    std::vector<double> times_;
};

RunFacts facts(const Walkthrough& walk, const CourtyardOptions& options, const std::string& mode,
               const std::string& sceneName) {
    RunFacts f;
    f.mode = mode;
    f.scene = walk.sceneName().empty() ? sceneName : walk.sceneName();  // after any load
    f.triangles = walk.triangleCount();
    f.threads = walk.session().threads();
    f.shadows = demo::shadowModeName(options.shadows);
    f.animatedProps = walk.props().animatedCount();
    f.animations = walk.session().animationCount();
    f.skinnedMeshes = walk.session().skinnedCount();
    f.lightResolutions = walk.lightResolutions();
    return f;
}

void report(RunFacts f, const Walkthrough& walk, const FrameWriter* writer, bool json) {
    if (writer != nullptr) {
        f.framesWritten = writer->written();
        f.writeMs = writer->medianMs();
    }
    std::cout << runSummary(f, walk.records());
    if (json) std::cout << runJson(f, walk.records()).dump() << std::endl;
}

}  // namespace

std::filesystem::path framePath(const std::filesystem::path& dir, std::size_t frame) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04zu.png", frame);
    return dir / name;
}

int runHeadless(engine::Scene& scene, const CourtyardOptions& options,
                const std::string& sceneName) {
    const std::uint32_t frames = options.frames != 0 ? options.frames : kDefaultHeadlessFrames;
    FrameWriter writer(options.out.empty() ? std::filesystem::path(kDefaultOutDir) : options.out);
    if (std::string problem = writer.prepare(); !problem.empty()) {
        return fail(kExitBadInput, problem);
    }
    engine::PresenterOptions presenterOptions;
    presenterOptions.width = options.width;
    presenterOptions.height = options.height;
    presenterOptions.ui = options.ui;
    engine::PresenterResult made = engine::createHeadlessPresenter(presenterOptions);
    if (!made.presenter) return fail(kExitBadInput, "headless OpenGL: " + made.message);

    Walkthrough walk(scene, makeConfig(options, sceneName, false));
    for (std::uint32_t i = 0; i < frames; ++i) {
        if (i > 0) walk.advance(options.timeStep);
        const gnomon::RenderResult result =
            walk.frame(*made.presenter, [&](engine::Presenter& p) { writer.capture(p); });
        if (!result.ok())
            return fail(kExitBadInput, "frame " + std::to_string(i) + ": " + result.message);
        if (!writer.error().empty()) return fail(kExitBadInput, writer.error());
    }
    RunFacts f = facts(walk, options, "headless", sceneName);
    f.outDir = (options.out.empty() ? std::filesystem::path(kDefaultOutDir) : options.out).string();
    const gnomon::Options used = walk.session().options();
    f.tileSize = used.eyeTileSize;
    f.cubeResolution = used.cubeFaceResolution;
    f.spotResolution = used.spotResolution;
    report(f, walk, &writer, options.json);
    return 0;
}

int runWindow(engine::Scene& scene, const CourtyardOptions& options, const std::string& sceneName) {
    engine::PresenterOptions presenterOptions;
    presenterOptions.width = options.width;
    presenterOptions.height = options.height;
    presenterOptions.title = "Gnomon - courtyard walkthrough";
    presenterOptions.ui = options.ui;
    presenterOptions.vsync = options.vsync;
    engine::PresenterResult made = engine::createWindowPresenter(presenterOptions);
    if (made.status == engine::PresenterStatus::kNoDisplay) {
        std::cerr << kNoDisplayLine << '\n';
        return kExitNoDisplay;
    }
    if (!made.presenter) return fail(kExitBadInput, "window: " + made.message);
    std::optional<FrameWriter> writer;
    if (!options.out.empty()) {
        writer.emplace(options.out);
        if (std::string problem = writer->prepare(); !problem.empty()) {
            return fail(kExitBadInput, problem);
        }
    }

    Walkthrough walk(scene, makeConfig(options, sceneName, true));
    std::string lastFailure;
    Clock::time_point last = Clock::now();
    for (std::uint32_t i = 0; options.frames == 0 || i < options.frames; ++i) {
        if (made.presenter->shouldClose() || walk.quitRequested()) break;
        const Clock::time_point now = Clock::now();
        if (i > 0) walk.advance(std::chrono::duration<double>(now - last).count());
        last = now;
        std::function<void(engine::Presenter&)> capture;
        if (writer) capture = [&](engine::Presenter& p) { writer->capture(p); };
        const gnomon::RenderResult result = walk.frame(*made.presenter, capture);
        // The panel shows the module's message; stderr gets each new failure once.
        if (!result.ok() && result.message != lastFailure) {
            std::cerr << kPrefix << "frame " << i << ": " << result.message << '\n';
        }
        lastFailure = result.ok() ? std::string() : result.message;
        if (writer && !writer->error().empty()) return fail(kExitBadInput, writer->error());
        if (made.presenter->framebufferSize().width == 0) {
            std::this_thread::sleep_for(std::chrono::milliseconds(30));  // minimised
        }
    }
    RunFacts f = facts(walk, options, "window", sceneName);
    if (writer) f.outDir = options.out.string();
    const gnomon::Options used = walk.session().options();
    f.tileSize = used.eyeTileSize;
    f.cubeResolution = used.cubeFaceResolution;
    f.spotResolution = used.spotResolution;
    report(f, walk, writer ? &*writer : nullptr, options.json);
    return 0;
}

}  // namespace gnomon::walkthrough
