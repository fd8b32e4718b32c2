#include "grid/bin_sort.h"

#include <algorithm>

#include "grid/grow.h"

namespace gnomon::detail {
namespace {

// Triangles [chunkBegin(k), chunkBegin(k + 1)) form chunk k.
std::size_t chunkBegin(std::size_t k, std::size_t n) {
    return k * n / BinSort::kChunks;
}

}  // namespace

void BinSort::prepare(std::span<const std::uint32_t> refCount, std::uint32_t cellCount) {
    const std::size_t n = refCount.size();
    triangleCount_ = n;
    cellCount_ = cellCount;
    bandShift_ = 0;
    while ((cellCount_ >> bandShift_) >= kMaxBands)
        ++bandShift_;
    bandCount_ = (cellCount_ >> bandShift_) + 1;
    offset_.resize(n + 1);
    // Serial: one add per triangle, far below the cost of the scatter it feeds.
    std::uint32_t total = 0;
    for (std::size_t i = 0; i < n; ++i) {
        offset_[i] = total;
        total += refCount[i];
    }
    offset_[n] = total;
    total_ = total;
    resizeWithHeadroom(pairCell_, total);
}

void BinSort::sortByCell(TaskScheduler& scheduler) {
    const std::size_t n = triangleCount_;
    const std::uint32_t bands = bandCount_;
    chunkBand_.assign(std::size_t(kChunks) * bands, 0);

    // Level 1a: per chunk, references per band.
    scheduler.parallelFor(kChunks, 1, [&](std::size_t b, std::size_t e, std::uint32_t) {
        for (std::size_t k = b; k < e; ++k) {
            std::uint32_t* hist = chunkBand_.data() + k * bands;
            for (std::uint32_t r = offset_[chunkBegin(k, n)]; r < offset_[chunkBegin(k + 1, n)];
                 ++r)
                ++hist[pairCell_[r] >> bandShift_];
        }
    });
    // Level 1b: offsets in (band, chunk) order, which keeps triangle order within a band.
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
    // Level 1c: scatter into bands.
    resizeWithHeadroom(bandedCell_, total_);
    resizeWithHeadroom(bandedTri_, total_);
    scheduler.parallelFor(kChunks, 1, [&](std::size_t b, std::size_t e, std::uint32_t) {
        for (std::size_t k = b; k < e; ++k) {
            std::uint32_t* cursor = chunkBand_.data() + k * bands;
            for (std::size_t i = chunkBegin(k, n); i < chunkBegin(k + 1, n); ++i) {
                for (std::uint32_t r = offset_[i]; r < offset_[i + 1]; ++r) {
                    const std::uint32_t dst = cursor[pairCell_[r] >> bandShift_]++;
                    bandedCell_[dst] = pairCell_[r];
                    bandedTri_[dst] = std::uint32_t(i);
                }
            }
        }
    });

    // Level 2: each band sorted by cell, independently. start_[c] is first used as a count.
    start_.resize(std::size_t(cellCount_) + 1);
    resizeWithHeadroom(items_, total_);
    scheduler.parallelFor(bands, 1, [&](std::size_t b, std::size_t e, std::uint32_t) {
        for (std::size_t band = b; band < e; ++band) {
            const std::uint32_t c0 = std::uint32_t(band) << bandShift_;
            if (c0 >= cellCount_) continue;
            const std::uint32_t c1 = std::min(cellCount_, (std::uint32_t(band) + 1) << bandShift_);
            std::fill(start_.begin() + c0, start_.begin() + c1, 0u);
            const std::uint32_t r0 = bandStart_[band], r1 = bandStart_[band + 1];
            for (std::uint32_t r = r0; r < r1; ++r)
                ++start_[bandedCell_[r]];
            std::uint32_t at = r0;
            for (std::uint32_t c = c0; c < c1; ++c) {
                const std::uint32_t count = start_[c];
                start_[c] = at;
                at += count;
            }
            // Scatter with start_ as cursors, then shift the cursors back to the starts.
            for (std::uint32_t r = r0; r < r1; ++r)
                items_[start_[bandedCell_[r]]++] = bandedTri_[r];
            for (std::uint32_t c = c1 - 1; c > c0; --c)
                start_[c] = start_[c - 1];
            start_[c0] = r0;
        }
    });
    start_[cellCount_] = total_;
}

std::size_t BinSort::memoryBytes() const {
    return (offset_.capacity() + pairCell_.capacity() + chunkBand_.capacity() +
            bandStart_.capacity() + bandedCell_.capacity() + bandedTri_.capacity() +
            start_.capacity() + items_.capacity()) *
           sizeof(std::uint32_t);
}

}  // namespace gnomon::detail
