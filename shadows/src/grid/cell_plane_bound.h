#pragma once
// A lower bound of where a triangle's plane test can block a ray of one light-grid cell, from
// the cell's directions instead of from the triangle's nearest point. The distance bound of
// paper 5.2 (the triangle's nearest point to the light) is loose for a triangle large against
// the cells: a floor below a point light is near the light only under it, yet that distance
// bounds every cell it is listed in, so none of them lights a ray early. On Sponza (open, so
// no front face is culled and every receiver's own triangle is listed in its cell) no ray was
// early-lit at all. The any-hit test (trace/shadow_local_kernel.inl) blocks q when
// fl(q . n) > det; over the cell's directions w, q . n = |q| (w^ . n) <= |q| B with B an upper
// bound of w^ . n, so |q| < det / B leaves the ray lit by this triangle.
//
// B: a direction of the cell is w + X u + Y v in the face's orthonormal frame (grid/light_grid.h)
// with X in [x0, x1], Y in [y0, y1]; its dot with n is linear (largest at a corner), its length
// at least sqrt(1 + X^2 + Y^2) over the rectangle's point nearest the axis. Rounding:
// - the kernel's fl(q . n) exceeds q . n by at most gamma(3) sum |q_i n_i| <= gamma(3) |q| |n|_1
//   (4e-7 |q| |n|_1), and float rounding of B's own terms by a few ulps of
//   (|n_w| + |x| |n_u| + |y| |n_v|): both inside kCellRelativeMargin (|n|_1 + |n_u| + |n_v| +
//   |n_w|) (1 + extent) added to B;
// - the cell's rectangle is widened by kCellEdgeMargin of the face coordinate: the kernel's cell
//   coordinate ((x / extent + 1) / 2) res rounds by under 1e-6 of a cell edge at res <= 4096,
//   so a ray it puts in the cell has x within the widened rectangle;
// - the bound is shrunk by kCellShrink, covering det / B's and the length's roundings and the
//   kernel's |q|^2 < m^2 against |q| < m (each a few ulps).
// A spot face's border cells also hold the clamped rays beyond the face, so they get no plane
// bound. grid/cell_bound_kernel.inl computes the bounds; LightGrid::boundCells says where.

#include <cstdint>

namespace gnomon::detail {

inline constexpr float kCellEdgeMargin = 1e-5f;
inline constexpr float kCellRelativeMargin = 1e-5f;
inline constexpr float kCellShrink = 1.0f - 1e-5f;

/// Cell edge i of a face of `res` cells per edge covering face coordinates [-extent, extent],
/// widened by `widen` of the face coordinate.
inline float cellEdge(std::uint32_t i, std::uint32_t res, float extent, float widen) {
    return (float(i) * (2.0f / float(res)) - 1.0f + widen) * extent;
}

}  // namespace gnomon::detail
