// The bin sort's cell lists against an independent reference: every (cell, triangle) pair the
// triangles hand over, sorted by cell and then by triangle id. On both sides of the limit
// where a band's references fit in one packed word each (triangle ids below 2^(32 - s) for
// bands of 2^s cells, grid/bin_sort.h), so the packed and the two-array paths are both run;
// with one thread and with several, which must list the same. With a caller's order (the light
// grids hand their triangles over nearest first), each cell lists its triangles in that order.

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "grid/bin_sort.h"

namespace gnomon::testing {
namespace {

// 2^20 cells: bands of 2^13 cells (under 256 bands), so ids pack while below 2^19.
constexpr std::uint32_t kCells = 1u << 20;
constexpr std::size_t kPackingLimit = std::size_t(1) << 19;

struct Span {
    std::uint32_t first, count;
};

// Per triangle one or two runs of 1-8 consecutive cells at scattered places, the second in the
// upper half of the cells so that they never overlap, some crossing a band boundary; from a
// fixed linear congruential sequence.
std::vector<std::vector<Span>> makeSpans(std::size_t triangles) {
    std::vector<std::vector<Span>> spans(triangles);
    std::uint64_t state = 0x9E3779B97F4A7C15ull;
    auto next = [&] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return std::uint32_t(state >> 33);
    };
    for (std::vector<Span>& s : spans) {
        const int runs = 1 + int(next() % 2);
        for (int r = 0; r < runs; ++r) {
            constexpr std::uint32_t kHalf = kCells / 2;
            const std::uint32_t count = 1 + next() % 8;
            std::uint32_t first = next() % (kHalf - 16);
            // Every 16th run straddles a band boundary (or ends on it, for one cell).
            if (next() % 16 == 0) first = ((first >> 13) << 13) + (1u << 13) - count / 2 - 1;
            s.push_back({r * kHalf + std::min(first, kHalf - count), count});
        }
    }
    return spans;
}

// A scheduler that runs subranges in reverse order, under two worker indices: the output must
// not depend on the order chunks run in.
class ReversedScheduler final : public TaskScheduler {
public:
    std::uint32_t workerCount() const noexcept override { return 2; }
    void parallelFor(std::size_t count, std::size_t grain, RangeTask task) override {
        if (grain == 0) grain = 1;
        std::vector<std::pair<std::size_t, std::size_t>> ranges;
        for (std::size_t b = 0; b < count; b += grain)
            ranges.push_back({b, std::min(count, b + grain)});
        for (std::size_t i = ranges.size(); i-- > 0;)
            task(ranges[i].first, ranges[i].second, std::uint32_t(i % 2));
    }
};

// `order`: the triangles to hand over, in this order (empty: all, ascending id); the others get
// no cells.
void expectListsOfTheReference(std::size_t triangles, TaskScheduler& scheduler,
                               const std::vector<std::uint32_t>& order = {}) {
    std::vector<std::vector<Span>> spans = makeSpans(triangles);
    std::vector<std::uint32_t> visit = order;
    if (order.empty()) {
        for (std::size_t i = 0; i < triangles; ++i)
            visit.push_back(std::uint32_t(i));
    } else {
        std::vector<bool> listed(triangles, false);
        for (std::uint32_t id : order)
            listed[id] = true;
        for (std::size_t i = 0; i < triangles; ++i)
            if (!listed[i]) spans[i].clear();
    }
    std::vector<std::uint32_t> refCount(triangles, 0);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;  // (cell, triangle)
    for (const std::uint32_t i : visit) {
        for (const Span& s : spans[i]) {
            refCount[i] += s.count;
            for (std::uint32_t c = s.first; c < s.first + s.count; ++c)
                pairs.push_back({c, std::uint32_t(i)});
        }
    }
    std::stable_sort(pairs.begin(), pairs.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });

    detail::BinSort bins;
    ASSERT_TRUE(bins.build(
        refCount, order, kCells, detail::BinSort::kMaxReferences, scheduler,
        [&](std::size_t i, auto&& sink) {
            for (const Span& s : spans[i])
                sink(s.first, s.count);
        },
        [](const detail::BinSort::BandLists&) {}));
    ASSERT_EQ(bins.references(), pairs.size());
    std::size_t at = 0, mismatches = 0;
    for (std::uint32_t c = 0; c < kCells; ++c) {
        for (const std::uint32_t id : bins.cell(c)) {
            if (at >= pairs.size()) {
                ++mismatches;
                break;  // more entries than the reference: reported by the counts below
            }
            const bool same = pairs[at].first == c && pairs[at].second == id;
            if (!same && ++mismatches <= 5)
                ADD_FAILURE() << triangles << " triangles: cell " << c << " lists " << id
                              << " where the reference has cell " << pairs[at].first
                              << ", triangle " << pairs[at].second;
            ++at;
        }
    }
    EXPECT_EQ(at, pairs.size()) << triangles << " triangles";
    EXPECT_EQ(mismatches, 0u) << triangles << " triangles";
}

TEST(BinSort, ListsEveryCellsTrianglesInIdOrderBelowThePackingLimit) {
    SerialScheduler serial;
    expectListsOfTheReference(kPackingLimit, serial);
    ReversedScheduler reversed;
    expectListsOfTheReference(kPackingLimit, reversed);
}

TEST(BinSort, ListsEveryCellsTrianglesInIdOrderPastThePackingLimit) {
    SerialScheduler serial;
    expectListsOfTheReference(kPackingLimit + 1, serial);
    ReversedScheduler reversed;
    expectListsOfTheReference(kPackingLimit + 1, reversed);
}

// Every third triangle left out, the rest in a scrambled order (a multiplicative permutation
// of the ids): lists in that order, not by id.
std::vector<std::uint32_t> scrambledOrder(std::size_t triangles) {
    std::vector<std::uint32_t> order;
    for (std::size_t k = 0; k < triangles; ++k) {
        const std::uint32_t id = std::uint32_t((k * 2654435761ull) % triangles);
        if (id % 3 != 0) order.push_back(id);
    }
    return order;
}

TEST(BinSort, ListsEveryCellsTrianglesInTheGivenOrderBelowThePackingLimit) {
    const std::vector<std::uint32_t> order = scrambledOrder(kPackingLimit);
    SerialScheduler serial;
    expectListsOfTheReference(kPackingLimit, serial, order);
    ReversedScheduler reversed;
    expectListsOfTheReference(kPackingLimit, reversed, order);
}

TEST(BinSort, ListsEveryCellsTrianglesInTheGivenOrderPastThePackingLimit) {
    const std::vector<std::uint32_t> order = scrambledOrder(kPackingLimit + 1);
    SerialScheduler serial;
    expectListsOfTheReference(kPackingLimit + 1, serial, order);
    ReversedScheduler reversed;
    expectListsOfTheReference(kPackingLimit + 1, reversed, order);
}

}  // namespace
}  // namespace gnomon::testing
