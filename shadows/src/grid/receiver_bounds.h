#pragma once
// Where this frame's visible surfaces can be: the world-space box around the parts of the
// eye grid's triangles inside the view frustum. Every eye hit lies inside it (grown by a
// rounding margin), which is what lets a directional light's grid cover exactly what the eye
// sees (issue 4) and lets lights that reach none of it be skipped.

#include "geometry/box.h"
#include "grid/eye_grid.h"
#include "grid/eye_view.h"

namespace gnomon::detail {

class ReceiverBounds {
public:
    /// The eye grid's box of this frame (gathered by its setup step, grid/eye_setup_kernel.inl)
    /// grown by the margin below.
    void build(const EyeGrid& eyeGrid, const EyeView& view);
    /// Empty when nothing is visible.
    const Box& box() const { return box_; }

private:
    Box box_;
};

}  // namespace gnomon::detail
