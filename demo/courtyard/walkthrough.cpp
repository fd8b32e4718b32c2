#include "walkthrough.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string_view>

#include "demo_panel.h"

namespace gnomon::walkthrough {
namespace {

using Clock = std::chrono::steady_clock;

double msBetween(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

gnomon::Options moduleOptions(const Settings& s) {
    gnomon::Options options;
    options.shadows = s.shadows;
    options.softSamples = static_cast<std::uint32_t>(std::clamp(s.softSamples, 1, 64));
    options.softDenoise = s.softDenoise;
    options.softTemporal = s.softTemporal;
    options.cubeFaceResolution = static_cast<std::uint32_t>(std::max(s.cubeResolution, 1));
    options.spotResolution = static_cast<std::uint32_t>(std::max(s.spotResolution, 1));
    options.eyeTileSize = static_cast<std::uint32_t>(std::max(s.tileSize, 1));
    return options;
}

bool sameOptions(const gnomon::Options& a, const gnomon::Options& b) {
    return a.shadows == b.shadows && a.cubeFaceResolution == b.cubeFaceResolution &&
           a.spotResolution == b.spotResolution && a.eyeTileSize == b.eyeTileSize &&
           a.softSamples == b.softSamples && a.softDenoise == b.softDenoise &&
           a.softTemporal == b.softTemporal;
}

std::uint32_t scaled(std::uint32_t size, float scale) {
    return size == 0
               ? 0
               : std::max<std::uint32_t>(
                     1, static_cast<std::uint32_t>(std::lround(static_cast<double>(size) * scale)));
}

}  // namespace

std::optional<std::size_t> rejectedLight(const std::string& message) {
    constexpr std::string_view kPrefix = "lights[";
    if (message.rfind(kPrefix, 0) != 0) return std::nullopt;
    std::size_t i = 0, pos = kPrefix.size();
    if (pos >= message.size() || message[pos] < '0' || message[pos] > '9') return std::nullopt;
    for (; pos < message.size() && message[pos] >= '0' && message[pos] <= '9'; ++pos) {
        i = 10 * i + static_cast<std::size_t>(message[pos] - '0');
    }
    if (pos >= message.size() || message[pos] != ']') return std::nullopt;
    return i;
}

Walkthrough::Walkthrough(engine::Scene& scene, const WalkthroughConfig& config)
    : config_(config),
      settings_(config.settings),
      scene_(&scene),
      sceneBounds_(scene.worldBounds()),
      props_(scene, courtyardMotions()),
      session_(scene, static_cast<std::uint32_t>(std::max(config.settings.threads, 1)),
               moduleOptions(config.settings),
               [this](engine::Scene& s, double seconds) { props_.apply(s, seconds); }),
      rig_(LightRig::courtyard()),
      path_(courtyardWaypoints(), kWalkSpeed, kCourtyardFocus, kCourtyardFocusWeight),
      walkSeconds_(config.startSeconds),
      animSeconds_(config.startSeconds) {}

bool Walkthrough::loadScene(const std::filesystem::path& path) {
    // The frame size the bounds view frames: the last frame's, else the window's usual shape.
    const FrameRecord* last = history_.empty() ? nullptr : &history_.last();
    SceneLoadAttempt attempt =
        prepareScene(path, config_.fovYDegrees, last ? last->width : 16, last ? last->height : 9);
    sceneStatus_ = SceneLoadStatus{};
    sceneStatus_.attempted = true;
    sceneStatus_.path = attempt.path;
    sceneStatus_.warnings = attempt.warnings.size();
    if (!attempt.warnings.empty()) sceneStatus_.firstWarning = attempt.warnings.front();
    if (!attempt.ok()) {
        sceneStatus_.error = attempt.error;
        return false;  // nothing else touched: the last good scene keeps rendering
    }

    // Nothing below fails on bad input. Order matters: the props and the frame loop move to
    // the new scene before the old one (if owned) is released.
    PreparedScene& next = *attempt.scene;
    // What the load replaces stays alive until the new scene's first frame succeeds. Two loads
    // before that keep the older state, the last one proven to render.
    if (!previous_) {
        previous_.emplace(SceneState{.scene = scene_,
                                     .owned = std::move(owned_),
                                     .bounds = sceneBounds_,
                                     .view = sceneView_,
                                     .mode = mode_,
                                     .name = config_.sceneName,
                                     .rig = rig_,
                                     .lastGood = lastGood_,
                                     .props = props_,
                                     .flySpeedScale = fly_.speedScale});
    }
    const RigPlacement placement = placementBetween(sceneBounds_, next.bounds);
    placeRig(rig_, placement);
    for (std::optional<gnomon::Light>& good : lastGood_) {
        if (good) good = placeLight(*good, placement);
    }
    lightErrors_.assign(lightErrors_.size(), std::string());
    fly_.speedScale *= placement.scale;
    props_ = PropAnimator(*next.scene, courtyardMotions());
    session_.setScene(*next.scene);
    owned_ = std::move(next.scene);
    scene_ = owned_.get();
    sceneBounds_ = next.bounds;
    sceneView_ = next.view;
    mode_ = CameraMode::kView;
    config_.sceneName = next.name;
    moduleMessage_.clear();
    sceneStatus_.ok = true;
    sceneStatus_.viewSource = next.viewSource;
    return true;
}

void Walkthrough::restorePrevious(const std::string& moduleMessage) {
    SceneState p = std::move(*previous_);
    previous_.reset();
    // The loop moves back before the failed scene is released.
    props_ = std::move(p.props);
    session_.setScene(*p.scene);
    owned_ = std::move(p.owned);
    scene_ = p.scene;
    sceneBounds_ = p.bounds;
    sceneView_ = p.view;
    mode_ = p.mode;
    config_.sceneName = p.name;
    rig_ = std::move(p.rig);
    lastGood_ = std::move(p.lastGood);
    fly_.speedScale = p.flySpeedScale;
    sceneStatus_.ok = false;
    sceneStatus_.viewSource.clear();
    sceneStatus_.error = sceneStatus_.path + ": its first frame failed (" + moduleMessage +
                         "); kept " + config_.sceneName;
}

gnomon::Camera Walkthrough::stillCamera(std::uint32_t width, std::uint32_t height) const {
    if (!sceneView_) return path_.camera(walkSeconds_, config_.fovYDegrees, width, height);
    gnomon::Camera camera = *sceneView_;
    camera.width = width;
    camera.height = height;
    return camera;
}

void Walkthrough::advance(double seconds) {
    lastStep_ = seconds;
    if (settings_.paused) return;
    animSeconds_ += seconds;
    if (mode_ == CameraMode::kPath) walkSeconds_ += seconds;
}

void Walkthrough::handleInput(const engine::InputState& input) {
    using engine::Key;
    if (input.wasPressed(Key::kEscape)) quit_ = true;
    if (input.wasPressed(Key::kF1)) settings_.showUi = !settings_.showUi;
    const bool keyboard = !input.uiWantsKeyboard;
    const bool mouse = !input.uiWantsMouse || input.rightButton;
    if (keyboard && input.wasPressed(Key::kP)) {
        mode_ = homeMode();
        return;
    }
    // Any other key, or turning with the mouse, takes over from the walkthrough where it is.
    const bool otherKey = input.anyKeyPressed && !input.wasPressed(Key::kEscape) &&
                          !input.wasPressed(Key::kF1) && !input.wasPressed(Key::kP);
    if (mode_ != CameraMode::kFly && ((keyboard && otherKey) || (mouse && input.rightButton))) {
        const gnomon::Camera at = stillCamera(1, 1);
        fly_.lookAt(at.eye, at.target);
        mode_ = CameraMode::kFly;
    }
    if (mode_ != CameraMode::kFly) return;
    FlyInput fly;
    if (keyboard) {
        const auto axis = [&](Key plus, Key minus) {
            return (input.isDown(plus) ? 1.0f : 0.0f) - (input.isDown(minus) ? 1.0f : 0.0f);
        };
        fly.forward = axis(Key::kW, Key::kS);
        fly.right = axis(Key::kD, Key::kA);
        fly.up = std::clamp(axis(Key::kE, Key::kQ) + (input.isDown(Key::kSpace) ? 1.0f : 0.0f),
                            -1.0f, 1.0f);
        fly.fast = input.isDown(Key::kShift);
    }
    if (mouse && input.rightButton) fly.look = input.mouseDelta;
    fly_.update(fly, static_cast<float>(std::min(lastStep_, 0.25)));
}

void Walkthrough::applySettings() {
    settings_.threads = std::clamp(settings_.threads, 1, 8);
    settings_.renderScale = std::clamp(settings_.renderScale, 0.25f, 1.0f);
    session_.setThreads(static_cast<std::uint32_t>(settings_.threads));
    const gnomon::Options wanted = moduleOptions(settings_);
    if (!sameOptions(wanted, session_.options())) session_.setOptions(wanted);
}

gnomon::Camera Walkthrough::currentCamera(std::uint32_t width, std::uint32_t height) {
    lastCamera_ = mode_ == CameraMode::kFly ? fly_.camera(config_.fovYDegrees, width, height)
                                            : stillCamera(width, height);
    return lastCamera_;
}

gnomon::RenderResult Walkthrough::traceFrame(const gnomon::Camera& camera, FrameRecord& record) {
    rig_.animate(animSeconds_);
    frameLights_ = rig_.enabledLights();
    frameRigIndex_ = rig_.enabledIndices();
    const std::size_t rigCount = rig_.lights().size();
    lastGood_.resize(rigCount);
    lightErrors_.assign(rigCount, std::string());
    gnomon::RenderResult result;
    // Each rejected light is replaced by its last accepted value and the frame retried:
    // validation comes first in the module, so a rejected attempt costs next to nothing.
    for (std::size_t attempt = 0; attempt <= rigCount; ++attempt) {
        result = session_.render(animSeconds_, camera, frameLights_, settings_.view,
                                 static_cast<std::size_t>(std::max(settings_.maskLight, 0)),
                                 record.trace);
        if (result.status != gnomon::Status::kInvalidArgument) break;
        const std::optional<std::size_t> bad = rejectedLight(result.message);
        if (!bad || *bad >= frameLights_.size()) break;
        const std::size_t r = frameRigIndex_[*bad];
        if (!lightErrors_[r].empty()) break;  // its last good value was rejected too
        lightErrors_[r] = result.message;
        if (lastGood_[r]) {
            frameLights_[*bad] = *lastGood_[r];
        } else {
            frameLights_.erase(frameLights_.begin() + static_cast<std::ptrdiff_t>(*bad));
            frameRigIndex_.erase(frameRigIndex_.begin() + static_cast<std::ptrdiff_t>(*bad));
        }
    }
    if (result.ok()) {
        for (std::size_t k = 0; k < frameLights_.size(); ++k)
            lastGood_[frameRigIndex_[k]] = frameLights_[k];
    }
    return result;
}

gnomon::RenderResult Walkthrough::frame(engine::Presenter& presenter,
                                        const std::function<void(engine::Presenter&)>& capture) {
    const Clock::time_point start = Clock::now();
    presenter.beginFrame();
    if (requested_) {
        const std::string path = std::move(*requested_);
        requested_.reset();
        loadScene(path);
    }
    handleInput(presenter.input());
    applySettings();

    FrameRecord record;
    const engine::FramebufferSize framebuffer = presenter.framebufferSize();
    const float scale = config_.window ? settings_.renderScale : 1.0f;
    const std::uint32_t width = scaled(framebuffer.width, scale);
    const std::uint32_t height = scaled(framebuffer.height, scale);
    gnomon::Camera camera = currentCamera(width, height);
    gnomon::RenderResult result;
    Clock::time_point traced = start;
    const bool trace = width > 0 && height > 0;  // 0 x 0 while a window is minimised
    if (trace) {
        result = traceFrame(camera, record);
        if (previous_ && !result.ok()) {
            // A scene that loaded but that the module cannot trace (say its eye grid is over
            // Options::maxGridReferences): back to the last good one, traced in this frame.
            restorePrevious(result.message);
            camera = currentCamera(width, height);
            record = FrameRecord{};
            result = traceFrame(camera, record);
        }
        if (result.ok()) previous_.reset();  // the new scene is proven: let the old one go
        const std::vector<gnomon::Light>& lights = frameLights_;
        moduleMessage_ = result.message;
        traced = Clock::now();
        if (result.ok()) presenter.uploadImage(session_.image(), width, height);
        record.width = width;
        record.height = height;
        record.lights = lights.size();
    }
    const Clock::time_point uploaded = Clock::now();
    if (settings_.showUi) {
        const gnomon::FrameStats* stats = trace ? &record.trace.module : nullptr;
        presenter.drawUi([&] { drawPanel(presenter, camera, stats); });
    }
    presenter.endFrame();
    const Clock::time_point composed = Clock::now();
    if (capture) capture(presenter);
    const Clock::time_point captured = Clock::now();
    presenter.present();
    const Clock::time_point presented = Clock::now();

    record.uploadMs = msBetween(traced, uploaded);
    record.uiMs = msBetween(uploaded, composed);
    record.presentMs = msBetween(captured, presented);
    record.frameMs = msBetween(start, composed) + record.presentMs;
    if (!trace) return result;  // nothing measured worth keeping
    // Kept records hold numbers only: the module's per-light and per-tile views point into a
    // ShadowSystem that the next frame rewrites (or a rebuild destroys).
    lightResolutions_.clear();
    for (const gnomon::LightStats& light : record.trace.module.lights)
        lightResolutions_.push_back(light.resolution);
    record.trace.module.lights = {};
    record.trace.module.eyeTileTriangles = {};
    history_.push(record);
    if (config_.keepRecords && records_.size() < kMaxRecords) records_.push_back(record);
    return result;
}

void Walkthrough::drawPanel(const engine::Presenter& presenter, const gnomon::Camera& camera,
                            const gnomon::FrameStats* frameStats) {
    PanelModel model{.settings = settings_,
                     .rig = rig_,
                     .mode = mode_,
                     .home = homeMode(),
                     .history = history_,
                     .frameStats = frameStats,
                     .options = session_.options(),
                     .threadsInUse = session_.threads(),
                     .triangles = session_.triangleCount(),
                     .animatedProps = props_.animatedCount(),
                     .animations = session_.animationCount(),
                     .skinnedMeshes = session_.skinnedCount(),
                     .camera = camera,
                     .walkSeconds = std::fmod(walkSeconds_, path_.period()),
                     .walkPeriod = path_.period(),
                     .scene = config_.sceneName,
                     .presenter = presenter.description(),
                     .moduleMessage = moduleMessage_,
                     .window = config_.window,
                     .frameRigIndex = frameRigIndex_,
                     .lightErrors = lightErrors_,
                     .heatTop = session_.heatTop(),
                     .scenePath = scenePathField_,
                     .sceneRequest = requested_,
                     .sceneStatus = sceneStatus_};
    walkthrough::drawPanel(model);
}

}  // namespace gnomon::walkthrough
