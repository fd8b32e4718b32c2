#pragma once
// Turning per-triangle cell rectangles into per-cell triangle lists: count, prefix-sum,
// scatter. Lists come out in ascending triangle id whatever the worker count (the determinism
// the tests check), because the scatter goes through a stable counting sort.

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
    std::uint64_t references() const { return items_.size(); }
    std::size_t memoryBytes() const {
        return (offset_.capacity() + pairCell_.capacity() + start_.capacity() + items_.capacity()) *
               sizeof(std::uint32_t);
    }

private:
    std::uint32_t cellCount_ = 0;
    std::vector<std::uint32_t> offset_;    // exclusive prefix of refCount, size n + 1
    std::vector<std::uint32_t> pairCell_;  // cell of each reference, in triangle order
    std::vector<std::uint32_t> start_;     // per cell list start, size cellCount + 1
    std::vector<std::uint32_t> items_;     // triangle ids, grouped by cell
};

template <class Emit>
void BinSort::build(std::span<const std::uint32_t> refCount, std::uint32_t cellCount,
                    TaskScheduler& scheduler, Emit&& emit) {
    const std::size_t n = refCount.size();
    cellCount_ = cellCount;
    offset_.resize(n + 1);
    std::uint32_t total = 0;
    for (std::size_t i = 0; i < n; ++i) {
        offset_[i] = total;
        total += refCount[i];
    }
    offset_[n] = total;
    pairCell_.resize(total);
    constexpr std::size_t kGrain = 1024;
    scheduler.parallelFor(n, kGrain, [&](std::size_t b, std::size_t e, std::uint32_t) {
        for (std::size_t i = b; i < e; ++i)
            if (refCount[i] != 0) emit(i, pairCell_.data() + offset_[i]);
    });
    // Stable counting sort by cell. Serial: linear in references, a small share of the
    // build at 30k triangles; the parallel version is the subject of the "parallel build" work.
    start_.assign(std::size_t(cellCount) + 1, 0);
    for (std::uint32_t c : pairCell_)
        ++start_[c + 1];
    for (std::uint32_t c = 0; c < cellCount; ++c)
        start_[c + 1] += start_[c];
    items_.resize(total);
    // start_[c] is used as the write cursor, then restored by the shift below.
    for (std::size_t i = 0; i < n; ++i)
        for (std::uint32_t k = offset_[i]; k < offset_[i + 1]; ++k)
            items_[start_[pairCell_[k]]++] = std::uint32_t(i);
    for (std::uint32_t c = cellCount; c > 0; --c)
        start_[c] = start_[c - 1];
    start_[0] = 0;
}

}  // namespace gnomon::detail
