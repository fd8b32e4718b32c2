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
/// ignores occluders beyond t = 1 - 1e-4 (kShadowSegmentEnd) to avoid self-shadowing through
/// rounding, so twice that is a tie.
inline constexpr double kEndTie = 2e-4;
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
    return nullptr;
}
inline bool isEyeTie(const reference::EyeHit& h) {
    return eyeTieKind(h) != nullptr;
}

/// How far, relative to its distance from the light, the module's float shading point may sit
/// from the true one: the depth error along the eye ray (~eps * distance / |cos|) plus the
/// rounding of absolute coordinates of P, the eye and the light (~eps * |x|). Dimensionless.
inline double shadowUncertainty(const reference::EyeHit& h, const reference::ShadowHit& s,
                                const glm::dvec3& eye, const glm::dvec3& light) {
    const double scale = h.distance / std::max(h.grazing, 1e-12) + glm::length(h.point) +
                         glm::length(eye) + glm::length(light);
    return scale / std::max(s.lightDistance, 1e-300);
}

/// Why the shadow of a visible point is a tie ("facing", "cone", "edge", "end"), or nullptr.
inline const char* shadowTieKind(const reference::EyeHit& h, const reference::ShadowHit& s,
                                 const glm::dvec3& eye, const Light& light) {
    const double tie = kShadowTie * shadowUncertainty(h, s, eye, glm::dvec3(light.position));
    const bool spot = light.type == LightType::kSpot;
    // Shadowed beyond doubt by the facing or cone test: occlusion cannot change the answer.
    if ((s.facingAway && s.facingMargin >= tie) || (spot && s.outsideCone && s.coneMargin >= tie))
        return nullptr;
    if (s.facingMargin < tie) return "facing";
    if (spot && s.coneMargin < tie) return "cone";
    if (s.edgeMargin < tie) return "edge";
    if (s.endMargin < kEndTie) return "end";
    return nullptr;
}
inline bool isShadowTie(const reference::EyeHit& h, const reference::ShadowHit& s,
                        const glm::dvec3& eye, const Light& light) {
    return shadowTieKind(h, s, eye, light) != nullptr;
}

}  // namespace gnomon::testing
