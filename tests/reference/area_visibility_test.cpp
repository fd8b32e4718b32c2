// The reference's area-light visibility (areaVisibility) against fractions worked out on
// paper: a ground point under a half-plane occluder, a sample behind the surface, a hole in an
// alpha mask.

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "brute_force_tracer.h"

namespace gnomon::reference {
namespace {

// Ground: two triangles over [-10, 10]^2 at y = 0, facing +y. Occluder: the square x in
// [-10, 0], z in [-10, 10] at y = 1 (facing -y, either side blocks).
Triangles groundAndOccluder() {
    Triangles t;
    t.vertices = {{-10, 0, -10}, {-10, 0, 10},  {10, 0, 10},   {-10, 0, -10},
                  {10, 0, 10},   {10, 0, -10},  {-10, 1, -10}, {0, 1, -10},
                  {0, 1, 10},    {-10, 1, -10}, {0, 1, 10},    {-10, 1, 10}};
    t.closed.assign(4, 0);
    return t;
}

// The ground point at the origin, as traceEye reports it from an eye above.
EyeHit groundHitAtOrigin(const Triangles& t, const glm::dvec3& eye) {
    const OriginView fromEye(t, eye);
    EyeHit h = traceEye(fromEye, t, glm::dvec3(0.0) - eye);
    EXPECT_TRUE(h.hit());
    EXPECT_LT(h.triangle, 2u);
    return h;
}

TEST(AreaVisibility, HalfPlaneOccluderBlocksTheSamplesWhoseSegmentCrossesIt) {
    const Triangles t = groundAndOccluder();
    const glm::dvec3 eye(3, 5, 0);  // sees the origin past the occluder's edge at x = 0
    const EyeHit h = groundHitAtOrigin(t, eye);
    // A segment from the origin to (lx, 2, lz) crosses y = 1 at x = lx / 2: blocked iff
    // lx < 0 (the occluder's edge, x = 0, inclusive, is not reached by these samples).
    const std::vector<glm::dvec3> samples = {
        {-0.75, 2, 0.3}, {-0.25, 2, -0.1}, {0.25, 2, 0.2}, {0.75, 2, 0.0}, {1.5, 2, 1.0}};
    EXPECT_DOUBLE_EQ(areaVisibility(t, eye, h, samples), 3.0 / 5.0);
    // A sample below the ground is behind the surface: hidden whatever the occluders.
    const std::vector<glm::dvec3> behind = {{0.5, 2, 0}, {0.5, -1, 0}};
    EXPECT_DOUBLE_EQ(areaVisibility(t, eye, h, behind), 1.0 / 2.0);
    // No samples, or no hit: nothing visible.
    EXPECT_EQ(areaVisibility(t, eye, h, {}), 0.0);
    EXPECT_EQ(areaVisibility(t, eye, EyeHit{}, samples), 0.0);
}

TEST(AreaVisibility, AlphaHolesLetTheLightThrough) {
    Triangles t = groundAndOccluder();
    // A 2 x 1 mask over the occluder with u = (x + 10) / 10: texel 0 (x < -5) is a hole,
    // texel 1 (x >= -5) solid.
    std::uint8_t texels[2] = {0, 255};
    AlphaMask mask;
    mask.alpha = texels;
    mask.width = 2;
    mask.height = 1;
    mask.cutoff = 0.5f;
    t.alpha = {nullptr, nullptr, &mask, &mask};
    for (const glm::dvec3& v : t.vertices)
        t.uvs.push_back(glm::dvec2((v.x + 10.0) / 10.0, 0.5));
    const glm::dvec3 eye(3, 5, 0);
    const EyeHit h = groundHitAtOrigin(t, eye);
    // Crossings at x = lx / 2: -6 (a hole), -2 (solid), 0.5 (beyond the occluder).
    const std::vector<glm::dvec3> samples = {{-12, 2, 0}, {-4, 2, 0}, {1, 2, 0}};
    EXPECT_DOUBLE_EQ(areaVisibility(t, eye, h, samples), 2.0 / 3.0);
    texels[0] = 255;  // no hole: both crossings block
    EXPECT_DOUBLE_EQ(areaVisibility(t, eye, h, samples), 1.0 / 3.0);
}

}  // namespace
}  // namespace gnomon::reference
