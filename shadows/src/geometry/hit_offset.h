#pragma once
// Where a shadow ray starts: the visible hit moved off its surface by a bound on the
// floating-point error of the point and of the occlusion tests, so that the triangles around
// the hit (its neighbours in the same plane, the other side of a two-sided sheet) cannot
// shadow it through rounding (issue 4: no bias knob for users). The originating triangle
// itself is excluded by id. Error analysis in the style of Pharr, Jakob and Humphreys,
// Physically Based Rendering, 3rd ed., 3.9: gamma(n) = n eps / (1 - n eps), eps = 2^-24.

namespace gnomon::detail {

inline constexpr float kUnitRoundoff = 0.5f * 1.1920929e-7f;  // 2^-24
inline constexpr float gamma(int n) {
    return float(n) * kUnitRoundoff / (1.0f - float(n) * kUnitRoundoff);
}

/// Relative rounding of an occlusion test (light-relative differences and dot products of
/// three terms: below gamma(5) each side) with a factor two for the two sides of the
/// comparison and sqrt(3) from max-norms to lengths, rounded up to a power of two. The soft
/// path's offset (both sides, trace/soft_tile.cpp).
inline constexpr float kTestRounding = 32.0f * kUnitRoundoff;
/// The query's side alone: gamma(5) sqrt(3) rounded up to a power of two. The hard-shadow
/// kernels (trace/shadow_local_kernel.inl, shadow_sun_kernel.inl) offset by this much of the
/// test's scale, since their grids bound the triangle's side of each test from its own
/// operands (grid/light_grid.h, grid/sun_setup_kernel.inl): a point d off an occluder's
/// plane on the light's side is then never found beyond it.
inline constexpr float kQueryRounding = 16.0f * kUnitRoundoff;

/// The offset distance for a hit with interpolation error `pointError`, coordinates of
/// magnitude `pointScale` (max-norm of the point: the offset's own addition rounds by that
/// much) and occlusion tests on vectors of magnitude `testScale`.
inline float hitOffset(float pointError, float pointScale, float testScale) {
    return pointError + 4.0f * kUnitRoundoff * pointScale + kTestRounding * testScale;
}

/// Along the ray, at most this many offset distances: beyond that (light within ~7.2 degrees
/// of the surface's plane) the rest of the clearance is taken along the normal. The move along
/// the ray skips whatever crosses it there, so it must stay within the reference's end tie
/// (tests/shadows/tie_policy.h, kEndTie = 1e-5 of the segment, or of the scene for a sun):
/// 8 x the query's share (kQueryRounding x |q|, or x the receivers' extent) is 7.6e-6 of it.
/// At 16 (with twice the offset) a grazing ray skipped an occluder crossing it 2e-5 of the
/// segment from the point, with the point 1.8e-4 beyond the occluder's plane
/// (tests/fuzz_corpus/grid_trace/false_light_near_shared_vertex). The move along the normal
/// shifts the ray sideways instead, by up to the offset, which for a sun (offset relative to
/// the receivers' extent) can exceed the reference's edge tie: at 4 the fuzzer found such
/// false shadows under suns 7-14 degrees above a surface, at 8 none in the same inputs, and
/// at 8 it found them (and false light) under suns 0.17-0.58 degrees above one
/// (grid_trace/sun_grazing_*). So the sun kernel now traces the line through p from p +
/// along * toLight, and asks an occluder to be upstream of this function's start as well.
inline constexpr float kMaxAlongRay = 8.0f;

/// The point-light kernel's move along the ray is also at most this fraction of the segment
/// |q| (trace/shadow_local_kernel.inl), the rest of the clearance taken along the normal as at
/// grazing light. kMaxAlongRay offsets stay within it while d is mostly the query's share (8 x
/// kQueryRounding x the max-norm of q), and it is inside the reference's end tie (1e-5). A point
/// with a large error bound does not: a huge receiver 0.5 from a spot (4.3e-6 of its 4.9e-6
/// offset the point's bound) moved 3.9e-5 along a grazing ray, 7.9e-5 of the segment, past an
/// occluder crossed 2.7e-5 from it that it lies 2.2e-5 beyond
/// (tests/fuzz_corpus/grid_trace/spot_huge_receiver_skipped_occluder). The courtyard, Sponza
/// and the bunny under their bench lights never reach the cap (outputs byte-identical).
inline constexpr float kStartSkip = 7.6e-6f;

// The shadow ray's start (the hard kernels, trace/shadow_local_kernel.inl and
// shadow_sun_kernel.inl): p moved off its plane (unit normal n, on the light's side) by at least
// d. The move is along the ray towards the light (unit t), along = min(d / (n . t),
// kMaxAlongRay d), and for a point light at most kStartSkip |q|, so the ray keeps the exact
// direction from p and no occluder edge near it changes side (a move along the normal turns the
// ray by d / distance, which flipped rays passing 1e-6 rad from an edge against Embree and the
// reference). Only where that move would skip a long stretch of the ray is the rest of the
// clearance, max(0, d - along (n . t)), taken along the normal; a sun's ray keeps the line
// through p and uses that start only for its upstream test.

}  // namespace gnomon::detail
