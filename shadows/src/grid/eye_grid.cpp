#include "grid/eye_grid.h"

#include <algorithm>

#include "grid/grid_kernels.h"

namespace gnomon::detail {
namespace {

constexpr std::size_t kSetupGrain = 512;
// Tiles list their triangles nearest first (grid/distance_order.h) when the listed triangles'
// pixel rectangles add up to this many times the image; the tile pass then culls (trace/
// eye_tile.cpp). gnomon-render 1920x1200, 2 threads, interleaved rounds, the same culling
// against id order: Sponza (rectangles 30 times the image) frame -0.57 ms (eye -1.0, build
// +0.4 for the order); the courtyard (4.2 times) +0.55 ms (build +0.23, eye +0.23, presumably
// the setups read out of memory order). 12 lies between the two; no scene between them was
// measured.
constexpr double kOrderedDepthComplexity = 12.0;

}  // namespace

bool EyeGrid::build(const TriangleInput& input, const EyeView& view, std::uint32_t tileSize,
                    TaskScheduler& scheduler, std::uint64_t maxReferences,
                    const GridKernels* kernels) {
    setup(input, view, tileSize, scheduler, kernels);
    return bin(scheduler, maxReferences);
}

void EyeGrid::setup(const TriangleInput& input, const EyeView& view, std::uint32_t tileSize,
                    TaskScheduler& scheduler, const GridKernels* kernels) {
    const GridKernels setupKernels = kernels ? *kernels : gridKernelsFor(KernelIsa::kScalar);
    tileSize_ = std::max<std::uint32_t>(1, tileSize);
    tilesX_ = (view.width + tileSize_ - 1) / tileSize_;
    tilesY_ = (view.height + tileSize_ - 1) / tileSize_;
    const std::size_t n = input.count;
    setup_.resize(n);
    refCount_.resize(n);
    tileSpans_.resize(n);
    depthBound_.resize(n);
    workerCounts_.assign(scheduler.workerCount(), EyeSetupCounts{});
    workerBoxes_.assign(scheduler.workerCount(), Box{});

    EyeSetupJob job;
    job.input = &input;
    job.view = view;
    job.tileSize = tileSize_;
    job.setup = setup_.data();
    job.refCount = refCount_.data();
    job.tileSpans = tileSpans_.data();
    job.depthBound = depthBound_.data();
    scheduler.parallelFor(n, kSetupGrain, [&](std::size_t b, std::size_t e, std::uint32_t worker) {
        // grid/eye_setup_kernel.inl
        const EyeSetupCounts c = setupKernels.eyeSetup(job, b, e, workerBoxes_[worker]);
        workerCounts_[worker].skipped += c.skipped;
        workerCounts_[worker].rectPixels += c.rectPixels;
        workerCounts_[worker].listedScale =
            std::max(workerCounts_[worker].listedScale, c.listedScale);
    });
    skipped_ = 0;
    listedScale_ = 0.0f;
    std::uint64_t rectPixels = 0;
    for (const EyeSetupCounts& c : workerCounts_) {
        skipped_ += c.skipped;
        rectPixels += c.rectPixels;
        listedScale_ = std::max(listedScale_, c.listedScale);
    }
    listedBox_ = Box{};
    for (const Box& b : workerBoxes_)
        listedBox_.extend(b);
    deepOverdraw_ =
        double(rectPixels) >= kOrderedDepthComplexity * double(view.width) * double(view.height);
}

bool EyeGrid::bin(TaskScheduler& scheduler, std::uint64_t maxReferences) {
    if (deepOverdraw_)
        order_.build(refCount_, depthBound_.data(), 0);
    else
        order_.clear();
    return bins_.build(
        refCount_, order_.order(), tilesX_ * tilesY_, maxReferences, scheduler,
        [&](std::size_t i, auto&& sink) {
            const TileSpan s = tileSpans_[i];
            for (std::uint32_t ty = s.y0; ty <= s.y1; ++ty)
                sink(ty * tilesX_ + s.x0, s.x1 - s.x0 + 1u);
        },
        [](const BinSort::BandLists&) {});
}

std::size_t EyeGrid::memoryBytes() const {
    return setup_.capacity() * sizeof(EyeTriangle) + refCount_.capacity() * sizeof(std::uint32_t) +
           tileSpans_.capacity() * sizeof(TileSpan) + depthBound_.capacity() * sizeof(float) +
           workerCounts_.capacity() * sizeof(EyeSetupCounts) +
           workerBoxes_.capacity() * sizeof(Box) + bins_.memoryBytes() + order_.memoryBytes();
}

}  // namespace gnomon::detail
