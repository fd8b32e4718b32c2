#include "grid/distance_order.h"

#include "grid/grow.h"

namespace gnomon::detail {

// Serial: three passes over the triangles (not their references), ~0.06 ms for 64k; the bin
// sort after it, over 16 or more references per triangle here, is the part that needs the
// workers.
void DistanceOrder::build(std::span<const std::uint32_t> refCount, const float* distance,
                          std::uint32_t minReferences) {
    std::uint64_t inserted = 0, references = 0;
    for (const std::uint32_t r : refCount) {
        inserted += r != 0;
        references += r;
    }
    inserted_ = inserted;
    referencesPerTriangle_ = inserted > 0 ? double(references) / double(inserted) : 0.0;
    ordered_ = inserted > 0 && references >= std::uint64_t(minReferences) * inserted;
    if (!ordered_) return;
    start_.assign(kKeys + 1, 0u);
    for (std::size_t i = 0; i < refCount.size(); ++i) {
        if (refCount[i] == 0) continue;
        ++start_[distanceKey(distance[i])];
    }
    std::uint32_t at = 0;
    for (std::uint32_t& s : start_) {
        const std::uint32_t count = s;
        s = at;
        at += count;
    }
    resizeWithHeadroom(order_, inserted);
    for (std::size_t i = 0; i < refCount.size(); ++i) {
        if (refCount[i] == 0) continue;
        order_[start_[distanceKey(distance[i])]++] = std::uint32_t(i);
    }
}

}  // namespace gnomon::detail
