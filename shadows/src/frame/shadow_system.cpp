// Orchestration of a frame: validate, build the eye grid and the light grids, run the tile pass,
// collect statistics. Each step lives in its own file; this one only puts them in order.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <new>
#include <string>

#include "frame/shadow_system_impl.h"
#include "geometry/area_light.h"
#include "geometry/triangle_setup.h"
#include "trace/tile_kernels.h"

namespace gnomon {
namespace detail {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}
double seconds(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

// Clamps settings into their valid ranges; returns a note naming what changed (empty if none).
std::string clampOptions(Options& o) {
    std::string note;
    auto clampU = [&](std::uint32_t& v, std::uint32_t lo, std::uint32_t hi, const char* name) {
        const std::uint32_t c = std::clamp(v, lo, hi);
        if (c != v) {
            note += std::string(note.empty() ? "" : "; ") + "options." + name + " " +
                    std::to_string(v) + " clamped to " + std::to_string(c);
            v = c;
        }
    };
    clampU(o.eyeTileSize, 4, 512, "eyeTileSize");
    clampU(o.cubeFaceResolution, 1, 4096, "cubeFaceResolution");
    clampU(o.spotResolution, 1, 4096, "spotResolution");
    clampU(o.directionalResolution, 1, 4096, "directionalResolution");
    clampU(o.softSamples, 1, 4096, "softSamples");
    clampU(o.softGridResolution, 1, 4096, "softGridResolution");
    clampU(o.softGridSlices, 1, 64, "softGridSlices");
    const std::uint64_t refs =
        std::clamp<std::uint64_t>(o.maxGridReferences, 65536, BinSort::kMaxReferences);
    if (refs != o.maxGridReferences) {
        note += std::string(note.empty() ? "" : "; ") + "options.maxGridReferences " +
                std::to_string(o.maxGridReferences) + " clamped to " + std::to_string(refs);
        o.maxGridReferences = refs;
    }
    if (!(o.ambient >= 0.0f) || !std::isfinite(o.ambient)) {
        note += std::string(note.empty() ? "" : "; ") + "options.ambient clamped to 0";
        o.ambient = 0.0f;
    }
    return note;
}

// The requested kernel ISA, or the widest this CPU runs when it asks for more (noted).
KernelIsa chooseIsa(SimdPath requested, std::string& note) {
    const KernelIsa best = detectKernelIsa();
    KernelIsa want = best;
    switch (requested) {
        case SimdPath::kAuto:
            return best;
        case SimdPath::kScalar:
            want = KernelIsa::kScalar;
            break;
        case SimdPath::kSse2:
            want = KernelIsa::kSse2;
            break;
        case SimdPath::kAvx2:
            want = KernelIsa::kAvx2;
            break;
        case SimdPath::kAvx512:
            want = KernelIsa::kAvx512;
            break;
    }
    if (want <= best) return want;
    note += std::string(note.empty() ? "" : "; ") + "options.simd " + kernelIsaName(want) +
            " is not supported by this CPU; using " + kernelIsaName(best);
    return best;
}

}  // namespace

// Shared with hybrid frames (frame/hybrid_frame.cpp).
RenderResult invalid(std::string message) {
    return {Status::kInvalidArgument, std::move(message)};
}

RenderResult validateLights(std::span<const Light> lights) {
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const Light& l = lights[i];
        const std::string name = "lights[" + std::to_string(i) + "]";
        if (l.type != LightType::kDirectional && !isFinite(l.position))
            return invalid(name + ".position is not finite");
        if (!isFinite(l.color) || l.color.r < 0.0f || l.color.g < 0.0f || l.color.b < 0.0f)
            return invalid(name + ".color must be finite and non-negative");
        if (!(l.range >= 0.0f) || !std::isfinite(l.range))
            return invalid(name + ".range must be finite and non-negative (0: unlimited)");
        if (l.type == LightType::kDirectional &&
            (!isFinite(l.direction) || !(glm::length(l.direction) > 0.0f)))
            return invalid(name + ".direction must be finite and non-zero");
        if (const std::string area = areaLightProblem(l); !area.empty())
            return invalid(name + area);
        if (l.type == LightType::kSpot) {
            if (!isFinite(l.direction) || glm::length(l.direction) == 0.0f)
                return invalid(name + ".direction must be finite and non-zero");
            if (!(l.coneAngleDegrees > 0.0f && l.coneAngleDegrees <= 170.0f))
                return invalid(name + ".coneAngleDegrees " + std::to_string(l.coneAngleDegrees) +
                               " is outside (0, 170]");
        }
    }
    return {};
}

// Alpha masks are read at arbitrary texels by any worker, so every index and mask is checked
// once here rather than trusted per lookup.
RenderResult validateAlpha(const TriangleInput& in) {
    if (!in.alphaMask) return {};
    if (!in.uvs && in.count > 0)
        return invalid("triangles.alphaMask is set but triangles.uvs is null");
    for (std::size_t m = 0; m < in.alphaMasks.size(); ++m) {
        const AlphaMask& a = in.alphaMasks[m];
        // Names are built only on failure: a steady-state frame allocates nothing.
        auto name = [m] { return "triangles.alphaMasks[" + std::to_string(m) + "]"; };
        if (!a.alpha || a.width == 0 || a.height == 0)
            return invalid(name() + " has no texels (null alpha or a zero size)");
        if (!std::isfinite(a.cutoff)) return invalid(name() + ".cutoff is not finite");
    }
    for (std::size_t i = 0; i < in.count; ++i)
        if (in.alphaMask[i] != kOpaque && in.alphaMask[i] >= in.alphaMasks.size())
            return invalid("triangles.alphaMask[" + std::to_string(i) +
                           "] = " + std::to_string(in.alphaMask[i]) + " but there are " +
                           std::to_string(in.alphaMasks.size()) + " masks");
    return {};
}

RenderResult validateSoup(const TriangleInput& in) {
    if (in.count > 0 && !in.positions)
        return invalid("triangles.positions is null but triangles.count is " +
                       std::to_string(in.count));
    if (in.count >= (std::size_t(1) << 31))
        return invalid("triangles.count " + std::to_string(in.count) + " exceeds 2^31 - 1");
    return {};
}

ShadowSystemImpl::ShadowSystemImpl(const Options& o) {
    setOptions(o);
}

void ShadowSystemImpl::setOptions(const Options& o) {
    options = o;
    pendingNote_ = clampOptions(options);
    isa_ = chooseIsa(options.simd, pendingNote_);
    kernels_ = tileKernelsFor(isa_);
    gridKernels_ = gridKernelsFor(isa_);
}

RenderResult ShadowSystemImpl::renderFrame(const FrameInput& input, TaskScheduler& scheduler,
                                           const FrameOutput& output, FrameStats* stats) {
    const Clock::time_point frameStart = Clock::now();
    if (input.triangles.count > 0 && !input.triangles.positions)
        return invalid("triangles.positions is null but triangles.count is " +
                       std::to_string(input.triangles.count));
    if (input.triangles.count >= (std::size_t(1) << 31))
        return invalid("triangles.count " + std::to_string(input.triangles.count) +
                       " exceeds 2^31 - 1");
    if (!makeEyeView(input.camera, view_))
        return invalid(
            "camera is degenerate (eye == target, up parallel to the view, fov outside "
            "(0, 180) or a zero image size)");
    if (RenderResult r = validateLights(input.lights); !r.ok()) return r;
    // Gathering the meshes is part of the per-frame rebuild, and timed with it.
    const Clock::time_point buildStart = Clock::now();
    if (std::string e = gather_.gather(input.triangles, input.meshes, scheduler); !e.empty())
        return invalid(std::move(e));
    const TriangleInput& triangles = gather_.view();
    if (RenderResult r = validateAlpha(triangles); !r.ok()) return r;
    RenderResult result;
    result.message = std::move(pendingNote_);
    pendingNote_.clear();

    // Only what an output reads is computed: without colour nothing is shaded, and without
    // colour, masks or their debug views no light's shadows are, so no light grid is built.
    const bool shade = output.color != nullptr;
    const bool shadowsRead =
        shade || output.masks || output.shadowQueryKinds || output.lightCellRefs;
    // Soft mode traces hard lights too.
    const bool hard = options.shadows != ShadowMode::kOff && shadowsRead;
    const std::size_t lightCount = input.lights.size();

    // Build: the eye grid's setups, where its triangles can be seen (the receivers), which
    // lights reach them; then the eye grid's tile lists and one grid per traced light, run
    // concurrently (nothing a light grid reads is written by the lists). Each build is itself
    // parallel over triangles, so the serial steps and tails of one overlap the others' work.
    // gnomon-render 1920x1200, 2 threads, interleaved rounds, against the two in sequence:
    // Sponza build -0.39 ms (its tile lists are depth-ordered, with a serial order step), the
    // courtyard -0.04 ms (noise). The eye grid's error, when both fail, is the one reported.
    eyeGrid_.setup(triangles, view_, options.eyeTileSize, scheduler, &gridKernels_);
    receivers_.build(eyeGrid_, view_);
    planLights(input.lights, receivers_.box(), hard, options.maxShadowedLights, plans_, planOrder_);
    soft_.plan(input.lights, plans_, options);  // area lights in soft mode: their own grids
    bool eyeBinned = false;
    RenderResult lightResult;
    scheduler.parallelFor(2, 1, [&](std::size_t b, std::size_t e, std::uint32_t) {
        for (std::size_t k = b; k < e; ++k) {
            if (k == 0)
                eyeBinned = eyeGrid_.bin(scheduler, options.maxGridReferences);
            else
                lightResult = buildLightGrids(triangles, input.lights, receivers_.box(),
                                              receivers_.scale(), scheduler);
        }
    });
    if (!eyeBinned)
        return {Status::kOutOfMemory, "the eye grid would hold " +
                                          std::to_string(eyeGrid_.references()) +
                                          " triangle references, over options.maxGridReferences (" +
                                          std::to_string(options.maxGridReferences) +
                                          "); raise it or options.eyeTileSize"};
    if (!lightResult.ok()) return lightResult;
    if (!lightResult.message.empty())
        result.message += (result.message.empty() ? "" : "; ") + lightResult.message;
    if (std::string e = soft_.build(triangles, input.lights, plans_, receivers_.box(), options,
                                    view_, scheduler, lightStats_);
        !e.empty())
        return {Status::kOutOfMemory, std::move(e)};
    const double buildMs = msSince(buildStart);

    // Tile pass.
    const std::uint32_t workers = std::max<std::uint32_t>(1, scheduler.workerCount());
    if (scratch_.size() < workers) scratch_.resize(workers);
    for (TileScratch& s : scratch_) {
        s.resize(eyeGrid_.tileSize(), lightCount);
        s.resetCounters();
    }
    TileFrame frame;
    frame.triangles = &triangles;
    frame.view = &view_;
    frame.eyeGrid = &eyeGrid_;
    frame.lights = input.lights;
    frame.plans = plans_.data();
    frame.lightGrids = lightGrids_.data();
    frame.sunGrids = sunGrids_.data();
    frame.options = &options;
    frame.output = &output;
    const TileKernels scalarKernels = tileKernelsFor(KernelIsa::kScalar);
    frame.kernels = triangles.count <= kMaxGatherTriangles ? &kernels_ : &scalarKernels;
    frame.soft = soft_.tileInputs();
    frame.shade = shade;
    frame.shadows = shadowsRead;
    // With the soft denoise or temporal pass, tiles keep their shadows and are shaded after it
    // (never in a frame whose outputs read no shadows: its lights were planned unshadowed).
    const bool softPost = soft_.postProcessing();
    if (history.valid) {
        frame.range = history;
    } else {
        // First frame: the largest value shading can produce (albedo <= 1).
        float top = options.ambient;
        for (const Light& l : input.lights)
            top += std::max(l.color.r, std::max(l.color.g, l.color.b));
        frame.range = {0.0f, std::max(top, 1e-6f), true};
    }

    const Clock::time_point passStart = Clock::now();
    scheduler.parallelFor(eyeGrid_.tileCount(), 1,
                          [&](std::size_t b, std::size_t e, std::uint32_t worker) {
                              TileScratch& s = scratch_[worker];
                              for (std::size_t tile = b; tile < e; ++tile) {
                                  const TileRect rect = tileRect(frame, std::uint32_t(tile));
                                  const Clock::time_point t0 = Clock::now();
                                  traceEyeTile(frame, rect, s);
                                  const Clock::time_point t1 = Clock::now();
                                  if (frame.shadows) traceShadowTile(frame, rect, s);
                                  const Clock::time_point t2 = Clock::now();
                                  if (softPost)
                                      soft_.capture(frame, rect, s);
                                  else if (frame.shade)
                                      shadeTile(frame, rect, s);
                                  const Clock::time_point t3 = Clock::now();
                                  s.eyeSeconds += seconds(t0, t1);
                                  s.shadowSeconds += seconds(t1, t2);
                                  s.shadeSeconds += seconds(t2, t3);
                              }
                          });
    const double passMs = msSince(passStart);
    if (softPost) soft_.finish(frame, scheduler, scratch_, eyeGrid_.tileCount());

    FrameStats st;
    double eyeS = 0.0, shadowS = 0.0, shadeS = 0.0;
    float lo = INFINITY, hi = -INFINITY;
    for (std::uint32_t w = 0; w < workers; ++w) {
        const TileScratch& s = scratch_[w];
        eyeS += s.eyeSeconds;
        shadowS += s.shadowSeconds;
        shadeS += s.shadeSeconds;
        st.shadowQueries += s.shadowQueries;
        st.shadowRaysTraced += s.shadowTraced;
        st.shadowEarlyLit += s.shadowEarlyLit;
        st.shadowBackFacing += s.shadowBackFacing;
        st.alphaTests += s.alphaTests;
        lo = std::min(lo, s.minIntensity);
        hi = std::max(hi, s.maxIntensity);
    }
    if (hi >= lo) history = {lo, std::max(hi, lo + 1e-6f), true};

    // The tile pass interleaves the three steps per tile; its wall time is split in proportion
    // to the time the workers spent in each.
    const double busy = std::max(eyeS + shadowS + shadeS, 1e-12);
    st.buildMs = buildMs;
    st.eyeMs = passMs * eyeS / busy;
    st.shadowMs = passMs * shadowS / busy;
    st.shadeMs = passMs * shadeS / busy;
    st.eyeRays = std::uint64_t(view_.width) * view_.height;
    st.kernelPath = kernelIsaName(isa_);
    st.eyeTriangleRefs = eyeGrid_.references();
    st.eyeDepthOrdered = eyeGrid_.depthOrdered();
    st.skippedTriangles = eyeGrid_.skippedTriangles();
    st.gridBytes = eyeGrid_.memoryBytes() + gather_.memoryBytes();
    addLightGridStats(st);
    soft_.addStats(std::span(scratch_.data(), workers), st);
    eyeTileTriangles_.resize(eyeGrid_.tileCount());  // grows only with the image
    for (std::uint32_t tile = 0; tile < eyeGrid_.tileCount(); ++tile)
        eyeTileTriangles_[tile] = std::uint32_t(eyeGrid_.tileTriangles(tile).size());
    st.eyeTileTriangles = eyeTileTriangles_;
    st.eyeTilesX = eyeGrid_.tilesX();
    st.eyeTileSize = eyeGrid_.tileSize();
    st.totalMs = msSince(frameStart);
    if (stats) *stats = st;
    return result;
}

}  // namespace detail

ShadowSystem::ShadowSystem(const Options& options)
    : impl_(std::make_unique<detail::ShadowSystemImpl>(options)) {}
ShadowSystem::~ShadowSystem() = default;
ShadowSystem::ShadowSystem(ShadowSystem&&) noexcept = default;
ShadowSystem& ShadowSystem::operator=(ShadowSystem&&) noexcept = default;

const Options& ShadowSystem::options() const {
    return impl_->options;
}
void ShadowSystem::setOptions(const Options& options) {
    impl_->setOptions(options);
}
void ShadowSystem::resetHistory() {
    impl_->history = {};
}

RenderResult ShadowSystem::renderFrame(const FrameInput& input, TaskScheduler& scheduler,
                                       const FrameOutput& output, FrameStats* stats) noexcept {
    try {
        return impl_->renderFrame(input, scheduler, output, stats);
    } catch (const std::bad_alloc&) {
        // Growing a grid or scratch buffer is the only thing on the frame path that can throw.
        return {Status::kOutOfMemory, "frame failed: out of memory while growing the grids"};
    }
}

}  // namespace gnomon
