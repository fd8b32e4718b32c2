// The light grids' distance order (grid/distance_order.h) against what the shadow batches rely
// on: it holds every inserted triangle once and no other; along it the floors never decrease,
// each floor is at most its own distance (so every later triangle's distance is at least an
// earlier floor: the exact stop), equal floors keep ascending ids (deterministic lists), and a
// floor is within 1/16 of its distance (the buckets are fine enough to stop early), for
// distances of either sign (a directional light's depths). Floors of hand-picked values are
// checked against their binary expansions.

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "grid/distance_order.h"

namespace gnomon::testing {
namespace {

TEST(DistanceOrder, FloorsKeepTheTopFourMantissaBits) {
    // 1.03 = 1.000010... in binary: floor 1; 1.07 = 1.000100...: floor 1 + 1/16.
    EXPECT_EQ(detail::distanceFloor(1.03f), 1.0f);
    EXPECT_EQ(detail::distanceFloor(1.07f), 1.0625f);
    EXPECT_EQ(detail::distanceFloor(100.0f), 100.0f);  // 1.5625 x 64: four bits suffice
    EXPECT_EQ(detail::distanceFloor(101.0f), 100.0f);
    EXPECT_EQ(detail::distanceFloor(0.0f), 0.0f);
    const float inf = std::numeric_limits<float>::infinity();
    EXPECT_EQ(detail::distanceFloor(inf), inf);
    const float tiny = std::numeric_limits<float>::denorm_min();
    EXPECT_EQ(detail::distanceFloor(tiny), 0.0f);  // below the first bucket's floor
    // A directional light's depths may be negative: the floor is the bucket's most negative
    // value, -1 - (1/16 - 2^-23) for -1 (the low 19 mantissa bits set).
    EXPECT_EQ(detail::distanceFloor(-1.0f), -(1.0625f - 0x1p-23f));
    EXPECT_EQ(detail::distanceFloor(-1.07f), -(1.125f - 0x1p-23f));
    EXPECT_LT(detail::distanceFloor(-0.0f), 0.0f);
    EXPECT_LT(detail::distanceKey(-2.0f), detail::distanceKey(-1.0f));
    EXPECT_LT(detail::distanceKey(-0.0f), detail::distanceKey(0.0f));
    EXPECT_EQ(detail::distanceKey(0.0f), detail::distanceKey(tiny));  // one bucket
    EXPECT_LT(detail::distanceKey(0.0f), detail::distanceKey(1.0f));
}

TEST(DistanceOrder, InsertedTrianglesNearestFirstWithIdsBreakingTies) {
    constexpr std::size_t kTriangles = 20000;
    std::vector<float> distance(kTriangles);
    std::vector<std::uint32_t> refCount(kTriangles);
    std::uint64_t state = 12345;
    auto next = [&] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return std::uint32_t(state >> 33);
    };
    for (std::size_t i = 0; i < kTriangles; ++i) {
        // Distances over +-2^-12 .. 2^12 (a directional light's depths have either sign) with
        // repeats, signed zeros, infinity and denormals.
        const std::uint32_t r = next();
        const float magnitude = std::ldexp(float(r % 65536) / 65536.0f, int(r % 25) - 12);
        const float special[6] = {0.0f,
                                  std::numeric_limits<float>::infinity(),
                                  std::numeric_limits<float>::denorm_min() * float(r % 100),
                                  5.0f,
                                  -0.0f,
                                  -5.0f};
        distance[i] = r % 16 < 6 ? special[r % 16] : (r % 16 < 9 ? -magnitude : magnitude);
        refCount[i] = (next() % 5 == 0) ? 0 : 1 + next() % 9;  // a fifth not inserted
    }
    detail::DistanceOrder order;
    // 1-9 references per inserted triangle: below the default threshold, so no order.
    order.build(refCount, distance.data());
    EXPECT_FALSE(order.ordered());
    EXPECT_TRUE(order.order().empty());
    auto check = [&] {
        order.build(refCount, distance.data(), 1);
        ASSERT_TRUE(order.ordered());
        const auto ids = order.order();
        std::vector<int> seen(kTriangles, 0);
        for (std::uint32_t id : ids) {
            ASSERT_LT(id, kTriangles);
            ++seen[id];
        }
        for (std::size_t i = 0; i < kTriangles; ++i)
            ASSERT_EQ(seen[i], refCount[i] > 0 ? 1 : 0) << "triangle " << i;
        for (std::size_t k = 0; k < ids.size(); ++k) {
            const float d = distance[ids[k]], floor = detail::distanceFloor(d);
            ASSERT_LE(floor, d) << "position " << k;
            // Below the normal floats the mantissa holds the magnitude: a floor of 0.
            if (std::isnormal(d) && d < std::numeric_limits<float>::infinity()) {
                ASSERT_LT(d - floor, std::fabs(d) / 16.0f) << "position " << k;
            }
            if (k == 0) continue;
            const float before = detail::distanceFloor(distance[ids[k - 1]]);
            ASSERT_LE(before, floor) << "position " << k;
            if (before == floor) {
                ASSERT_LT(ids[k - 1], ids[k]) << "position " << k;
            }
        }
    };
    check();
    // Rebuilt with other distances, the buffers are reused and the order follows the new ones.
    for (float& d : distance)
        d = 1.0f / (1.0f + d);
    check();
}

}  // namespace
}  // namespace gnomon::testing
