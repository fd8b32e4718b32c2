#include "trace_session.h"

#include <algorithm>

namespace gnomon::walkthrough {

TraceSession::TraceSession(engine::Scene& scene, std::uint32_t threads,
                           const gnomon::Options& options,
                           std::function<void(engine::Scene&, double)> onUpdate)
    : scene_(&scene), onUpdate_(std::move(onUpdate)) {
    jobs_ = std::make_unique<engine::JobSystem>(threads);
    makeLoop(options);
}

void TraceSession::makeLoop(const gnomon::Options& options) {
    loop_ = std::make_unique<engine::FrameLoop>(*scene_, *jobs_, options);
    // The scene's own glTF animations, looped; the demo's prop motions (onUpdate) come after.
    loop_->playAnimations = true;
    loop_->animationWrap = engine::AnimationWrap::kLoop;
    loop_->onUpdate = onUpdate_;
}

void TraceSession::setThreads(std::uint32_t threads) {
    threads = std::max<std::uint32_t>(threads, 1);
    if (threads == jobs_->workerCount()) return;
    const gnomon::Options options = loop_->shadowSystem().options();
    loop_.reset();  // it refers to the old pool
    jobs_ = std::make_unique<engine::JobSystem>(threads);
    makeLoop(options);
}

void TraceSession::setScene(engine::Scene& scene) {
    const gnomon::Options options = loop_->shadowSystem().options();
    loop_.reset();  // it refers to the old scene
    scene_ = &scene;
    makeLoop(options);
}

void TraceSession::setOptions(const gnomon::Options& options) {
    loop_->shadowSystem().setOptions(options);
}

gnomon::RenderResult TraceSession::render(double seconds, const gnomon::Camera& camera,
                                          std::span<const gnomon::Light> lights, DebugView view,
                                          std::size_t maskLight, engine::FrameTimings& timings) {
    const std::size_t pixels = std::size_t{camera.width} * camera.height;
    const ViewOutputs needs = outputsFor(view);
    color_.resize(pixels * 4);
    depth_.resize(needs.depth ? pixels : 0);
    masks_.resize(needs.masks ? pixels * lights.size() : 0);
    triangleIds_.resize(needs.triangleIds ? pixels : 0);
    kinds_.resize(needs.queryKinds ? pixels * lights.size() : 0);
    cellRefs_.resize(needs.cellRefs ? pixels * lights.size() : 0);

    gnomon::FrameOutput output;
    output.color = color_.data();
    output.depth = needs.depth ? depth_.data() : nullptr;
    output.masks = needs.masks && !lights.empty() ? masks_.data() : nullptr;
    output.triangleIds = needs.triangleIds ? triangleIds_.data() : nullptr;
    output.shadowQueryKinds = needs.queryKinds && !lights.empty() ? kinds_.data() : nullptr;
    output.lightCellRefs = needs.cellRefs && !lights.empty() ? cellRefs_.data() : nullptr;
    const gnomon::RenderResult result = loop_->runFrame(seconds, camera, lights, output, timings);
    width_ = camera.width;
    height_ = camera.height;
    shown_ = color_.data();
    heatTop_ = 0;
    if (!result.ok()) return result;

    if (view == DebugView::kColor || (perLightView(view) && lights.empty())) return result;
    debug_.resize(pixels * 4);
    const std::size_t light = lights.empty() ? 0 : std::min(maskLight, lights.size() - 1);
    const std::uint8_t* kinds = kinds_.empty() ? nullptr : kinds_.data() + light * pixels;
    switch (view) {
        case DebugView::kDepth:
            depthToRgba(depth_.data(), pixels, debug_.data());
            break;
        case DebugView::kMask:
            maskToRgba(masks_.data() + light * pixels, pixels, debug_.data());
            break;
        case DebugView::kTriangleId:
            triangleIdsToRgba(triangleIds_.data(), pixels, debug_.data());
            break;
        case DebugView::kQueryKinds:
            queryKindsToRgba(kinds, pixels, debug_.data());
            break;
        case DebugView::kEarlyOut:
            highlightKindToRgba(kinds, std::uint8_t(gnomon::ShadowQueryKind::kEarlyLit), pixels,
                                debug_.data());
            break;
        case DebugView::kBackFacing:
            highlightKindToRgba(kinds, std::uint8_t(gnomon::ShadowQueryKind::kFacesAway), pixels,
                                debug_.data());
            break;
        case DebugView::kCellOccupancy:
            heatTop_ =
                cellRefsToRgba(cellRefs_.data() + light * pixels, kinds, pixels, debug_.data());
            break;
        case DebugView::kEyeTiles: {
            const gnomon::FrameStats& m = timings.module;
            heatTop_ =
                eyeTilesToRgba(m.eyeTileTriangles.data(), m.eyeTileTriangles.size(), m.eyeTilesX,
                               m.eyeTileSize, camera.width, camera.height, debug_.data());
            break;
        }
        case DebugView::kColor:
            break;
    }
    shown_ = debug_.data();
    return result;
}

}  // namespace gnomon::walkthrough
