#pragma once
// The order in which a light grid hands its triangles to the bin sort, so that every cell
// lists them nearest the light first: a shadow batch then stops at the first entry beyond all
// its rays (trace/shadow_local_kernel.inl, trace/shadow_sun_kernel.inl), since no later entry
// can block them either. "Distance" is the grid's lower bound per triangle: from a point or
// spot light (non-negative), or the depth along a directional light (any sign).
// Measured on the courtyard, half the entries a batch tested lay beyond its longest ray (353k
// of 696k a frame; Sponza 1.29M of 3.06M); skipping them one at a time cost more than it saved
// (a data-dependent branch per entry), and sorting each cell's list after the bin sort cost
// 5 ms a frame (lists of 30-250 entries, a mispredicted compare per entry). Ordering the
// triangles once instead is a counting sort of the triangles, not of their references.
//
// It pays only where triangles are large against the cells. The bin sort then reads each
// triangle's face rectangles in distance order, not id order: gnomon-render 1920x1200, one
// point light, 10-12 interleaved rounds, the build took +0.3 ms at 1 thread and +0.3-0.8 ms at
// 2 on the courtyard (7 references per triangle), for -0.6 / -0.2 ms of shadow rays, but on
// Sponza (45 per triangle) +0.5 ms of build saved 3.4 / 1.6 ms of shadow rays. So grids with
// fewer than kOrderedReferencesPerTriangle references per inserted triangle keep id order, and
// their batches do not stop early. A point or spot grid of mostly two-sided triangles is
// ordered from kOrderedTwoSidedReferences, since its cells then also keep their nearest
// triangles (LightGrid::boundCells): Sponza at 70 and 80 cells per face edge (485k and 583k
// references), frame -0.6 and -0.8 ms at 2 threads against id order (single runs).
//
// The key is a float's bits mapped to an unsigned integer that orders as the float does (the
// sign bit set for non-negative values, all bits flipped for negative ones), above its low 19
// mantissa bits (4 are kept): 8192 keys over all floats, each bucket 1/16 of an octave wide.
// The batch compares against the bucket's floor (`distanceFloor`, its smallest value), which
// never decreases along a list and is at most every later entry's distance, so the stop is
// exact.

#include <bit>
#include <cstdint>
#include <span>
#include <vector>

namespace gnomon::detail {

inline constexpr std::uint32_t kDistanceKeyShift = 19;
inline constexpr std::uint32_t kOrderedReferencesPerTriangle = 16;
inline constexpr std::uint32_t kOrderedTwoSidedReferences = 10;

/// The float's bits as an unsigned integer of the same order (for non-NaN floats).
inline std::uint32_t orderedBits(float d) {
    const std::uint32_t b = std::bit_cast<std::uint32_t>(d);
    return (b & 0x80000000u) ? ~b : b | 0x80000000u;
}
inline std::uint32_t distanceKey(float d) {
    return orderedBits(d) >> kDistanceKeyShift;
}

/// The smallest float with d's key: a lower bound of d and of every distance with a larger key.
/// For a non-negative d, d with its low kDistanceKeyShift bits cleared; for a negative one, d
/// with them set (NaN only for d = -infinity, which no finite triangle has).
inline float distanceFloor(float d) {
    const std::uint32_t low = (1u << kDistanceKeyShift) - 1u;
    const std::uint32_t b = std::bit_cast<std::uint32_t>(d);
    return std::bit_cast<float>((b & 0x80000000u) ? b | low : b & ~low);
}

/// The smallest distance of a cell's list [first, last) (infinity when empty). A list in
/// distance order has it among the entries of its first key: only those are read (the reads
/// are scattered over `distance`, so the rest of a long list is not touched).
inline float listMinimum(const std::uint32_t* first, const std::uint32_t* last,
                         const float* distance, bool ordered) {
    if (first == last) return __builtin_inff();
    float m = distance[*first];
    const std::uint32_t key = distanceKey(m);
    for (const std::uint32_t* at = first + 1; at != last; ++at) {
        const float d = distance[*at];
        if (ordered && distanceKey(d) != key) break;
        m = d < m ? d : m;
    }
    return m;
}

class DistanceOrder {
public:
    /// The triangles with refCount[i] > 0, sorted by (key of distance[i], i), or none (ordered()
    /// false) when they average fewer than `minReferences` references. The distances of those
    /// triangles are not NaN.
    void build(std::span<const std::uint32_t> refCount, const float* distance,
               std::uint32_t minReferences = kOrderedReferencesPerTriangle);
    /// Empty when not ordered.
    std::span<const std::uint32_t> order() const {
        return ordered_ ? std::span<const std::uint32_t>(order_) : std::span<const std::uint32_t>();
    }
    bool ordered() const { return ordered_; }
    /// The last build's triangles with any reference.
    std::uint64_t inserted() const { return inserted_; }
    /// The last build's references per triangle with any (0 when none had one).
    double referencesPerTriangle() const { return referencesPerTriangle_; }
    /// Not ordered, until the next build.
    void clear() { ordered_ = false; }
    /// Room for an order of `triangles` triangles, so that a later build() allocates nothing.
    void reserve(std::size_t triangles) {
        start_.reserve(kKeys + 1);
        order_.reserve(triangles);
    }
    std::size_t memoryBytes() const {
        return (start_.capacity() + order_.capacity()) * sizeof(std::uint32_t);
    }

private:
    static constexpr std::uint32_t kKeys = 1u << (32 - kDistanceKeyShift);
    std::vector<std::uint32_t> start_;  // kKeys + 1: counts, then cursors
    std::vector<std::uint32_t> order_;
    bool ordered_ = false;
    std::uint64_t inserted_ = 0;
    double referencesPerTriangle_ = 0.0;
};

}  // namespace gnomon::detail
