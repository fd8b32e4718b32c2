// The mesh-building primitives: closed (by checkClosure), and the volume they enclose matches
// the shape's formula for its polygonal approximation.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "arch_solid.h"
#include "closure_check.h"
#include "lathe_solid.h"
#include "lattice_solid.h"
#include "render_mesh.h"

namespace gnomon::courtyard {
namespace {

constexpr double kPi = std::numbers::pi;

// Volume of the float mesh the writer would emit, independent of Solid's own bookkeeping.
double meshVolume(const RenderMesh& m) {
    double sixV = 0.0;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]),
            c(m.positions[m.indices[t + 2]]);
        sixV += glm::dot(a, glm::cross(b, c));
    }
    return sixV / 6.0;
}

RenderMesh closedMesh(const Solid& s) {
    RenderMesh m = makeRenderMesh("test", s, {0.5f, 0.5f, 0.5f}, 0.05, 1);
    const ClosureReport r = checkClosure(m);
    EXPECT_TRUE(r.ok) << r.error;
    return m;
}

// Area of the regular n-gon inscribed in a circle of radius r.
double polygonArea(double r, int n) {
    return 0.5 * n * r * r * std::sin(2.0 * kPi / n);
}

TEST(Solids, BoxIsGriddedAndClosed) {
    const RenderMesh m = closedMesh(boxSolid({0, 0, 0}, {2.0, 1.0, 0.5}, 0.5));
    // Faces 4x2, 4x1, 2x1 quads, twice each, two triangles per quad.
    EXPECT_EQ(m.triangleCount(), 2u * 2u * (8u + 4u + 2u));
    EXPECT_NEAR(meshVolume(m), 1.0, 1e-6);
    // Flat shading shares vertices within a face: (5x3 + 5x2 + 3x2) * 2 grid points.
    EXPECT_EQ(m.positions.size(), 2u * (15u + 10u + 6u));
}

TEST(Solids, StairsVolumeIsTheSumOfTheirSteps) {
    // Three steps of 0.3 x 0.4 on a 1 m wide strip, the top one 2 m deep.
    const Solid s = rectilinearSolid({0.0, 1.0}, {0.0, 0.3, 0.6, 0.9}, {-2.0, 0.0, 0.4, 0.8}, 0.25,
                                     [](int, int iy, int iz) { return iy < 3 - iz; });
    const RenderMesh m = closedMesh(s);
    EXPECT_NEAR(meshVolume(m), 1.0 * (2.0 * 0.9 + 0.4 * 0.6 + 0.4 * 0.3), 1e-6);
}

TEST(Solids, WallWithGateIsClosed) {
    const Solid s = rectilinearSolid({-5.0, -1.0, 1.0, 5.0}, {0.0, 3.0, 4.0}, {0.0, 0.5}, 0.7,
                                     [](int ix, int iy, int) { return !(ix == 1 && iy == 0); });
    const RenderMesh m = closedMesh(s);
    EXPECT_NEAR(meshVolume(m), (10.0 * 4.0 - 2.0 * 3.0) * 0.5, 1e-5);
}

TEST(Solids, CylinderVolumeIsPrismOnRegularPolygon) {
    const RenderMesh m = closedMesh(cylinderSolid(0.5, 0.0, 2.0, 0.3, 16));
    // 2 pi 0.5 / 0.3 = 10.5 -> at least 16 segments, a multiple of 4.
    EXPECT_NEAR(meshVolume(m), polygonArea(0.5, 16) * 2.0, 1e-5);
}

TEST(Solids, LatheProfileMayRunEitherWay) {
    LatheProfile down;
    down.points = {{0.0, 2.0}, {0.5, 2.0}, {0.5, 0.0}, {0.0, 0.0}};  // top to bottom
    const RenderMesh m = closedMesh(latheSolid(down, 0.3, 16));
    EXPECT_NEAR(meshVolume(m), polygonArea(0.5, 16) * 2.0, 1e-5);
}

TEST(Solids, WideDiscKeepsTrianglesFromShrinkingTowardsTheAxis) {
    const Solid s = cylinderSolid(4.0, 0.0, 0.5, 0.4, 16);
    const RenderMesh m = closedMesh(s);
    EXPECT_NEAR(meshVolume(m), polygonArea(4.0, 64) * 0.5, 1e-3);
    const ClosureReport r = checkClosure(m);
    // Without halving the ring counts, the innermost ring would have 64 chords of 0.04 m.
    EXPECT_GT(r.minEdge, 0.15);
}

TEST(Solids, SphereIsClosedAndNearItsVolume) {
    const RenderMesh m = closedMesh(sphereSolid(1.0, 0.3, 16));
    const double v = meshVolume(m);
    EXPECT_LT(v, 4.0 / 3.0 * kPi);  // inscribed polyhedron
    EXPECT_GT(v, 0.95 * 4.0 / 3.0 * kPi);
}

TEST(Solids, RingIsClosedTorusTopology) {
    LatheProfile ring;
    ring.closedLoop = true;
    ring.points = {{2.0, 0.0}, {2.5, 0.0}, {2.5, 1.0}, {2.0, 1.0}};
    const RenderMesh m = closedMesh(latheSolid(ring, 0.4, 16));
    const int n = 40;  // 2 pi 2.5 / 0.4 = 39.3 -> 40 (inner radius 2.0 > 2.5 / 2: no halving)
    EXPECT_NEAR(meshVolume(m), (polygonArea(2.5, n) - polygonArea(2.0, n)) * 1.0, 1e-4);
}

TEST(Solids, HalfAnnulusArchVolume) {
    const RenderMesh m = closedMesh(halfAnnulusArch(1.0, 1.5, 0.0, 0.4, 0.3));
    // Half of the difference of two regular 2 * 16-gons (16 parts over the half turn:
    // pi 1.5 / 0.3 = 15.7 -> 16).
    EXPECT_NEAR(meshVolume(m), 0.5 * (polygonArea(1.5, 32) - polygonArea(1.0, 32)) * 0.4, 1e-5);
}

TEST(Solids, SpandrelArchVolume) {
    const RenderMesh m = closedMesh(spandrelArch(1.0, 3.0, 1.5, 0.0, 0.5, 0.4));
    // Rectangle less half a regular 24-gon (12 parts over the half turn, the minimum).
    EXPECT_NEAR(meshVolume(m), (3.0 * 1.5 - 0.5 * polygonArea(1.0, 24)) * 0.5, 1e-5);
}

TEST(Solids, ComponentsOverlappingInOneMeshStayClosed) {
    // A column: plinth, shaft and capital interpenetrate but share no vertex.
    Solid column = boxSolid({-0.4, -0.1, -0.4}, {0.4, 0.3, 0.4}, 0.4);
    column.append(cylinderSolid(0.25, 0.25, 3.55, 0.4, 16));
    column.append(boxSolid({-0.375, 3.5, -0.375}, {0.375, 3.75, 0.375}, 0.4));
    const RenderMesh m = makeRenderMesh("column", column, {1, 1, 1}, 0.0, 0);
    const ClosureReport r = checkClosure(m);
    EXPECT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.components, 3u);
}

}  // namespace
}  // namespace gnomon::courtyard
