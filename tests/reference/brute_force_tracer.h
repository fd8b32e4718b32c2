#pragma once
// The ground truth the shadows module is tested against: every ray against every triangle, in
// double precision, straight from the pixel-ray and mask definitions of /work/shared/CONTRACT.md.
// It shares no code with shadows/src; it reads only the public input types. Deliberately
// O(rays x triangles): tests keep images small.
//
// Besides the answer, every query returns "tie margins": how far the answer is from flipping.
// A module working in float may legitimately disagree only where a margin is tiny, so tests
// allow mismatches only at pixels the reference itself names as ties.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "gnomon/camera.h"
#include "gnomon/light.h"
#include "gnomon/triangle_input.h"

namespace gnomon::reference {

inline constexpr std::uint32_t kNoHit = 0xffffffffu;
inline constexpr double kInf = std::numeric_limits<double>::infinity();
/// Margins saturate here: anything farther from a tie than this is reported as kMarginCap
/// (about a tenth of a pixel at the test resolutions, far above any tie threshold).
inline constexpr double kMarginCap = 1e-3;

/// The frame's triangles in double: 3 vertices per triangle, the closed flag (never set on an
/// alpha-tested triangle: a cut-out has no inside) and the alpha masks.
struct Triangles {
    std::vector<glm::dvec3> vertices;
    std::vector<std::uint8_t> closed;
    std::vector<glm::dvec2> uvs;          ///< 3 per triangle, or empty
    std::vector<const AlphaMask*> alpha;  ///< per triangle (null: opaque), or empty
    std::size_t size() const { return closed.size(); }
    const glm::dvec3& vertex(std::size_t tri, int k) const { return vertices[3 * tri + k]; }
    const AlphaMask* mask(std::size_t tri) const { return alpha.empty() ? nullptr : alpha[tri]; }
};
/// Copies the input. The masks are referenced, not copied: they must outlive the result.
Triangles toDouble(const TriangleInput& input);

/// CONTRACT.md's alpha test at barycentric weights w (summing to 1) of an alpha-tested
/// triangle: the nearest texel with wrap-around, solid where alpha >= cutoff * 255. `margin`
/// receives the distance, in texels, from the sample to the nearest texel boundary (the
/// decision may flip within float rounding of it).
bool alphaSolid(const Triangles& triangles, std::size_t tri, const glm::dvec3& w, double& margin);
/// The pixel rays of CONTRACT.md, basis built in double from the float camera.
struct PixelCamera {
    glm::dvec3 eye{0.0}, right{1.0, 0.0, 0.0}, up{0.0, 1.0, 0.0}, forward{0.0, 0.0, -1.0};
    double pixelSize = 0.0;  ///< image-plane size of one pixel at distance 1
    std::uint32_t width = 0, height = 0;
    /// Normalised direction through the centre of pixel (x, y), row 0 at the top.
    glm::dvec3 direction(std::uint32_t x, std::uint32_t y) const;
};
/// Empty when the camera is degenerate (eye == target, up parallel to the view, bad fov/size).
std::optional<PixelCamera> makePixelCamera(const Camera& camera);

/// One triangle against the line from an origin along d (d need not be normalised).
struct LineTest {
    /// Smallest signed angular distance (sine of the angle) from the ray to the three planes
    /// through the origin and an edge, positive inside: >= 0 iff the ray passes through the
    /// triangle (t > 0). For a miss, |edge| is a lower bound of the ray's angular distance to the
    /// triangle. A miss by more than kMarginCap may stop early: edge is then some value below
    /// -kMarginCap and t is NaN. -inf for degenerate triangles.
    double edge = -kInf;
    /// Where the line crosses the triangle's plane, in units of |d|; NaN if parallel.
    double t = std::numeric_limits<double>::quiet_NaN();
    /// cos of the angle between d and the triangle's CCW normal: < 0 means the origin sees
    /// the front face.
    double cosine = 0.0;
    bool hits() const { return edge >= 0.0 && t > 0.0; }
};

/// Triangles as seen from one origin (an eye or a light), precomputed so that a ray test is
/// three dot products.
class OriginView {
public:
    /// `triangles` must outlive the view.
    OriginView(const Triangles& triangles, const glm::dvec3& origin);
    LineTest test(std::size_t tri, const glm::dvec3& d) const {
        return test(tri, d, 1.0 / std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z));
    }
    /// Same, with 1 / |d| given (one square root per ray instead of per triangle).
    LineTest test(std::size_t tri, const glm::dvec3& d, double inverseLength) const;
    /// For a ray that misses: its angular distance (sine) to the triangle's ray cone, i.e. to
    /// the nearest point of a face of the cone (one violated edge plane) or of a vertex ray.
    /// Tighter than |LineTest::edge| when the ray passes beyond a vertex, along the extension
    /// of an edge. 0 when the ray hits.
    /// `ignoreEdge` (0..2, the edge opposite that vertex) names an edge shared with the surface
    /// the ray leaves from, whose side of it the ray is on by construction: a miss across that
    /// edge alone is no tie (returns 1), and otherwise its plane is dropped from the cone (a
    /// conservative, smaller distance).
    double missDistance(std::size_t tri, const glm::dvec3& d, int ignoreEdge = -1) const;
    /// Barycentric weights (v0, v1, v2) of the line's crossing of the triangle's plane.
    glm::dvec3 barycentric(std::size_t tri, const glm::dvec3& d) const;
    /// How much rounding moves the crossing of the triangle's plane along a ray from the
    /// origin, relative to the crossing's distance: the largest sum_i |v_i| |n_i| over the
    /// vertices v (relative to the origin; n the unit normal, plus a sliver term: see the
    /// definition) over the plane's distance (>= 1; t = plane distance / (d . normal), and with
    /// a normal rounded per component the plane distance is known to ~eps x that sum). Large
    /// when the plane passes near the origin and is tilted away from the axes.
    double crossingCondition(std::size_t tri) const;
    const glm::dvec3& origin() const { return origin_; }
    std::size_t size() const { return entries_.size(); }

private:
    struct Entry {
        // Unit normals of the planes through the origin and edge (v1 v2), (v2 v0), (v0 v1),
        // signed to point into the triangle's ray cone; zero when degenerate.
        glm::dvec3 edgePlane[3];
        glm::dvec3 normal;     // unit CCW geometric normal
        double planeDistance;  // normal . (v0 - origin); NaN for a degenerate triangle
    };
    const Triangles* triangles_;
    glm::dvec3 origin_;
    std::vector<Entry> entries_;
};

/// Triangles as seen by a directional light: rays from a point p towards the light,
/// p + s u with u the unit direction towards the light and s > 0. The same tests as
/// OriginView in parallel projection, with distances measured in units of `scale` (the
/// scene's size) so that margins and t stay dimensionless: LineTest::edge is the signed
/// distance from the ray to the nearest edge plane (the plane through an edge along u) over
/// scale, and LineTest::t = 1 / (1 + s / scale), so t < 1 is upstream of p (between p and the
/// light, which is at t = 0) and t - 1 ~ -s / scale near p.
class ParallelView {
public:
    ParallelView(const Triangles& triangles, const glm::dvec3& travel, double scale);
    LineTest test(std::size_t tri, const glm::dvec3& p) const;
    /// A lower bound of the distance (over scale) from the ray to the triangle's prism along
    /// u, for a ray that misses; ignoreEdge as in OriginView::missDistance.
    double missDistance(std::size_t tri, const glm::dvec3& p, int ignoreEdge = -1) const;
    /// Barycentric weights of the ray's crossing of the triangle's plane.
    glm::dvec3 barycentric(std::size_t tri, const glm::dvec3& p) const;
    /// OriginView::crossingCondition in parallel projection: 1, as the crossing's distance
    /// along u is measured from p, not from a far origin.
    double crossingCondition(std::size_t) const { return 1.0; }
    const glm::dvec3& towardLight() const { return u_; }
    double scale() const { return scale_; }
    std::size_t size() const { return entries_.size(); }

private:
    struct Entry {
        glm::dvec3 edgePlane[3];  // unit, pointing inside; zero when degenerate
        double edgeOffset[3];
        glm::dvec3 normal;  // unit CCW geometric normal
        bool degenerate;
    };
    const Triangles* triangles_;
    glm::dvec3 u_;
    double scale_;
    std::vector<Entry> entries_;
};

/// Which closed triangles a ray ignores.
enum class Culling {
    kNone,        ///< the truth: every triangle, both sides
    kEye,         ///< closed triangles only when the origin sees their front face
    kCasterBack,  ///< closed triangles only when the origin sees their back face (shadow casters)
};

struct Crossing {
    std::uint32_t triangle;
    double t;     ///< along the ray, in units of |d|
    double edge;  ///< LineTest::edge (>= 0)
};
/// Every triangle the ray from the origin along d passes through (t > 0), ascending id.
std::vector<Crossing> crossings(const OriginView& view, const Triangles& triangles,
                                const glm::dvec3& d, Culling culling);

/// The visible hit of an eye ray and how close it is to a tie.
struct EyeHit {
    std::uint32_t triangle = kNoHit;
    double distance = kInf;       ///< along the normalised ray
    glm::dvec3 barycentric{0.0};  ///< weights of v0, v1, v2
    glm::dvec3 point{0.0};        ///< from the barycentrics, in double
    /// Angular distance (sine) to the nearest edge of the hit triangle, or to a nearer triangle
    /// the ray just misses (OriginView::missDistance; also when nothing is hit).
    double edgeMargin = kMarginCap;
    /// (second-nearest hit distance - nearest) / nearest.
    double depthGap = kMarginCap;
    std::uint32_t secondTriangle = kNoHit;  ///< the second-nearest accepted hit
    double secondGrazing = 1.0;             ///< its |cos|, like `grazing`
    /// |cos| of the closed triangles whose culling decision matters: the hit one, and the
    /// culled ones the ray passes through in front of it.
    double cullMargin = kMarginCap;
    /// Distance in texels from an alpha test that decides the hit (of the hit triangle, or of
    /// a nearer alpha-tested triangle the ray passes through a hole of) to a texel boundary.
    double alphaMargin = kMarginCap;
    /// |cos| between the ray and the hit triangle's normal (1 = head-on); not a tie by itself,
    /// but depth and the hit point are less precise at grazing angles.
    double grazing = 1.0;
    bool hit() const { return triangle != kNoHit; }
};
EyeHit traceEye(const OriginView& fromEye, const Triangles& triangles, const glm::dvec3& dir);
/// traceEye for many rays at once (the same answers, faster: triangles in the outer loop).
void traceEyeBatch(const OriginView& fromEye, const Triangles& triangles,
                   std::span<const glm::dvec3> dirs, std::span<EyeHit> out);

/// Hard shadow of one visible point from one light, and how close each part is to flipping.
struct ShadowHit {
    bool facingAway = false;           ///< N.(L - P) <= 0 with N the eye-side geometric normal
    bool outsideCone = false;          ///< spot only: angle(P - L, axis) > half the full cone angle
    bool outsideRange = false;         ///< |L - P| > Light::range (range > 0, point and spot)
    bool occluded = false;             ///< some other triangle crosses the open segment (P, L)
    std::uint32_t occluder = kNoHit;   ///< the occluder nearest to P, if occluded
    double facingMargin = kMarginCap;  ///< |cos| between that normal and P -> L
    double coneMargin = kMarginCap;    ///< |angle - half angle|, radians
    double rangeMargin = kMarginCap;   ///< ||L - P| - range| / |L - P|
    /// Texels from the alpha test that decides the answer (the occluder's, or a hole the
    /// segment passes through) to a texel boundary.
    double alphaMargin = kMarginCap;
    /// How far the occlusion answer is from flipping, as an angle (sine, seen from the light).
    /// Occluded: the edge margin of the most robust occluder (one is enough); a closed solid
    /// counts by the faces it shows its back to the light, which decide whether the segment
    /// passes through it (so front-face culling is an equivalent way to the same answer).
    /// Lit: the distance to the nearest triangle whose plane the segment crosses in (0, 1) and
    /// just misses (OriginView::missDistance); the edge a missed triangle shares with the hit
    /// triangle does not count, as P lies on the hit triangle's side of it by construction.
    double edgeMargin = kMarginCap;
    /// The same along the segment, in units of its length over the crossing's rounding
    /// (OriginView::crossingCondition, >= 1: an occluder whose plane passes near the light is
    /// placed along the segment only to eps x that condition): occluded, how far the most
    /// robust occluder is from the light or from P; lit, how far behind P the nearest crossing
    /// is. So one threshold fits every occluder, edge-on ones included.
    double endMargin = kMarginCap;
    double lightDistance = 0.0;  ///< |L - P|; for a directional light, the view's scale
    bool shadowed() const { return facingAway || outsideCone || outsideRange || occluded; }
};
/// Nothing (a default ShadowHit) for a background hit.
ShadowHit traceShadow(const OriginView& fromLight, const Triangles& triangles, const Light& light,
                      const glm::dvec3& eye, const EyeHit& hit);
/// traceShadow for many hits at once.
void traceShadowBatch(const OriginView& fromLight, const Triangles& triangles, const Light& light,
                      const glm::dvec3& eye, std::span<const EyeHit> hits,
                      std::span<ShadowHit> out);
/// The same for a directional light.
ShadowHit traceShadow(const ParallelView& fromLight, const Triangles& triangles, const Light& light,
                      const glm::dvec3& eye, const EyeHit& hit);
void traceShadowBatch(const ParallelView& fromLight, const Triangles& triangles, const Light& light,
                      const glm::dvec3& eye, std::span<const EyeHit> hits,
                      std::span<ShadowHit> out);
/// The scale a directional light's view of these triangles uses: their bounding box diagonal.
double sceneScale(const Triangles& triangles);

/// Mask byte of CONTRACT.md: 128 background, 0 shadowed, 255 lit.
std::uint8_t maskValue(const EyeHit& hit, const ShadowHit& shadow);

/// A whole reference frame, row-major, row 0 at the top.
struct Frame {
    PixelCamera camera;
    std::vector<EyeHit> eye;                      ///< width * height
    std::vector<std::vector<ShadowHit>> shadows;  ///< per light, width * height
};
/// Eye rays only, or eye and shadow rays for every light; `threads` 0 = hardware threads.
Frame renderFrame(const Triangles& triangles, const Camera& camera, std::span<const Light> lights,
                  unsigned threads = 0);

/// Area lights (CONTRACT.md, --shadows soft): the fraction of `samples` (points on the light,
/// world space) that the visible point of `hit` sees. A sample counts when it lies strictly in
/// front of the surface (N . (s - P) > 0, N the hit triangle's geometric normal turned towards
/// the eye: the surface hides what is behind it) and no triangle other than the hit one crosses
/// the open segment (P, s), edges inclusive; alpha-masked triangles are holes where their mask
/// says so. Every triangle counts, both sides (the truth: no culling). Unweighted by angle:
/// with samples uniform over the light's area it estimates the visible fraction of the area.
/// 0 for a background hit or no samples.
double areaVisibility(const Triangles& triangles, const glm::dvec3& eye, const EyeHit& hit,
                      std::span<const glm::dvec3> samples);

/// Euclidean distance from p to the closed triangle (a, b, c).
double pointTriangleDistance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                             const glm::dvec3& c);

}  // namespace gnomon::reference
