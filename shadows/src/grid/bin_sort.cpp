#include "grid/bin_sort.h"

#include <algorithm>

#include "grid/grow.h"

namespace gnomon::detail {

void BinSort::setBands(std::size_t triangleCount, std::span<const std::uint32_t> order,
                       std::uint32_t cellCount) {
    order_ = order;
    visitCount_ = order.empty() ? triangleCount : order.size();

    cellCount_ = cellCount;
    bandShift_ = 0;
    while ((cellCount_ >> bandShift_) >= kMaxBands)
        ++bandShift_;
    bandCount_ = (cellCount_ >> bandShift_) + 1;
    packed_ = triangleCount <= (std::uint64_t(1) << (32 - bandShift_));
    chunkBand_.resize(std::size_t(kChunks) * bandCount_);  // each chunk clears its own row
}

void BinSort::reserve(std::uint32_t cellCount, std::uint64_t references,
                      std::size_t triangleCount) {
    std::uint32_t shift = 0;  // as setBands
    while ((cellCount >> shift) >= kMaxBands)
        ++shift;
    const std::size_t refs = std::size_t(std::min(references, kMaxReferences));
    // The most bands any cell count gives: a coarser grid than cellCount may have more.
    chunkBand_.reserve(std::size_t(kChunks) * (kMaxBands + 1));
    bandStart_.reserve(std::size_t(kMaxBands) + 2);
    start_.reserve(std::size_t(cellCount) + 1);
    if (triangleCount > (std::uint64_t(1) << (32 - shift))) bandedCell_.reserve(refs);
    bandedTri_.reserve(refs);
    items_.reserve(refs);
}

bool BinSort::allocate(std::uint64_t maxReferences) {
    total_ = 0;
    for (std::uint64_t r : chunkRefs_)
        total_ += r;
    if (total_ > std::min(maxReferences, kMaxReferences)) return false;
    resizeWithHeadroom(bandedCell_, packed_ ? 0 : total_);
    resizeWithHeadroom(bandedTri_, total_);
    resizeWithHeadroom(items_, total_);
    start_.resize(std::size_t(cellCount_) + 1);
    return true;
}

// Level 1b: offsets in (band, chunk) order, which keeps triangle order within a band. Serial:
// kChunks x bands (16k) additions, below the cost of waking a worker for them.
void BinSort::offsetBands() {
    const std::uint32_t bands = bandCount_;
    bandStart_.resize(bands + 1);
    std::uint32_t running = 0;
    for (std::uint32_t band = 0; band < bands; ++band) {
        bandStart_[band] = running;
        for (std::uint32_t k = 0; k < kChunks; ++k) {
            std::uint32_t& c = chunkBand_[std::size_t(k) * bands + band];
            const std::uint32_t count = c;
            c = running;
            running += count;
        }
    }
    bandStart_[bands] = running;
}

void BinSort::sortByCell(TaskScheduler& scheduler, CellsDone cellsDone) {
    // Level 2: each band sorted by cell, independently. start_[c] is first used as a count.
    scheduler.parallelFor(bandCount_, 1, [&](std::size_t b, std::size_t e, std::uint32_t) {
        for (std::size_t band = b; band < e; ++band) {
            const std::uint32_t c0 = std::uint32_t(band) << bandShift_;
            if (c0 >= cellCount_) continue;
            const std::uint32_t c1 = std::min(cellCount_, (std::uint32_t(band) + 1) << bandShift_);
            std::fill(start_.begin() + c0, start_.begin() + c1, 0u);
            const std::uint32_t r0 = bandStart_[band], r1 = bandStart_[band + 1];
            // Count, prefix-sum and scatter by cell, reading reference r's cell within the band
            // with localOf(r) and its triangle with triangleOf(r).
            std::uint32_t* __restrict startOfBand = start_.data() + c0;
            std::uint32_t* __restrict items = items_.data();
            auto sortBand = [&](auto localOf, auto triangleOf) {
                for (std::uint32_t r = r0; r < r1; ++r)
                    ++startOfBand[localOf(r)];
                std::uint32_t at = r0;
                for (std::uint32_t c = 0; c < c1 - c0; ++c) {
                    const std::uint32_t count = startOfBand[c];
                    startOfBand[c] = at;
                    at += count;
                }
                // Scatter with the starts as cursors, then shift the cursors back to the starts.
                for (std::uint32_t r = r0; r < r1; ++r)
                    items[startOfBand[localOf(r)]++] = triangleOf(r);
            };
            if (packed_) {
                const std::uint32_t* words = bandedTri_.data();
                const std::uint32_t shift = bandShift_, local = (1u << shift) - 1u;
                sortBand([&](std::uint32_t r) { return words[r] & local; },
                         [&](std::uint32_t r) { return words[r] >> shift; });
            } else {
                sortBand([&](std::uint32_t r) { return bandedCell_[r] - c0; },
                         [&](std::uint32_t r) { return bandedTri_[r]; });
            }
            for (std::uint32_t c = c1 - 1; c > c0; --c)
                start_[c] = start_[c - 1];
            start_[c0] = r0;
            cellsDone(BandLists{items_.data(), start_.data(), c0, c1, r1});
        }
    });
    start_[cellCount_] = std::uint32_t(total_);
}

std::size_t BinSort::memoryBytes() const {
    return (chunkBand_.capacity() + bandStart_.capacity() + bandedCell_.capacity() +
            bandedTri_.capacity() + start_.capacity() + items_.capacity()) *
           sizeof(std::uint32_t);
}

}  // namespace gnomon::detail
