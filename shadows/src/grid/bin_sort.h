#pragma once
// Turning per-triangle cell rectangles into per-cell triangle lists, built by all workers
// together with count, prefix-sum and scatter (the paper left a parallel build as future
// work, 6.1). No locks or atomics: triangles are cut into a fixed number of chunks (not one
// per worker), so the output is identical for any worker count, and every step is stable, so
// each cell lists its triangles in the order they were handed over: ascending id, or the
// caller's order (the light grids': nearest first, grid/distance_order.h).
//
// Two levels keep the histograms small: references are first scattered into bands of
// consecutive cells (chunk x band histograms), then each band is sorted by cell on its own.
// A triangle hands its cells over as runs of consecutive cells (a row of its rectangle), so
// the band histograms are counted per run, not per reference, and no per-reference array of
// cells in triangle order is needed (it cost a pass and 4 bytes per reference).

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "gnomon/function_ref.h"
#include "gnomon/task_scheduler.h"

namespace gnomon::detail {

class BinSort {
public:
    /// List entries are 32-bit offsets: no grid can hold more references than this.
    static constexpr std::uint64_t kMaxReferences = 0xFFFFFFFFull;

    /// Rebuilds the lists. Triangle i goes into no cell when `refCount[i]` is 0; otherwise
    /// `spans(i, sink)` calls `sink(firstCell, count)` for runs of consecutive distinct cells
    /// that are the cells it goes into (each < cellCount, cellCount < 2^31), in any order, the
    /// same runs each time: it is called twice per triangle, from any worker. (Only the runs
    /// are counted, so refCount may be a bound: the light grid's face rectangles, whose rows
    /// the spans narrow, grid/face_rows.h.) Returns false, with no list
    /// built and nothing allocated, when the references (summed in 64 bits) exceed
    /// `maxReferences` (capped at kMaxReferences); the lists must not be read after that.
    template <class Spans>
    bool build(std::span<const std::uint32_t> refCount, std::uint32_t cellCount,
               std::uint64_t maxReferences, TaskScheduler& scheduler, Spans&& spans) {
        return build(refCount, {}, cellCount, maxReferences, scheduler, spans,
                     [](const BandLists&) {});
    }
    /// The final lists of cells [first, end) while the other bands are still being sorted
    /// (cell() of the grid is not usable yet: a band's last list ends at the next one's start).
    struct BandLists {
        const std::uint32_t* items;
        const std::uint32_t* start;
        std::uint32_t first, end, stop;  // stop: where the last cell's list ends
        std::span<const std::uint32_t> cell(std::uint32_t c) const {
            return {items + start[c], items + (c + 1 < end ? start[c + 1] : stop)};
        }
    };
    /// As above, with the triangles handed over in `order` (empty: ascending id; else every
    /// triangle with refCount > 0 exactly once, others optional), which is then their order
    /// within each cell. `cellsDone` is called once per band when its lists are final, on the
    /// worker that sorted them, while they are still in its cache: per-cell reductions (the
    /// light grids' distance bounds) run there instead of in a pass of their own. The bands
    /// cover all cells once; they are called concurrently.
    using CellsDone = FunctionRef<void(const BandLists& lists)>;
    template <class Spans>
    bool build(std::span<const std::uint32_t> refCount, std::span<const std::uint32_t> order,
               std::uint32_t cellCount, std::uint64_t maxReferences, TaskScheduler& scheduler,
               Spans&& spans, CellsDone cellsDone);

    std::span<const std::uint32_t> cell(std::uint32_t c) const {
        return {items_.data() + start_[c], items_.data() + start_[c + 1]};
    }
    /// Room for a build of `cellCount` cells, `references` references (capped at
    /// kMaxReferences) and `triangleCount` triangles, so that it allocates nothing.
    void reserve(std::uint32_t cellCount, std::uint64_t references, std::size_t triangleCount);
    std::uint32_t cellCount() const { return cellCount_; }
    /// References of the last build, or of the last attempt when it did not fit.
    std::uint64_t references() const { return total_; }
    std::size_t memoryBytes() const;

    /// Chunks of triangles counted and scattered independently (fixed: determinism).
    static constexpr std::uint32_t kChunks = 64;
    /// Upper bound on bands; each band holds 2^bandShift consecutive cells.
    static constexpr std::uint32_t kMaxBands = 256;

private:
    void setBands(std::size_t triangleCount, std::span<const std::uint32_t> order,
                  std::uint32_t cellCount);
    // Sums the chunks' references; if they fit in maxReferences, sizes the buffers for them.
    bool allocate(std::uint64_t maxReferences);
    void offsetBands();
    void sortByCell(TaskScheduler& scheduler, CellsDone cellsDone);
    // Positions [chunkBegin(k), chunkBegin(k + 1)) of the order form chunk k.
    std::size_t chunkBegin(std::size_t k) const { return k * visitCount_ / kChunks; }
    // f(triangle) for chunk k's triangles, in order. The loop is written out for each source of
    // the order so that the ascending-id one stays a plain counted loop.
    template <class F>
    void forChunk(std::size_t k, F&& f) const {
        const std::size_t b = chunkBegin(k), e = chunkBegin(k + 1);
        if (order_.empty()) {
            for (std::size_t i = b; i < e; ++i)
                f(std::uint32_t(i));
        } else {
            for (std::size_t j = b; j < e; ++j)
                f(order_[j]);
        }
    }

    std::uint32_t cellCount_ = 0, bandShift_ = 0, bandCount_ = 0;
    // A band's references as one word each, (triangle << bandShift) | cell within the band,
    // when the triangle ids leave room for it (below 2^22 for the 1024-cell bands of a 150^2
    // cube): half the scatter's writes and the sort's reads. Else two arrays.
    bool packed_ = false;
    std::uint64_t total_ = 0;
    std::size_t visitCount_ = 0;
    std::span<const std::uint32_t> order_;            // during build() only; empty for ascending id
    std::array<std::uint64_t, kChunks> chunkRefs_{};  // references per chunk
    std::vector<std::uint32_t> chunkBand_;            // kChunks x bandCount: counts, then offsets
    std::vector<std::uint32_t> bandStart_;            // bandCount + 1
    std::vector<std::uint32_t> bandedCell_;           // references grouped by band (stable)
    std::vector<std::uint32_t> bandedTri_;            // their triangles, or packed (packed_)
    std::vector<std::uint32_t> start_;                // per cell list start, size cellCount + 1
    std::vector<std::uint32_t> items_;                // triangle ids, grouped by cell
};

template <class Spans>
bool BinSort::build(std::span<const std::uint32_t> refCount, std::span<const std::uint32_t> order,
                    std::uint32_t cellCount, std::uint64_t maxReferences, TaskScheduler& scheduler,
                    Spans&& spans, CellsDone cellsDone) {
    setBands(refCount.size(), order, cellCount);
    const std::uint32_t bands = bandCount_, shift = bandShift_;

    // Level 1a: per chunk, references per band (a run at a time) and in all, the latter summed
    // in 64 bits: a 32-bit total wrapped past 2^32 references, and the scatter then wrote past
    // buffers sized by the wrapped value. A band count may wrap only when the total is over.
    scheduler.parallelFor(kChunks, 1, [&](std::size_t b, std::size_t e, std::uint32_t) {
        for (std::size_t k = b; k < e; ++k) {
            std::uint32_t* hist = chunkBand_.data() + k * bands;
            std::fill(hist, hist + bands, 0u);
            std::uint64_t sum = 0;
            forChunk(k, [&](std::uint32_t i) {
                if (refCount[i] == 0) return;
                spans(i, [&](std::uint32_t first, std::uint32_t count) {
                    sum += count;  // not refCount[i]: that may be a bound
                    for (std::uint32_t c = first, end = first + count; c < end;) {
                        const std::uint32_t band = c >> shift;
                        const std::uint32_t stop = std::min(end, (band + 1) << shift);
                        hist[band] += stop - c;
                        c = stop;
                    }
                });
            });
            chunkRefs_[k] = sum;
        }
    });
    if (!allocate(maxReferences)) return false;
    offsetBands();
    // Level 1c: scatter into bands, in the order's order within each (band, chunk).
    scheduler.parallelFor(kChunks, 1, [&](std::size_t b, std::size_t e, std::uint32_t) {
        for (std::size_t k = b; k < e; ++k) {
            std::uint32_t* cursor = chunkBand_.data() + k * bands;
            std::uint32_t* __restrict cells = bandedCell_.data();
            std::uint32_t* __restrict tris = bandedTri_.data();
            const bool packed = packed_;
            forChunk(k, [&](std::uint32_t id) {
                if (refCount[id] == 0) return;
                spans(id, [&](std::uint32_t first, std::uint32_t count) {
                    for (std::uint32_t c = first, end = first + count; c < end;) {
                        const std::uint32_t band = c >> shift;
                        const std::uint32_t stop = std::min(end, (band + 1) << shift);
                        const std::uint32_t dst = cursor[band], len = stop - c;
                        cursor[band] = dst + len;
                        if (packed) {
                            const std::uint32_t word = (id << shift) | (c - (band << shift));
                            for (std::uint32_t j = 0; j < len; ++j)
                                tris[dst + j] = word + j;
                        } else {
                            for (std::uint32_t j = 0; j < len; ++j) {
                                cells[dst + j] = c + j;
                                tris[dst + j] = id;
                            }
                        }
                        c = stop;
                    }
                });
            });
        }
    });
    sortByCell(scheduler, cellsDone);
    return true;
}

}  // namespace gnomon::detail
