#pragma once
// The measurement of paper Table 5: how many cells the soft-shadow rays would cross in an
// ordinary world-space 3D grid over the same casters with (about) as many cells as the
// perspective grid. No triangles are binned: a segment in general position crosses
// 1 + |dx| + |dy| + |dz| cells of a regular grid, dx the difference of its end cells' x
// indices (one boundary at a time), which is exactly the step count of a 3D-DDA traversal of
// the whole segment. The perspective grid's count is taken the same way (whole segment, no
// early exit), so the two numbers compare the structures, not the occluders.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include <glm/vec3.hpp>

#include "grid/receiver_bounds.h"

namespace gnomon::detail {

class RegularGridCount {
public:
    /// A grid over `box` with about `cells` cubic cells (at least one per axis).
    void reset(const Box& box, std::uint64_t cells) {
        box_ = box;
        if (box.empty() || cells == 0) {
            n_[0] = n_[1] = n_[2] = 0;
            return;
        }
        const glm::vec3 e = glm::max(box.max - box.min, glm::vec3(1e-6f));
        const double h = std::cbrt(double(e.x) * e.y * e.z / double(cells));
        for (int k = 0; k < 3; ++k) {
            n_[k] = std::max(1, int(std::lround(double(e[k]) / h)));
            inv_[k] = float(n_[k]) / e[k];
        }
    }
    std::uint64_t cellCount() const { return std::uint64_t(n_[0]) * n_[1] * n_[2]; }

    /// Cells the segment a -> b crosses inside the box (0 when it misses the box).
    std::uint32_t cellsCrossed(const glm::vec3& a, const glm::vec3& b) const {
        if (n_[0] == 0) return 0;
        float t0 = 0.0f, t1 = 1.0f;
        const glm::vec3 d = b - a;
        for (int k = 0; k < 3; ++k) {
            if (d[k] == 0.0f) {
                if (a[k] < box_.min[k] || a[k] > box_.max[k]) return 0;
                continue;
            }
            float ta = (box_.min[k] - a[k]) / d[k], tb = (box_.max[k] - a[k]) / d[k];
            if (ta > tb) std::swap(ta, tb);
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
        }
        if (!(t0 <= t1)) return 0;
        std::uint32_t cells = 1;
        for (int k = 0; k < 3; ++k) {
            const int i0 = index(k, a[k] + t0 * d[k]), i1 = index(k, a[k] + t1 * d[k]);
            cells += std::uint32_t(std::abs(i1 - i0));
        }
        return cells;
    }

private:
    int index(int k, float x) const {
        const int i = int(std::floor((x - box_.min[k]) * inv_[k]));
        return std::clamp(i, 0, n_[k] - 1);
    }
    Box box_;
    int n_[3] = {0, 0, 0};
    float inv_[3] = {1.0f, 1.0f, 1.0f};
};

}  // namespace gnomon::detail
