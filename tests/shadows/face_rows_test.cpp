// The light grid's narrowed rows (grid/face_rows.h) on a case computed by hand: a right
// triangle in the plane z = 1 in front of a point light at the origin lies on the cube's +z face
// (face 4), where face coordinates are (x, y) exactly. A cell [x0, x1] x [y0, y1] meets the
// triangle {x >= -a, y >= -a, x + y <= 0} (in its first orientation) iff
// max(x0, -a) + max(y0, -a) <= 0 and x1 >= -a and y1 >= -a. Cells that only touch the long edge
// at a corner count as met: a ray through the corner may be located in them, and the rows' margin
// (~1e-3 cells) takes them. Every other cell is at least 0.375 cells away, so the lists must be
// exactly the cells met: the bounding rectangle's other half is not listed, and no cell the
// triangle reaches is missed. The four mirror images put the long edge on each side; at
// resolution 8 the setup stores the rows (8 rows high), at 32 and 200 they are taller than
// FaceRows::kInlineRows and the kernel computes them as the bin sort asks. Every kernel width
// this CPU runs must list the same cells. The invariant tests (light_grid_test.cpp) check the
// rows against the brute-force reference on the generated scenes.

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/vec3.hpp>

#include "geometry/box.h"
#include "grid/directional_grid.h"
#include "grid/grid_kernels.h"
#include "grid/light_grid.h"
#include "simd/kernel_isa.h"

namespace gnomon::testing {
namespace {

constexpr double kA = 0.90625;  // 29/32: exact in float, on no cell boundary at 8, 32 or 200
constexpr std::uint32_t kPlusZ = 4;

// Whether the cell (i, j) of a face of `res` cells meets the triangle mirrored by (sx, sy). In
// face units times res / 2, so that every value is an exact double: x0 = 2i - res, x1 = x0 + 2.
bool meets(std::uint32_t i, std::uint32_t j, std::uint32_t res, int sx, int sy) {
    // Mirror the cell instead of the triangle (x -> -x maps [x0, x1] to [-x1, -x0]).
    const double r = res, a = kA * r;
    double x0 = 2.0 * i - r, x1 = x0 + 2.0, y0 = 2.0 * j - r, y1 = y0 + 2.0;
    if (sx < 0) {
        const double t = x0;
        x0 = -x1, x1 = -t;
    }
    if (sy < 0) {
        const double t = y0;
        y0 = -y1, y1 = -t;
    }
    return x1 >= -a && y1 >= -a && std::max(x0, -a) + std::max(y0, -a) <= 0.0;
}

// The vertices (u, v) of the triangle mirrored by (sx, sy).
struct Mirrored {
    float u[3], v[3];
};
Mirrored mirrored(int sx, int sy) {
    const float a = float(kA);
    return {{-a * sx, a * sx, -a * sx}, {-a * sy, -a * sy, a * sy}};
}

// Calls check(sx, sy, res, kernels, where) for the four mirror images, three resolutions and
// every kernel width this CPU runs.
template <class Check>
void forEachCase(const std::string& grid, Check&& check) {
    const detail::KernelIsa widest = detail::detectKernelIsa();
    for (int sx : {1, -1})
        for (int sy : {1, -1})
            for (std::uint32_t res : {8u, 32u, 200u})
                for (detail::KernelIsa isa :
                     {detail::KernelIsa::kScalar, detail::KernelIsa::kSse2,
                      detail::KernelIsa::kAvx2, detail::KernelIsa::kAvx512}) {
                    if (isa > widest) continue;
                    const std::string where =
                        grid + ", mirror (" + std::to_string(sx) + ", " + std::to_string(sy) +
                        ") resolution " + std::to_string(res) + " " + detail::kernelIsaName(isa);
                    check(sx, sy, res, detail::gridKernelsFor(isa), where);
                }
}

// The grid lists the triangle in exactly the cells it meets (listed(i, j) for column i, row
// j), and nowhere else (its references).
template <class Listed>
void expectExactlyTheCellsMet(const std::string& where, std::uint32_t res, int sx, int sy,
                              std::uint64_t references, Listed&& listed) {
    std::uint64_t expected = 0, wrong = 0;
    for (std::uint32_t j = 0; j < res; ++j)
        for (std::uint32_t i = 0; i < res; ++i) {
            const bool want = meets(i, j, res, sx, sy);
            expected += want;
            if (want != listed(i, j) && ++wrong <= 5)
                ADD_FAILURE() << where << ": cell (" << i << ", " << j << ") "
                              << (want ? "not listed" : "listed");
        }
    EXPECT_EQ(references, expected) << where;
    EXPECT_EQ(wrong, 0u) << where;
}

TEST(FaceRows, ListExactlyTheCellsTheTriangleMeets) {
    forEachCase("point light", [](int sx, int sy, std::uint32_t res,
                                  const detail::GridKernels& kernels, const std::string& where) {
        // On the plane z = 1 face coordinates are (x, y).
        const Mirrored m = mirrored(sx, sy);
        const glm::vec3 positions[3] = {
            {m.u[0], m.v[0], 1.0f}, {m.u[1], m.v[1], 1.0f}, {m.u[2], m.v[2], 1.0f}};
        TriangleInput input;
        input.positions = positions;
        input.count = 1;  // no flags: open, both sides inserted
        Light light;
        light.type = LightType::kPoint;
        light.position = glm::vec3(0.0f);
        SerialScheduler serial;
        detail::LightGrid grid;
        ASSERT_TRUE(
            grid.build(input, light, res, serial, detail::BinSort::kMaxReferences, &kernels));
        // Only face +z holds it: the triangle lies within |x|, |y| < z.
        expectExactlyTheCellsMet(where, res, sx, sy, grid.references(),
                                 [&](std::uint32_t i, std::uint32_t j) {
                                     return grid.cellTriangles(kPlusZ, j * res + i).size() == 1;
                                 });
    });
}

// The same triangles on a directional light's grid (grid/directional_grid.cpp), whose rows of
// rectangles of 64 cells or more are narrowed to the triangle by the kernel. The light points
// down -y, so the grid's axes are u = -z and v = x (its helper axis is x), and receivers over
// u, v in [-1, 1] at y = 0 give cell coordinates (u + 1) res / 2, (v + 1) res / 2: the face's.
TEST(FaceRows, DirectionalGridListsExactlyTheCellsTheTriangleMeets) {
    forEachCase("sun", [](int sx, int sy, std::uint32_t res, const detail::GridKernels& kernels,
                          const std::string& where) {
        // At y = 1, above the receivers: u = -z, v = x.
        const Mirrored m = mirrored(sx, sy);
        const glm::vec3 positions[3] = {
            {m.v[0], 1.0f, -m.u[0]}, {m.v[1], 1.0f, -m.u[1]}, {m.v[2], 1.0f, -m.u[2]}};
        TriangleInput input;
        input.positions = positions;
        input.count = 1;
        Light light;
        light.type = LightType::kDirectional;
        light.direction = glm::vec3(0.0f, -1.0f, 0.0f);
        detail::Box receivers;
        receivers.extend(glm::vec3(-1.0f, 0.0f, -1.0f));
        receivers.extend(glm::vec3(1.0f, 0.0f, 1.0f));
        SerialScheduler serial;
        detail::DirectionalGrid grid;
        ASSERT_TRUE(grid.build(input, light, receivers, res, serial,
                               detail::BinSort::kMaxReferences, &kernels));
        ASSERT_EQ(grid.resolution(), res);
        ASSERT_FLOAT_EQ(grid.axisU().z, -1.0f);
        ASSERT_FLOAT_EQ(grid.axisV().x, 1.0f);
        expectExactlyTheCellsMet(where, res, sx, sy, grid.references(),
                                 [&](std::uint32_t i, std::uint32_t j) {
                                     return grid.cellTriangles(j * res + i).size() == 1;
                                 });
    });
}

}  // namespace
}  // namespace gnomon::testing
