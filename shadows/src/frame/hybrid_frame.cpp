// Orchestration of a hybrid frame (gnomon/hybrid.h): validate, gather the casters, bound the
// reconstructed points (in place of the eye grid's receivers), plan the lights and build their
// grids, then per tile read the engine's depth and normals into the tile buffers, trace the
// shadow rays with the full frame's shadow pass and copy the masks out.

#include <algorithm>
#include <chrono>
#include <cstring>
#include <new>
#include <string>

#include "frame/shadow_system_impl.h"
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

// The tile's masks (TileScratch::lit, light-major, tile-local rows) into the caller's images.
void copyMasks(const TileRect& rect, const TileScratch& s, std::size_t lightCount,
               std::uint32_t tileSize, const EyeView& view, const HybridOutput& out) {
    const std::size_t tilePixels = std::size_t(s.stride) * tileSize;
    const std::size_t imagePixels = std::size_t(view.width) * view.height;
    const std::uint32_t w = rect.x1 - rect.x0;
    for (std::size_t l = 0; l < lightCount; ++l) {
        for (std::uint32_t y = rect.y0; y < rect.y1; ++y) {
            const std::size_t row = out.bottomRowFirst ? view.height - 1 - y : y;
            std::memcpy(out.masks + l * imagePixels + row * view.width + rect.x0,
                        s.lit.data() + l * tilePixels + std::size_t(y - rect.y0) * s.stride, w);
        }
    }
}

// Input triangles the grids skip (non-finite or zero area): FrameStats::skippedTriangles, which
// a full frame takes from its eye grid.
std::uint64_t countUnusable(const TriangleInput& in, TaskScheduler& scheduler,
                            std::vector<HybridTally>& tallies) {
    scheduler.parallelFor(in.count, 4096, [&](std::size_t b, std::size_t e, std::uint32_t w) {
        std::uint64_t n = 0;
        for (std::size_t i = b; i < e; ++i) {
            const glm::vec3* v = in.positions + 3 * i;
            n += isUnusableTriangle(v[0], v[1], v[2]);
        }
        tallies[w].skipped += n;
    });
    std::uint64_t total = 0;
    for (const HybridTally& t : tallies)
        total += t.skipped;
    return total;
}

}  // namespace

RenderResult ShadowSystemImpl::renderShadowMasks(const HybridInput& input, TaskScheduler& scheduler,
                                                 const HybridOutput& output, FrameStats* stats) {
    const Clock::time_point frameStart = Clock::now();
    HybridState& h = hybrid_;
    if (RenderResult r = validateSoup(input.triangles); !r.ok()) return r;
    if (!makeEyeView(input.camera, h.view))
        return invalid(
            "camera is degenerate (eye == target, up parallel to the view, fov outside "
            "(0, 180) or a zero image size)");
    if (const char* e = h.pixels.setup(input, h.view); *e) return invalid(e);
    if (RenderResult r = validateLights(input.lights); !r.ok()) return r;
    const Clock::time_point buildStart = Clock::now();
    if (std::string e = gather_.gather(input.triangles, input.meshes, scheduler); !e.empty())
        return invalid(std::move(e));
    const TriangleInput& triangles = gather_.view();
    if (RenderResult r = validateAlpha(triangles); !r.ok()) return r;
    RenderResult result;
    result.message = std::move(pendingNote_);
    pendingNote_.clear();

    // Build: where the engine's surfaces are, which lights reach them, one grid per traced light.
    const std::size_t lightCount = input.lights.size();
    h.receivers = hybridReceivers(h.pixels, h.view, scheduler, h.tallies);
    // Hybrid frames trace hard shadows in kSoft mode too (an area light's from its centre).
    planLights(input.lights, h.receivers, options.shadows != ShadowMode::kOff,
               options.maxShadowedLights, plans_, planOrder_);
    // The reconstructed points carry their own error in h.receivers' growth: no scale beyond
    // their coordinates (blockerBounds).
    if (RenderResult r = buildLightGrids(triangles, input.lights, h.receivers, 0.0f, scheduler);
        !r.ok())
        return r;
    else if (!r.message.empty())
        result.message += (result.message.empty() ? "" : "; ") + r.message;
    h.tiles.build(TriangleInput{}, h.view, options.eyeTileSize, scheduler);
    const double buildMs = msSince(buildStart);

    // Tile pass: the depth buffer's surface into the tile buffers, then the full frame's shadow
    // pass on them.
    const std::uint32_t workers = std::max<std::uint32_t>(1, scheduler.workerCount());
    if (scratch_.size() < workers) scratch_.resize(workers);
    for (TileScratch& s : scratch_) {
        s.resize(h.tiles.tileSize(), lightCount);
        s.resetCounters();
    }
    const FrameOutput noOutput;  // the masks are copied out per tile, flipped if asked
    TileFrame frame;
    frame.triangles = &triangles;
    frame.view = &h.view;
    frame.eyeGrid = &h.tiles;
    frame.lights = input.lights;
    frame.plans = plans_.data();
    frame.lightGrids = lightGrids_.data();
    frame.sunGrids = sunGrids_.data();
    frame.options = &options;
    frame.output = &noOutput;
    const TileKernels scalarKernels = tileKernelsFor(KernelIsa::kScalar);
    frame.kernels = triangles.count <= kMaxGatherTriangles ? &kernels_ : &scalarKernels;

    const Clock::time_point passStart = Clock::now();
    scheduler.parallelFor(
        h.tiles.tileCount(), 1, [&](std::size_t b, std::size_t e, std::uint32_t worker) {
            TileScratch& s = scratch_[worker];
            HybridTally& tally = h.tallies[worker];
            for (std::size_t tile = b; tile < e; ++tile) {
                const TileRect rect = tileRect(frame, std::uint32_t(tile));
                const Clock::time_point t0 = Clock::now();
                readHybridTile(h.pixels, h.view, rect, s, tally);
                const Clock::time_point t1 = Clock::now();
                traceShadowTile(frame, rect, s);
                if (output.masks)
                    copyMasks(rect, s, lightCount, h.tiles.tileSize(), h.view, output);
                const Clock::time_point t2 = Clock::now();
                s.eyeSeconds += seconds(t0, t1);
                s.shadowSeconds += seconds(t1, t2);
            }
        });
    const double passMs = msSince(passStart);

    FrameStats st;
    double readS = 0.0, shadowS = 0.0;
    std::uint64_t invalidDepths = 0, badNormals = 0;
    for (std::uint32_t w = 0; w < workers; ++w) {
        const TileScratch& s = scratch_[w];
        readS += s.eyeSeconds;
        shadowS += s.shadowSeconds;
        st.shadowQueries += s.shadowQueries;
        st.shadowRaysTraced += s.shadowTraced;
        st.shadowEarlyLit += s.shadowEarlyLit;
        st.shadowBackFacing += s.shadowBackFacing;
        invalidDepths += h.tallies[w].invalid;
        badNormals += h.tallies[w].badNormals;
    }
    // Counted, never silent: neither is an error, but both mean the engine's buffers are not
    // what it said they were.
    if (invalidDepths > 0)
        result.message += std::string(result.message.empty() ? "" : "; ") +
                          std::to_string(invalidDepths) +
                          " depth values are neither a surface nor background (NaN, negative, "
                          "or a point that overflows): shaded as background";
    if (badNormals > 0)
        result.message += std::string(result.message.empty() ? "" : "; ") +
                          std::to_string(badNormals) +
                          " surface pixels have a zero or non-finite normal: derived from depth";

    const double busy = std::max(readS + shadowS, 1e-12);
    st.buildMs = buildMs;
    st.eyeMs = passMs * readS / busy;
    st.shadowMs = passMs * shadowS / busy;
    st.kernelPath = kernelIsaName(isa_);
    st.skippedTriangles = countUnusable(triangles, scheduler, h.tallies);
    st.gridBytes = eyeGrid_.memoryBytes() + gather_.memoryBytes() + h.tiles.memoryBytes();
    addLightGridStats(st);
    st.totalMs = msSince(frameStart);
    if (stats) *stats = st;
    return result;
}

}  // namespace detail

RenderResult ShadowSystem::renderShadowMasks(const HybridInput& input, TaskScheduler& scheduler,
                                             const HybridOutput& output,
                                             FrameStats* stats) noexcept {
    try {
        return impl_->renderShadowMasks(input, scheduler, output, stats);
    } catch (const std::bad_alloc&) {
        // Growing a grid or scratch buffer is the only thing on the frame path that can throw.
        return {Status::kOutOfMemory, "frame failed: out of memory while growing the grids"};
    }
}

}  // namespace gnomon
