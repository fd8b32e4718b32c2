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
    /// A bound on the world coordinates of the listed triangles' vertices, which the rounding of
    /// their hit points is relative to (for blockerBounds).
    float scale() const { return scale_; }

private:
    Box box_;
    float scale_ = 0.0f;
};

/// The box that every triangle able to block a shadow ray from the point or spot light at
/// `light` to a point of `receivers` reaches, so a light grid leaves out the triangles whose
/// own box misses it (LightGrid::build). A shadow ray runs from its start to the light; its
/// start is the surface point moved towards the light along the ray and at most d off it
/// along the normal (geometry/hit_offset.h: d <= 3.5e-6 of the receiver triangle's largest
/// coordinate plus 1e-6 of the light's, with pointError's gamma(5) terms), and the surface
/// point lies in `receivers` (ReceiverBounds, or the hybrid pass's reconstructed points with
/// their error). So the ray lies in the box around `receivers` and the light, grown by
/// kBlockerGrowth = 1e-4 of `scale` (at least the receivers' own coordinates) and of the
/// light's: 28 times d. A triangle that misses that box misses every such ray.
Box blockerBounds(const Box& receivers, float scale, const glm::vec3& light);

}  // namespace gnomon::detail
