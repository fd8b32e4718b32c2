#include "grid/eye_grid.h"

#include <algorithm>

#include "grid/grid_kernels.h"

namespace gnomon::detail {
namespace {

constexpr std::size_t kSetupGrain = 512;

}  // namespace

bool EyeGrid::build(const TriangleInput& input, const EyeView& view, std::uint32_t tileSize,
                    TaskScheduler& scheduler, std::uint64_t maxReferences,
                    const GridKernels* kernels) {
    const GridKernels setupKernels = kernels ? *kernels : gridKernelsFor(KernelIsa::kScalar);
    tileSize_ = std::max<std::uint32_t>(1, tileSize);
    tilesX_ = (view.width + tileSize_ - 1) / tileSize_;
    tilesY_ = (view.height + tileSize_ - 1) / tileSize_;
    const std::size_t n = input.count;
    setup_.resize(n);
    refCount_.resize(n);
    tileSpans_.resize(n);
    workerSkipped_.assign(scheduler.workerCount(), 0);
    workerBoxes_.assign(scheduler.workerCount(), Box{});

    EyeSetupJob job;
    job.input = &input;
    job.view = view;
    job.tileSize = tileSize_;
    job.setup = setup_.data();
    job.refCount = refCount_.data();
    job.tileSpans = tileSpans_.data();
    scheduler.parallelFor(n, kSetupGrain, [&](std::size_t b, std::size_t e, std::uint32_t worker) {
        // grid/eye_setup_kernel.inl
        workerSkipped_[worker] += setupKernels.eyeSetup(job, b, e, workerBoxes_[worker]);
    });
    skipped_ = 0;
    for (std::uint64_t s : workerSkipped_)
        skipped_ += s;
    listedBox_ = Box{};
    for (const Box& b : workerBoxes_)
        listedBox_.extend(b);

    return bins_.build(refCount_, tilesX_ * tilesY_, maxReferences, scheduler,
                       [&](std::size_t i, auto&& sink) {
                           const TileSpan s = tileSpans_[i];
                           for (std::uint32_t ty = s.y0; ty <= s.y1; ++ty)
                               sink(ty * tilesX_ + s.x0, s.x1 - s.x0 + 1u);
                       });
}

std::size_t EyeGrid::memoryBytes() const {
    return setup_.capacity() * sizeof(EyeTriangle) + refCount_.capacity() * sizeof(std::uint32_t) +
           tileSpans_.capacity() * sizeof(TileSpan) +
           workerSkipped_.capacity() * sizeof(std::uint64_t) +
           workerBoxes_.capacity() * sizeof(Box) + bins_.memoryBytes();
}

}  // namespace gnomon::detail
