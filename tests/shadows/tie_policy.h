#pragma once
// When the module (float) may disagree with the reference (double): only where the reference
// names the pixel a tie. Every threshold is stated here once, with the reasoning, so a change
// is visible in review. All margins come from tests/reference/brute_force_tracer.h.

#include <algorithm>

#include <glm/geometric.hpp>

#include "brute_force_tracer.h"
#include "gnomon/light.h"

namespace gnomon::testing {

/// Eye-ray ties: angular distance (sine) to a deciding edge, relative depth gap between the two
/// nearest hits scaled by the grazing factor (float depth error grows like eps / |cos|), and
/// |cos| of a deciding back-face cull. 1e-5 rad is ~1/1000 pixel at the test resolutions and
/// ~100 float ulps of a direction.
inline constexpr double kEyeTie = 1e-5;
/// Depth agreement asked of the module when it finds the same triangle (relative).
inline constexpr double kDepthTolerance = 1e-4;
/// A same-triangle depth beyond kDepthTolerance is a tie only at grazing angles, where the
/// float depth error (~16 eps / |cos|) can reach it: |cos| < 1e-2.
inline constexpr double kGrazingTie = 1e-2;
/// Shadow ties, in units of the shading point's own float uncertainty (see
/// shadowUncertainty): the facing cosine, the cone angle and the angular edge distance seen
/// from the light must each exceed kShadowTie * uncertainty to be decided.
inline constexpr double kShadowTie = 2e-6;
/// Occluders within this fraction of the segment from P (or from the light): the module
/// starts the ray at P moved off its surface by P's error bound and the query's rounding
/// (shadows/src/geometry/hit_offset.h: 16 ulps of the light-relative coordinates, ~1e-6), and
/// at grazing light up to kMaxAlongRay = 8 such distances along the ray (~7.6e-6 of the
/// segment), so an occluder that near P is a tie; 1e-5 leaves a factor 1.3 for the point's own
/// error. (With the move allowed 16 distances of a twice larger offset, ~3e-5, a grazing ray
/// skipped a real occluder 2e-5 of the segment from P: fuzz_grid_trace's
/// false_light_near_shared_vertex, now a seed and a test in shadows/exactness_test.cpp.) The
/// reference divides ShadowHit::endMargin by the crossing's condition (a tilted occluder much
/// wider than its plane's distance from the light is placed only to ~eps x that ratio:
/// OriginView::crossingCondition), so this one constant serves every occluder.
inline constexpr double kEndTie = 1e-5;
/// A sun's edge tests run on coordinates projected onto its light plane
/// (shadows/src/trace/shadow_sun_kernel.inl: du (pv - bv) - dv (pu - bu), float), so their
/// rounding grows with the occluder's own coordinates, which the point's uncertainty above does
/// not see (a point light's has |L|, and its edge planes pass through the light). The module's
/// bound, as a distance across the edge: the projections of the vertices (gamma(3) of their
/// coordinates, twice), the differences pv - bv, pu - bu (half an ulp of the vertices' each)
/// and the two products and their difference (gamma(2) of the products over the edge's
/// length), about 7 eps of the largest vertex coordinate; 8 here. Measured: an edge from
/// (-8, 33/4, 0) to (8, -8, 0) passed 8.7e-7 from the exact ray (lit), and the module's edge
/// function came out exactly 0 (its products, 130.0034, are 1.5e-5 apart per ulp), i.e. inside
/// (fuzz_grid_trace, tests/fuzz_corpus/README.md). 8 eps x 8.25 = 3.9e-6 still leaves the
/// fuzzer the 5.8e-6 and 1.09e-5 margins of the sun_grazing_* seeds (the sideways-moved ray).
/// Applied in fuzz/fuzz_grid_trace.cpp to a sun's occluders crossed upstream of the point.
inline constexpr double kSunEdgeRounding = 8.0 * 0x1p-24;
/// Alpha tests within this many texels of a texel boundary: the module interpolates texture
/// coordinates in float (~1e-7 relative, i.e. 1e-4 texel on a 1024 texture), the reference in
/// double.
inline constexpr double kAlphaTie = 1e-3;
/// Ties may be at most this fraction of the compared pixels (a guard against a reference or a
/// policy that names everything a tie). Edge ties are intrinsic to a scene's density: about
/// (edge length per pixel) * 2 kEyeTie / (pixel angle). Measured: eye <= 0.3% on the generated
/// scenes and the courtyard except the grazing view (0.6%: box-ground contact lines seen at
/// |cos| ~ 0.02), 0.6-0.7% on the Stanford bunny at 96 px (7.5 triangles per covered pixel);
/// masks <= 0.4% everywhere.
inline constexpr double kMaxTieFraction = 0.01;
/// Grid invariants: a ray that passes within this angle of a triangle's edge may be missing
/// from the cell or tile (floating-point footprint); such rays are counted and printed.
inline constexpr double kGridTie = 1e-6;

/// Why the eye ray is a tie ("edge", "depth", "cull"), or nullptr when it is decided.
inline const char* eyeTieKind(const reference::EyeHit& h) {
    const double grazing = std::min(h.grazing, h.secondGrazing);
    if (h.edgeMargin < kEyeTie) return "edge";
    if (h.depthGap * grazing < kEyeTie) return "depth";
    if (h.cullMargin < kEyeTie) return "cull";
    if (h.alphaMargin < kAlphaTie) return "alpha";
    return nullptr;
}
inline bool isEyeTie(const reference::EyeHit& h) {
    return eyeTieKind(h) != nullptr;
}

/// How far, relative to its distance from the light, the module's float shading point may sit
/// from the true one: the depth error along the eye ray (~eps * distance / |cos|) plus the
/// rounding of absolute coordinates of P, the eye and the light (~eps * |x|). Dimensionless.
/// For a directional light pass the origin as `light` (it has no position) : its
/// ShadowHit::lightDistance is the scene scale its margins are measured in.
inline double shadowUncertainty(const reference::EyeHit& h, const reference::ShadowHit& s,
                                const glm::dvec3& eye, const glm::dvec3& light) {
    const double scale = h.distance / std::max(h.grazing, 1e-12) + glm::length(h.point) +
                         glm::length(eye) + glm::length(light);
    return scale / std::max(s.lightDistance, 1e-300);
}

/// Why the shadow of a visible point is a tie ("facing", "cone", "edge", "end"), or nullptr.
inline const char* shadowTieKind(const reference::EyeHit& h, const reference::ShadowHit& s,
                                 const glm::dvec3& eye, const Light& light) {
    const bool sun = light.type == LightType::kDirectional;
    const glm::dvec3 l = sun ? glm::dvec3(0.0) : glm::dvec3(light.position);
    const double tie = kShadowTie * shadowUncertainty(h, s, eye, l);
    const bool spot = light.type == LightType::kSpot;
    // Shadowed beyond doubt by the facing, cone or range test: occlusion cannot change it.
    if ((s.facingAway && s.facingMargin >= tie) || (spot && s.outsideCone && s.coneMargin >= tie) ||
        (s.outsideRange && s.rangeMargin >= tie))
        return nullptr;
    if (s.facingMargin < tie) return "facing";
    if (spot && s.coneMargin < tie) return "cone";
    if (s.rangeMargin < tie) return "range";
    if (s.edgeMargin < tie) return "edge";
    if (s.endMargin < kEndTie) return "end";
    if (s.alphaMargin < kAlphaTie) return "alpha";
    return nullptr;
}
inline bool isShadowTie(const reference::EyeHit& h, const reference::ShadowHit& s,
                        const glm::dvec3& eye, const Light& light) {
    return shadowTieKind(h, s, eye, light) != nullptr;
}

}  // namespace gnomon::testing
