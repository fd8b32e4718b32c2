#pragma once
// Two builds of one light grid compared bit for bit, for the tests that hold every SIMD width's
// build against the one-lane build (light_grid_test, directional_grid_test).

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>

namespace gnomon::testing {

/// The first difference between two builds of a grid (LightGrid or DirectionalGrid) over
/// `cells` cells: a cell's list (`list(grid, cell)`), its distance bound (cellMinima()), or the
/// setup of a listed triangle (triangle(id)); empty when there is none.
template <class Grid, class List>
std::string firstGridDifference(const Grid& ref, const Grid& got, std::uint32_t cells,
                                List&& list) {
    for (std::uint32_t c = 0; c < cells; ++c) {
        const auto a = list(ref, c), b = list(got, c);
        if (!std::equal(a.begin(), a.end(), b.begin(), b.end()))
            return "the list of cell " + std::to_string(c);
        if (std::memcmp(&ref.cellMinima()[c], &got.cellMinima()[c], sizeof(float)) != 0)
            return "the bound of cell " + std::to_string(c);
        for (const std::uint32_t id : a)
            if (std::memcmp(&ref.triangle(id), &got.triangle(id), sizeof ref.triangle(id)) != 0)
                return "the setup of triangle " + std::to_string(id);
    }
    return {};
}

}  // namespace gnomon::testing
