#pragma once
// An axis-aligned world-space box, empty until a point is added.

#include <cmath>

#include <glm/common.hpp>
#include <glm/vec3.hpp>

namespace gnomon::detail {

struct Box {
    glm::vec3 min{INFINITY};
    glm::vec3 max{-INFINITY};
    bool empty() const { return !(min.x <= max.x); }
    void extend(const glm::vec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void extend(const Box& b) {
        if (b.empty()) return;
        extend(b.min);
        extend(b.max);
    }
};

}  // namespace gnomon::detail
