#pragma once
// Where this frame's visible surfaces can be: the world-space box around the parts of the
// eye grid's triangles inside the view frustum. Every eye hit lies inside it (grown by a
// rounding margin), which is what lets a directional light's grid cover exactly what the eye
// sees (issue 4) and lets lights that reach none of it be skipped.

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "gnomon/task_scheduler.h"
#include "gnomon/triangle_input.h"
#include "grid/eye_grid.h"
#include "grid/eye_view.h"

namespace gnomon::detail {

struct Box {
    glm::vec3 min{INFINITY};
    glm::vec3 max{-INFINITY};
    bool empty() const { return !(min.x <= max.x); }
    void extend(const glm::vec3& p);
    void extend(const Box& b);
};

class ReceiverBounds {
public:
    /// Recomputes the box from the triangles the eye grid lists this frame.
    void build(const TriangleInput& triangles, const EyeGrid& eyeGrid, const EyeView& view,
               TaskScheduler& scheduler);
    /// Empty when nothing is visible.
    const Box& box() const { return box_; }

private:
    std::vector<Box> perWorker_;
    Box box_;
};

}  // namespace gnomon::detail
