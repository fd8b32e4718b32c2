#pragma once
// Turning per-triangle cell rectangles into per-cell triangle lists, built by all workers
// together with count, prefix-sum and scatter (the paper left a parallel build as future
// work, 6.1). No locks or atomics: triangles are cut into a fixed number of chunks (not one
// per worker), so the output is identical for any worker count, and every step is stable, so
// each cell lists its triangles in ascending id.
//
// Two levels keep the histograms small: references are first scattered into bands of
// consecutive cells (chunk x band histograms), then each band is sorted by cell on its own.

#include <cstdint>
#include <span>
#include <vector>

#include "gnomon/task_scheduler.h"

namespace gnomon::detail {

class BinSort {
public:
    /// Rebuilds the lists. `refCount[i]` is the number of cells triangle i goes into; `emit(i,
    /// out)` writes those cell indices (each < cellCount) into out[0 .. refCount[i]).
    template <class Emit>
    void build(std::span<const std::uint32_t> refCount, std::uint32_t cellCount,
               TaskScheduler& scheduler, Emit&& emit);

    std::span<const std::uint32_t> cell(std::uint32_t c) const {
        return {items_.data() + start_[c], items_.data() + start_[c + 1]};
    }
    std::uint32_t cellCount() const { return cellCount_; }
    std::uint64_t references() const { return total_; }
    std::size_t memoryBytes() const;

    /// Chunks of triangles counted and scattered independently (fixed: determinism).
    static constexpr std::uint32_t kChunks = 64;
    /// Upper bound on bands; each band holds 2^bandShift consecutive cells.
    static constexpr std::uint32_t kMaxBands = 256;

private:
    void prepare(std::span<const std::uint32_t> refCount, std::uint32_t cellCount);
    void sortByCell(TaskScheduler& scheduler);

    std::uint32_t cellCount_ = 0, bandShift_ = 0, bandCount_ = 0, total_ = 0;
    std::size_t triangleCount_ = 0;
    std::vector<std::uint32_t> offset_;      // exclusive prefix of refCount, size n + 1
    std::vector<std::uint32_t> pairCell_;    // cell of each reference, in triangle order
    std::vector<std::uint32_t> chunkBand_;   // kChunks x bandCount: counts, then offsets
    std::vector<std::uint32_t> bandStart_;   // bandCount + 1
    std::vector<std::uint32_t> bandedCell_;  // references grouped by band (stable)
    std::vector<std::uint32_t> bandedTri_;
    std::vector<std::uint32_t> start_;  // per cell list start, size cellCount + 1
    std::vector<std::uint32_t> items_;  // triangle ids, grouped by cell
};

template <class Emit>
void BinSort::build(std::span<const std::uint32_t> refCount, std::uint32_t cellCount,
                    TaskScheduler& scheduler, Emit&& emit) {
    prepare(refCount, cellCount);
    constexpr std::size_t kGrain = 1024;
    scheduler.parallelFor(triangleCount_, kGrain, [&](std::size_t b, std::size_t e, std::uint32_t) {
        for (std::size_t i = b; i < e; ++i)
            if (refCount[i] != 0) emit(i, pairCell_.data() + offset_[i]);
    });
    sortByCell(scheduler);
}

}  // namespace gnomon::detail
