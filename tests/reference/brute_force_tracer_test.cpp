// The reference tracer against hand-computed answers: it is the yardstick of every shadows
// test, so it is itself checked against values worked out on paper.

#include "brute_force_tracer.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace gnomon::reference {
namespace {

constexpr double kPi = 3.14159265358979323846;

Triangles makeTriangles(const std::vector<glm::dvec3>& vertices, std::vector<std::uint8_t> closed) {
    Triangles t;
    t.vertices = vertices;
    t.closed = std::move(closed);
    return t;
}

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

// A triangle in the plane z = -5 whose front face (CCW) looks towards +z.
const std::vector<glm::dvec3> kFacingTriangle = {{-1, -1, -5}, {1, -1, -5}, {0, 1, -5}};

TEST(PixelCamera, MatchesTheContractFormula) {
    Camera cam;
    cam.eye = {0, 0, 0};
    cam.target = {0, 0, -1};
    cam.up = {0, 1, 0};
    cam.fovYDegrees = 90.0f;
    cam.width = 2;
    cam.height = 2;
    const auto pc = makePixelCamera(cam);
    ASSERT_TRUE(pc);
    // Pixel size at distance 1 is 2 tan(45 deg) / 2 = 1; row 0 is the top.
    expectNear(pc->direction(0, 0), glm::normalize(glm::dvec3(-0.5, 0.5, -1)), 1e-15);
    expectNear(pc->direction(1, 1), glm::normalize(glm::dvec3(0.5, -0.5, -1)), 1e-15);

    // Looking along +x with +z up: right = forward x up = -y.
    cam.eye = {1, 2, 3};
    cam.target = {5, 2, 3};
    cam.up = {0, 0, 1};
    cam.width = 4;
    const auto pc2 = makePixelCamera(cam);
    ASSERT_TRUE(pc2);
    expectNear(pc2->direction(3, 0), glm::normalize(glm::dvec3(1, -1.5, 0.5)), 1e-15);

    cam.target = cam.eye;
    EXPECT_FALSE(makePixelCamera(cam));
}

TEST(TraceEye, DistanceBarycentricsAndEdgeMargin) {
    const Triangles tris = makeTriangles(kFacingTriangle, {0});
    const OriginView view(tris, {0, 0, 0});
    const EyeHit hit = traceEye(view, tris, {0, 0, -1});
    ASSERT_EQ(hit.triangle, 0u);
    EXPECT_NEAR(hit.distance, 5.0, 1e-14);
    // (0, 0) = 0.25 (-1, -1) + 0.25 (1, -1) + 0.5 (0, 1).
    expectNear(hit.barycentric, {0.25, 0.25, 0.5}, 1e-14);
    expectNear(hit.point, {0, 0, -5}, 1e-14);
    EXPECT_EQ(hit.edgeMargin, kMarginCap);  // the nearest edge is ~0.2 rad away
    EXPECT_NEAR(hit.grazing, 1.0, 1e-15);

    // 5e-4 above the bottom edge y = -1: the edge's plane through the eye has normal
    // (0, 5, -1) / sqrt(26), so the sine is 0.0025 / (sqrt(26) |d|).
    const glm::dvec3 d(0, -0.9995, -5);
    const EyeHit nearEdge = traceEye(view, tris, glm::normalize(d));
    ASSERT_EQ(nearEdge.triangle, 0u);
    EXPECT_NEAR(nearEdge.edgeMargin, 0.0025 / (std::sqrt(26.0) * glm::length(d)), 1e-12);

    // Just below that edge: a miss that the margin names as a near miss.
    const glm::dvec3 miss(0, -1.0005, -5);
    const EyeHit nearMiss = traceEye(view, tris, glm::normalize(miss));
    EXPECT_FALSE(nearMiss.hit());
    EXPECT_NEAR(nearMiss.edgeMargin, 0.0025 / (std::sqrt(26.0) * glm::length(miss)), 1e-12);

    // Beyond vertex (-1, -1, -5), outside both edges that meet there: the nearest point of the
    // triangle is the vertex, so the margin is the sine of the angle to it.
    const glm::dvec3 corner(-1.001, -1.001, -5);
    const EyeHit pastVertex = traceEye(view, tris, glm::normalize(corner));
    EXPECT_FALSE(pastVertex.hit());
    EXPECT_NEAR(
        pastVertex.edgeMargin,
        glm::length(glm::cross(glm::normalize(corner), glm::normalize(glm::dvec3(-1, -1, -5)))),
        1e-12);

    // On the extension of the bottom edge, 0.5 beyond the vertex: its edge plane passes
    // through the ray, but the triangle itself is ~0.1 rad away.
    const glm::dvec3 along(-1.5, -1.0, -5);
    const EyeHit beyond = traceEye(view, tris, glm::normalize(along));
    EXPECT_FALSE(beyond.hit());
    EXPECT_EQ(beyond.edgeMargin, kMarginCap);
    EXPECT_NEAR(
        view.missDistance(0, along),
        glm::length(glm::cross(glm::normalize(along), glm::normalize(glm::dvec3(-1, -1, -5)))),
        1e-12);
    // Below the middle of the bottom edge: only that edge plane is violated.
    EXPECT_NEAR(view.missDistance(0, miss), 0.0025 / (std::sqrt(26.0) * glm::length(miss)), 1e-12);
    EXPECT_EQ(view.missDistance(0, {0, 0, -1}), 0.0);
}

TEST(MissDistance, AVertexBehindTheOriginStillSpansTheFace) {
    // Edge A B lies in the plane y = 0 through the origin, B behind it along the ray; the
    // third vertex C is at y = 1. The ray crosses the line x = 1 at z = -0.5, 1e-12 below
    // y = 0: a miss across edge A B, between A and B ((1, 0, -0.5) = 11/12 A + 1/12 B), so its
    // angular distance is |u_y| = 1e-12 / |d|. Vertex order puts B first
    // on that edge (the edge opposite vertex 0), which used to rule the face out ("p behind
    // B") and fall back to the vertex rays, ~0.3 away.
    const glm::dvec3 c(2, 1, -1), b(1, 0, 5), a(1, 0, -1);
    const Triangles tris = makeTriangles({c, b, a}, {0});
    const OriginView view(tris, {0, 0, 0});
    const glm::dvec3 d(1, -1e-12, -0.5);
    ASSERT_LT(glm::dot(glm::normalize(d), b), 0.0);  // B is behind the origin
    EXPECT_FALSE(view.test(0, d).hits());
    const double expected = 1e-12 / std::sqrt(1.25);
    EXPECT_NEAR(view.missDistance(0, d), expected, 1e-18);
    // The other winding, for which the old test happened to pass.
    const Triangles flipped = makeTriangles({c, a, b}, {0});
    EXPECT_NEAR(OriginView(flipped, {0, 0, 0}).missDistance(0, d), expected, 1e-18);
    // And the eye ray that misses it names the near miss.
    const EyeHit miss = traceEye(view, tris, glm::normalize(d));
    EXPECT_FALSE(miss.hit());
    EXPECT_NEAR(miss.edgeMargin, expected, 1e-18);
}

TEST(TraceEye, NearMissJustBehindTheHitIsATie) {
    // A floor at z = -5 and a fin standing on it towards the eye: bottom edge on the line
    // x = 0, z = -5, top at (-1, 0, -4), i.e. the plane x + z = -5 for x in [-1, 0]. The ray
    // (delta, 0, -1) hits the floor at x = 5 delta, right of the fin's foot, and crosses the
    // fin's plane beyond the floor, at 5 / (1 - delta), just outside the fin. The fin takes
    // the pixel only if both the miss and the depth order flip: the margin is the larger of
    // the miss angle delta / sqrt(1 + delta^2) (the fin's foot edge plane through the eye is
    // x = 0) and the depth gap delta / (1 - delta) times the grazing factor (the fin's
    // |cos| = (1 - delta) / sqrt(2 (1 + delta^2))), i.e. delta / sqrt(2 (1 + delta^2)).
    const double delta = 1e-7;
    const std::vector<glm::dvec3> floor = {{-10, -10, -5}, {10, -10, -5}, {0, 10, -5}};
    std::vector<glm::dvec3> v = floor;
    v.insert(v.end(), {{0, -1, -5}, {0, 1, -5}, {-1, 0, -4}});
    const Triangles tris = makeTriangles(v, {0, 0});
    const OriginView view(tris, {0, 0, 0});
    const glm::dvec3 d = glm::normalize(glm::dvec3(delta, 0, -1));
    const EyeHit hit = traceEye(view, tris, d);
    ASSERT_EQ(hit.triangle, 0u);
    EXPECT_EQ(hit.secondTriangle, kNoHit);
    EXPECT_NEAR(hit.edgeMargin, delta / std::sqrt(1 + delta * delta), 1e-20);

    // A triangle missed by the same angle across the same plane x = 0, but at z = -10: a
    // depth gap of 1, so no tie.
    v = floor;
    v.insert(v.end(), {{0, -1, -10}, {0, 1, -10}, {-1, 0, -10}});
    const Triangles far = makeTriangles(v, {0, 0});
    const EyeHit farHit = traceEye(OriginView(far, {0, 0, 0}), far, d);
    ASSERT_EQ(farHit.triangle, 0u);
    EXPECT_EQ(farHit.edgeMargin, kMarginCap);
}

TEST(TraceEye, ClosedTrianglesAreBackFaceCulled) {
    const Triangles open = makeTriangles(kFacingTriangle, {0});
    const Triangles closed = makeTriangles(kFacingTriangle, {1});
    // From z = -10 the eye sees the back face.
    const OriginView fromBehindOpen(open, {0, 0, -10});
    const OriginView fromBehindClosed(closed, {0, 0, -10});
    const EyeHit two = traceEye(fromBehindOpen, open, {0, 0, 1});
    ASSERT_EQ(two.triangle, 0u);
    EXPECT_NEAR(two.distance, 5.0, 1e-14);
    EXPECT_FALSE(traceEye(fromBehindClosed, closed, {0, 0, 1}).hit());
    // From the front the closed triangle is visible.
    const OriginView fromFront(closed, {0, 0, 0});
    EXPECT_EQ(traceEye(fromFront, closed, {0, 0, -1}).triangle, 0u);
    // Nothing behind the eye.
    EXPECT_FALSE(traceEye(fromFront, closed, {0, 0, 1}).hit());
}

TEST(TraceEye, EqualDistancesGoToTheLowerIdAndAreTies) {
    std::vector<glm::dvec3> v = kFacingTriangle;
    v.insert(v.end(), kFacingTriangle.begin(), kFacingTriangle.end());
    const Triangles twins = makeTriangles(v, {0, 0});
    const OriginView view(twins, {0, 0, 0});
    const EyeHit hit = traceEye(view, twins, {0, 0, -1});
    EXPECT_EQ(hit.triangle, 0u);
    EXPECT_EQ(hit.depthGap, 0.0);
    EXPECT_EQ(hit.secondTriangle, 1u);

    // A farther triangle first, a nearer one second: distance decides, gap is 1 / 4.
    std::vector<glm::dvec3> w = {{-1, -1, -5}, {1, -1, -5}, {0, 1, -5},
                                 {-1, -1, -4}, {1, -1, -4}, {0, 1, -4}};
    const Triangles layered = makeTriangles(w, {0, 0});
    const OriginView view2(layered, {0, 0, 0});
    const EyeHit front = traceEye(view2, layered, {0, 0, -1});
    EXPECT_EQ(front.triangle, 1u);
    EXPECT_NEAR(front.distance, 4.0, 1e-14);
    EXPECT_EQ(front.depthGap, kMarginCap);  // 0.25, saturated
}

TEST(TraceEye, CullingOfANearlyEdgeOnClosedTriangleIsATie) {
    // A closed triangle in the plane x = s (z + 2), seen from its back at |cos| = s / sqrt(1 +
    // s^2) by the ray down -z, in front of the open facing triangle: culled, but barely.
    const double s = 1e-5;
    std::vector<glm::dvec3> v = kFacingTriangle;
    v.insert(v.end(), {{-s, -1, -3}, {0, 1, -2}, {s, -1, -1}});
    const Triangles tris = makeTriangles(v, {0, 1});
    const OriginView view(tris, {0, 0, 0});
    const EyeHit hit = traceEye(view, tris, {0, 0, -1});
    EXPECT_EQ(hit.triangle, 0u);
    EXPECT_NEAR(hit.cullMargin, s / std::sqrt(1 + s * s), 1e-15);
    // Open, the same triangle is the visible hit at distance 2.
    const Triangles open = makeTriangles(v, {0, 0});
    const OriginView view2(open, {0, 0, 0});
    const EyeHit front = traceEye(view2, open, {0, 0, -1});
    EXPECT_EQ(front.triangle, 1u);
    EXPECT_NEAR(front.distance, 2.0, 1e-12);
    EXPECT_NEAR(front.grazing, s / std::sqrt(1 + s * s), 1e-15);
}

// Ground: the square [-10, 10]^2 at y = 0, front face up; eye above it.
std::vector<glm::dvec3> groundQuad() {
    return {{-10, 0, 10}, {10, 0, 10}, {10, 0, -10}, {-10, 0, 10}, {10, 0, -10}, {-10, 0, -10}};
}

struct ShadowSetup {
    Triangles tris;
    EyeHit hit;
    glm::dvec3 eye{0, 5, 5};
};

ShadowSetup shadowSetup(const std::vector<glm::dvec3>& extra, const glm::dvec3& target) {
    ShadowSetup s;
    std::vector<glm::dvec3> v = groundQuad();
    v.insert(v.end(), extra.begin(), extra.end());
    s.tris = makeTriangles(v, std::vector<std::uint8_t>(v.size() / 3, 0));
    const OriginView fromEye(s.tris, s.eye);
    s.hit = traceEye(fromEye, s.tris, glm::normalize(target - s.eye));
    return s;
}

// P = (1, 0, 0.5) on the ground, away from the diagonal the two ground triangles share.
const glm::dvec3 kP(1, 0, 0.5);

// A shading point given directly (the eye plays no part in occlusion).
EyeHit groundHit(const glm::dvec3& p) {
    EyeHit h;
    h.triangle = 0;
    h.distance = 1.0;
    h.point = p;
    return h;
}

TEST(TraceShadow, OccluderBetweenPointAndLight) {
    // A triangle at y = 5 over P; the light straight above P.
    const std::vector<glm::dvec3> occluder = {{0, 5, -0.5}, {2, 5, -0.5}, {1, 5, 1.5}};
    ShadowSetup s = shadowSetup(occluder, kP);
    ASSERT_TRUE(s.hit.triangle == 0u || s.hit.triangle == 1u);
    expectNear(s.hit.point, kP, 1e-12);

    Light above;
    above.position = {1, 10, 0.5};
    const OriginView fromAbove(s.tris, glm::dvec3(above.position));
    const ShadowHit sh = traceShadow(fromAbove, s.tris, above, s.eye, s.hit);
    EXPECT_TRUE(sh.occluded);
    EXPECT_EQ(sh.occluder, 2u);
    EXPECT_FALSE(sh.facingAway);
    EXPECT_EQ(sh.facingMargin, kMarginCap);
    EXPECT_EQ(sh.endMargin, kMarginCap);  // occluder at t = 0.5
    EXPECT_EQ(sh.edgeMargin, kMarginCap);
    EXPECT_NEAR(sh.lightDistance, 10.0, 1e-12);
    EXPECT_EQ(maskValue(s.hit, sh), 0);

    // The same triangle beyond the light does not shadow.
    Light below;
    below.position = {1, 4, 0.5};
    const OriginView fromBelow(s.tris, glm::dvec3(below.position));
    const ShadowHit lit = traceShadow(fromBelow, s.tris, below, s.eye, s.hit);
    EXPECT_FALSE(lit.shadowed());
    EXPECT_EQ(maskValue(s.hit, lit), 255);

    // A light under the ground: the side the eye sees faces away.
    Light under;
    under.position = {1, -10, 0.5};
    const OriginView fromUnder(s.tris, glm::dvec3(under.position));
    const ShadowHit away = traceShadow(fromUnder, s.tris, under, s.eye, s.hit);
    EXPECT_TRUE(away.facingAway);
    EXPECT_FALSE(away.occluded);
    EXPECT_EQ(maskValue(s.hit, away), 0);
}

TEST(TraceShadow, OccluderCloseToThePointIsAnEndTie) {
    // A tiny horizontal triangle centred on P + 1e-4 (L - P), i.e. at t = 1 - 1e-4 from the
    // light; small enough (1e-4) that the eye ray to P passes beside it.
    const glm::dvec3 l(-9, 10, 0.5);
    const glm::dvec3 c = kP + 1e-4 * (l - kP);
    const double r = 1e-4;
    const std::vector<glm::dvec3> occluder = {c + glm::dvec3(-r, 0, -r), c + glm::dvec3(r, 0, -r),
                                              c + glm::dvec3(0, 0, r)};
    ShadowSetup s = shadowSetup(occluder, kP);
    ASSERT_TRUE(s.hit.triangle == 0u || s.hit.triangle == 1u);
    Light light;
    light.position = glm::vec3(l);
    const OriginView fromLight(s.tris, l);
    const ShadowHit sh = traceShadow(fromLight, s.tris, light, s.eye, s.hit);
    EXPECT_TRUE(sh.occluded);
    EXPECT_EQ(sh.occluder, 2u);
    // 1e-4 of the segment, over the occluder's crossing condition: a horizontal plane, whose
    // normal (0, 1, 0) rounds exactly, so sum_i |v_i - l_i| |n_i| at its vertices is the light's
    // height above it and the condition is 1 (times 1 + 2^-26, the sliver term with m_y = |N|).
    EXPECT_NEAR(fromLight.crossingCondition(2), 1.0 + 0x1p-26, 1e-12);
    EXPECT_NEAR(sh.endMargin, 1e-4 / (1.0 + 0x1p-26), 1e-9);
}

TEST(TraceShadow, WideOccluderInAnAxisPlaneIsPlacedToItsOwnHeight) {
    // The segment from the light (1, 10, 0.5) straight down to P = (1, 0, 0.5) crosses a
    // horizontal triangle 2000 wide at y = 1e-3, i.e. at t = 0.9999, 1e-4 of the segment from P.
    // The crossing t = plane distance / (d . n) is as good as the plane distance. Its normal
    // (0, 1, 0) is exact in float, so that distance is known to ~eps of the light's height
    // above it, not of the vertices' distance ~1415 (it once was, when the module's normal and
    // plane rounded by eps of the occluder's size): the condition is 1 (plus the sliver term
    // 2^-26 m_y / |N| = 2^-26, as m_y = |N| = 4e6 here) and the margin is the raw 1e-4.
    const std::vector<glm::dvec3> occluder = {
        {-1000, 1e-3, -1000}, {1000, 1e-3, -1000}, {0, 1e-3, 1000}};
    std::vector<glm::dvec3> v = groundQuad();
    v.insert(v.end(), occluder.begin(), occluder.end());
    const Triangles tris = makeTriangles(v, std::vector<std::uint8_t>(v.size() / 3, 0));
    Light light;
    light.position = {1, 10, 0.5};
    const OriginView fromLight(tris, glm::dvec3(light.position));
    const ShadowHit sh = traceShadow(fromLight, tris, light, {0, 5, 5}, groundHit(kP));
    EXPECT_TRUE(sh.occluded);
    EXPECT_EQ(sh.occluder, 2u);
    EXPECT_NEAR(fromLight.crossingCondition(2), 1.0 + 0x1p-26, 1e-12);
    EXPECT_NEAR(sh.endMargin, 1e-4 / (1.0 + 0x1p-26), 1e-12);
    EXPECT_EQ(sh.edgeMargin, kMarginCap);
}

TEST(OriginView, CrossingConditionOfATiltedPlaneNearTheOrigin) {
    // The plane x + y = 1, 1/sqrt(2) from the origin, through (1000, -999, 0), (-999, 1000, 0)
    // and (0.5, 0.5, 1000): unit normal (1, 1, 0) / sqrt(2), so the first two vertices give
    // sum_i |v_i| |n_i| = 1999 / sqrt(2), and the condition is 1999. The sliver term adds
    // 2^-26 x (|v_x| m_x + |v_y| m_y) / |N| with m_x = m_y = 1.999e6, |N| = 1.999e6 sqrt(2), i.e.
    // 2^-26 x 1999 / sqrt(2) relative to the plane distance: 1999 x 2^-26 in all.
    const std::vector<glm::dvec3> v = {{1000, -999, 0}, {-999, 1000, 0}, {0.5, 0.5, 1000}};
    const Triangles tris = makeTriangles(v, {0});
    const OriginView fromOrigin(tris, glm::dvec3(0.0));
    EXPECT_NEAR(fromOrigin.crossingCondition(0), 1999.0 * (1.0 + 0x1p-26), 1e-9);
}

TEST(TraceShadow, EdgeMarginSeenFromTheLight) {
    // An occluder edge along x = 1e-3 at y = 5; from the light at (0, 10, 0.5) the segment to
    // P = (0, 0, 0.5) passes it at x = 0: the edge's plane through the light has normal
    // (5, 1e-3, 0) / |.|, so the sine to the segment direction (0, -1, 0) is 1e-3 / |(5, 1e-3)|.
    const std::vector<glm::dvec3> occluder = {{1e-3, 5, -0.5}, {1e-3, 5, 1.5}, {2, 5, 0.5}};
    ShadowSetup s = shadowSetup(occluder, {0, 0, 0.5});
    Light light;
    light.position = {0, 10, 0.5};
    const OriginView fromLight(s.tris, glm::dvec3(light.position));
    const ShadowHit sh = traceShadow(fromLight, s.tris, light, s.eye, s.hit);
    EXPECT_FALSE(sh.occluded);
    EXPECT_NEAR(sh.edgeMargin, 1e-3 / std::hypot(5.0, 1e-3), 1e-9);
}

// The 12 outward counter-clockwise triangles of the box [lo, hi].
std::vector<glm::dvec3> boxTriangles(const glm::dvec3& lo, const glm::dvec3& hi) {
    auto c = [&](int i) {
        return glm::dvec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
    };
    const int quads[6][4] = {{1, 3, 7, 5}, {0, 4, 6, 2}, {2, 6, 7, 3},
                             {0, 1, 5, 4}, {4, 5, 7, 6}, {0, 2, 3, 1}};
    std::vector<glm::dvec3> v;
    for (const auto& q : quads)
        for (int k : {q[0], q[1], q[2], q[0], q[2], q[3]})
            v.push_back(c(k));
    return v;
}

TEST(TraceShadow, OneRobustOccluderIsEnough) {
    // Two occluders over P: one centred on the segment, one whose edge passes 1e-7 beside it.
    std::vector<glm::dvec3> v = groundQuad();
    v.insert(v.end(), {{0, 5, -0.5}, {2, 5, -0.5}, {1, 5, 1.5}});
    v.insert(v.end(), {{1 - 1e-6, 6, -0.5}, {1 - 1e-6, 6, 1.5}, {3, 6, 0.5}});
    const Triangles tris = makeTriangles(v, std::vector<std::uint8_t>(v.size() / 3, 0));
    Light light;
    light.position = {1, 10, 0.5};
    const OriginView fromLight(tris, glm::dvec3(light.position));
    const ShadowHit sh = traceShadow(fromLight, tris, light, {0, 5, 5}, groundHit(kP));
    EXPECT_TRUE(sh.occluded);
    EXPECT_EQ(sh.edgeMargin, kMarginCap);
    EXPECT_EQ(sh.endMargin, kMarginCap);
}

TEST(TraceShadow, ClosedSolidCountsByTheFaceItShowsItsBack) {
    // A closed box over P, entered through its top at t = 0.5 and left through its bottom
    // 5e-4 above P, at t = 1 - 5e-5: the answer is decided by the exit face.
    std::vector<glm::dvec3> v = groundQuad();
    const std::vector<glm::dvec3> box = boxTriangles({0.4, 5e-4, 0}, {1.5, 5, 1.3});
    v.insert(v.end(), box.begin(), box.end());
    std::vector<std::uint8_t> closed(v.size() / 3, 1);
    closed[0] = closed[1] = 0;
    const Triangles tris = makeTriangles(v, closed);
    Light light;
    light.position = {1, 10, 0.5};
    const OriginView fromLight(tris, glm::dvec3(light.position));
    const ShadowHit sh = traceShadow(fromLight, tris, light, {0, 5, 5}, groundHit(kP));
    EXPECT_TRUE(sh.occluded);
    // 5e-5 of the segment over the exit triangle's condition: horizontal, so 1 + 2^-26 (see
    // OccluderCloseToThePointIsAnEndTie).
    EXPECT_NEAR(sh.endMargin, 5e-5 / (1.0 + 0x1p-26), 1e-12);
    EXPECT_EQ(sh.edgeMargin, kMarginCap);
    // Open, the same box is occluding robustly through its top.
    const Triangles open = makeTriangles(v, std::vector<std::uint8_t>(v.size() / 3, 0));
    const OriginView fromLight2(open, glm::dvec3(light.position));
    const ShadowHit sh2 = traceShadow(fromLight2, open, light, {0, 5, 5}, groundHit(kP));
    EXPECT_TRUE(sh2.occluded);
    EXPECT_EQ(sh2.endMargin, kMarginCap);
}

TEST(TraceShadow, MissAcrossTheSharedEdgeIsNoTie) {
    // P 1e-7 from the diagonal x = -z the two ground triangles share, the second one folded
    // down so its plane crosses the segment just above P: from the light straight above, the
    // segment passes the neighbour ~1e-8 rad beside the shared edge, but P lies on its own
    // side of that edge by construction, so the neighbour is no near miss.
    const glm::dvec3 p(0.3 + 1e-7, 0, -0.3);
    std::vector<glm::dvec3> v = groundQuad();
    v[5] = {-10, -1, -10};
    const Triangles tris = makeTriangles(v, {0, 0});
    const OriginView fromEye(tris, {0, 5, 5});
    const EyeHit hit = traceEye(fromEye, tris, glm::normalize(p - glm::dvec3(0, 5, 5)));
    ASSERT_TRUE(hit.hit());
    Light light;
    light.position = glm::vec3(p + glm::dvec3(0, 10, 0));
    const OriginView fromLight(tris, glm::dvec3(light.position));
    const ShadowHit sh = traceShadow(fromLight, tris, light, {0, 5, 5}, hit);
    EXPECT_FALSE(sh.occluded);
    EXPECT_EQ(sh.edgeMargin, kMarginCap);
    const glm::dvec3 q = p - glm::dvec3(light.position);
    const LineTest lt = fromLight.test(1, q);
    EXPECT_LT(lt.t, 1.0);                           // the neighbour's plane is crossed...
    EXPECT_LT(fromLight.missDistance(1, q), 1e-7);  // ...just beside the neighbour
}

TEST(TraceShadow, SpotCone) {
    Light spot;
    spot.type = LightType::kSpot;
    spot.position = {0, 10, 0.5};
    spot.direction = {0, -2, 0};  // need not be normalised
    spot.coneAngleDegrees = 60.0f;
    {
        ShadowSetup s = shadowSetup({}, {0, 0, 0.5});
        const OriginView fromLight(s.tris, glm::dvec3(spot.position));
        const ShadowHit sh = traceShadow(fromLight, s.tris, spot, s.eye, s.hit);
        EXPECT_FALSE(sh.outsideCone);
        EXPECT_EQ(sh.coneMargin, kMarginCap);
        EXPECT_FALSE(sh.shadowed());
    }
    {
        // 30.01 degrees off the axis: outside by 0.01 degrees.
        const double x = 10.0 * std::tan(30.01 * kPi / 180.0);
        ShadowSetup s = shadowSetup({}, {x, 0, 0.5});
        const OriginView fromLight(s.tris, glm::dvec3(spot.position));
        const ShadowHit sh = traceShadow(fromLight, s.tris, spot, s.eye, s.hit);
        EXPECT_TRUE(sh.outsideCone);
        EXPECT_NEAR(sh.coneMargin, 0.01 * kPi / 180.0, 1e-9);
        EXPECT_EQ(maskValue(s.hit, sh), 0);
    }
}

TEST(TraceShadow, DirectionalLight) {
    // Sunlight straight down onto P with an occluder at y = 5 over it: shadowed; P moved
    // 3 along x is lit. In ParallelView units the occluder is s = 5 upstream of P, at
    // t = 1 / (1 + 5 / scale) with scale the bounding box diagonal sqrt(20^2 + 5^2 + 20^2).
    const std::vector<glm::dvec3> occluder = {{0, 5, -0.5}, {2, 5, -0.5}, {1, 5, 1.5}};
    std::vector<glm::dvec3> v = groundQuad();
    v.insert(v.end(), occluder.begin(), occluder.end());
    const Triangles tris = makeTriangles(v, std::vector<std::uint8_t>(v.size() / 3, 0));
    EXPECT_NEAR(sceneScale(tris), std::sqrt(825.0), 1e-12);
    Light sun;
    sun.type = LightType::kDirectional;
    sun.direction = {0, -2, 0};
    const ParallelView fromSun(tris, glm::dvec3(sun.direction), sceneScale(tris));
    EXPECT_NEAR(fromSun.test(2, kP).t, 1.0 / (1.0 + 5.0 / std::sqrt(825.0)), 1e-14);
    const glm::dvec3 eye(0, 5, 5);
    const std::vector<EyeHit> hits = {groundHit(kP), groundHit(kP + glm::dvec3(3, 0, 0)), {}};
    const ShadowHit under = traceShadow(fromSun, tris, sun, eye, hits[0]);
    EXPECT_TRUE(under.occluded);
    EXPECT_EQ(under.occluder, 2u);
    EXPECT_EQ(under.endMargin, kMarginCap);
    EXPECT_NEAR(under.lightDistance, std::sqrt(825.0), 1e-12);
    const ShadowHit beside = traceShadow(fromSun, tris, sun, eye, hits[1]);
    EXPECT_FALSE(beside.shadowed());
    // The batch gives the single answers, and nothing for a background hit.
    std::vector<ShadowHit> batch(hits.size());
    traceShadowBatch(fromSun, tris, sun, eye, hits, batch);
    EXPECT_TRUE(batch[0].occluded);
    EXPECT_EQ(batch[0].occluder, 2u);
    EXPECT_FALSE(batch[1].shadowed());
    EXPECT_EQ(batch[1].edgeMargin, beside.edgeMargin);
    EXPECT_FALSE(batch[2].shadowed());
    EXPECT_EQ(maskValue(hits[2], batch[2]), 128);
}

TEST(Crossings, CullingModes) {
    // Two parallel triangles at z = -5 and z = -7, both facing +z; the first closed.
    const std::vector<glm::dvec3> v = {{-1, -1, -5}, {1, -1, -5}, {0, 1, -5},
                                       {-1, -1, -7}, {1, -1, -7}, {0, 1, -7}};
    const Triangles tris = makeTriangles(v, {1, 0});
    const OriginView view(tris, {0, 0, 0});
    const auto all = crossings(view, tris, {0, 0, -2}, Culling::kNone);
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all[0].triangle, 0u);
    EXPECT_NEAR(all[0].t, 2.5, 1e-14);  // units of |d| = 2
    EXPECT_NEAR(all[1].t, 3.5, 1e-14);
    EXPECT_EQ(crossings(view, tris, {0, 0, -1}, Culling::kEye).size(), 2u);
    const auto casters = crossings(view, tris, {0, 0, -1}, Culling::kCasterBack);
    ASSERT_EQ(casters.size(), 1u);  // the closed one shows its front: culled
    EXPECT_EQ(casters[0].triangle, 1u);
}

TEST(PointTriangleDistance, AllVoronoiRegions) {
    const glm::dvec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    EXPECT_NEAR(pointTriangleDistance({0.25, 0.25, 2}, a, b, c), 2.0, 1e-15);
    EXPECT_NEAR(pointTriangleDistance({-1, -1, 0}, a, b, c), std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(pointTriangleDistance({2, 0, 1}, a, b, c), std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(pointTriangleDistance({0, 3, 0}, a, b, c), 2.0, 1e-15);
    EXPECT_NEAR(pointTriangleDistance({0.5, -1, 0}, a, b, c), 1.0, 1e-15);
    EXPECT_NEAR(pointTriangleDistance({-2, 0.5, 0}, a, b, c), 2.0, 1e-15);
    EXPECT_NEAR(pointTriangleDistance({1, 1, 0}, a, b, c), std::sqrt(0.5), 1e-15);
}

TEST(RenderFrame, PixelsMatchSingleRays) {
    std::vector<glm::dvec3> v = groundQuad();
    std::vector<glm::vec3> f(v.begin(), v.end());
    const std::vector<std::uint8_t> flags(2, 0);
    TriangleInput input;
    input.positions = f.data();
    input.flags = flags.data();
    input.count = 2;
    const Triangles tris = toDouble(input);
    Camera cam;
    cam.eye = {0, 5, 5};
    cam.target = {0, 0, 0};
    cam.width = 9;
    cam.height = 7;
    Light light;
    light.position = {0, 3, 0};
    const Frame frame = renderFrame(tris, cam, std::span<const Light>(&light, 1), 2);
    ASSERT_EQ(frame.eye.size(), 63u);
    ASSERT_EQ(frame.shadows.size(), 1u);
    // The batched frame gives the answers of single rays.
    const OriginView fromEye(tris, glm::dvec3(cam.eye));
    const OriginView fromLight(tris, glm::dvec3(light.position));
    for (std::uint32_t y = 0; y < 7; ++y)
        for (std::uint32_t x = 0; x < 9; ++x) {
            const EyeHit h = traceEye(fromEye, tris, frame.camera.direction(x, y));
            const EyeHit& b = frame.eye[y * 9 + x];
            EXPECT_EQ(b.triangle, h.triangle);
            EXPECT_EQ(b.distance, h.distance);
            EXPECT_EQ(b.edgeMargin, h.edgeMargin);
            EXPECT_EQ(b.depthGap, h.depthGap);
            const ShadowHit s = traceShadow(fromLight, tris, light, glm::dvec3(cam.eye), h);
            const ShadowHit& bs = frame.shadows[0][y * 9 + x];
            EXPECT_EQ(maskValue(b, bs), maskValue(h, s));
            EXPECT_EQ(bs.edgeMargin, s.edgeMargin);
            EXPECT_EQ(bs.facingMargin, s.facingMargin);
        }
    // The centre pixel looks at the origin: hit at distance sqrt(50), lit.
    const EyeHit& centre = frame.eye[3 * 9 + 4];
    ASSERT_TRUE(centre.hit());
    EXPECT_NEAR(centre.distance, std::sqrt(50.0), 1e-12);
    EXPECT_EQ(maskValue(centre, frame.shadows[0][3 * 9 + 4]), 255);
}

}  // namespace
}  // namespace gnomon::reference
