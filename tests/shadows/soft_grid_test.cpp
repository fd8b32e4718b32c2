// The soft-shadow grid and its traversal (shadows/src/grid/soft_grid.h,
// shadows/src/trace/soft_traversal.h) against independent computations:
// - every point of every inserted triangle is listed where a ray through it would look: in the
//   cell that the documented mapping (cube face in the light's frame, (u / w, v / w), slices
//   uniform in 1 / w) gives, or on the near list inside the near cube;
// - any-hit answers for random segments from light samples equal a double-precision segment
//   test against every triangle, except at ties the test names;
// - the build is the same whatever order and worker indices the scheduler uses;
// - the regular-grid count of paper Table 5 equals the cells a densely sampled segment visits;
// - light samples lie on the light, one per stratum.

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "geometry/area_light.h"
#include "gnomon/frame_output.h"
#include "grid/regular_grid_count.h"
#include "grid/soft_grid.h"
#include "test_scenes.h"
#include "trace/area_sampling.h"
#include "trace/soft_traversal.h"

namespace gnomon::testing {
namespace {

using detail::AreaLight;
using detail::SoftGrid;

// Runs the subranges in a scrambled order, with scrambled worker indices, on this thread.
class ScrambledScheduler final : public TaskScheduler {
public:
    std::uint32_t workerCount() const noexcept override { return 5; }
    void parallelFor(std::size_t count, std::size_t grain, RangeTask task) override {
        if (grain == 0) grain = 1;
        std::vector<std::size_t> starts;
        for (std::size_t b = 0; b < count; b += grain)
            starts.push_back(b);
        std::shuffle(starts.begin(), starts.end(), rng_);
        for (std::size_t b : starts)
            task(b, std::min(count, b + grain), std::uint32_t(rng_() % 5));
    }

private:
    std::mt19937 rng_{7};
};

Light rectLight(const glm::vec3& at, const glm::vec3& u, const glm::vec3& v) {
    Light l = pointLight(at);
    l.shape = AreaShape::kRect;
    l.edgeU = u;
    l.edgeV = v;
    return l;
}

detail::Box sceneBox(const TestScene& s) {
    detail::Box b;
    for (const glm::vec3& p : s.positions)
        b.extend(p);
    return b;
}

struct GridCase {
    TestScene scene;
    Light light;
};

// Long, thin open strips running away from a light at the origin, along its faces' depth and
// across them diagonally (Sponza's cornices beside its gallery light), with a floor beneath.
TestScene corniceScene() {
    TestScene s;
    s.name = "cornices";
    // Eight strips around the light, each leaving it at 0.7 to 1 and running 8 away, sideways
    // and down, so that it crosses its face's cells diagonally.
    for (int k = 0; k < 8; ++k) {
        const float a = 0.785398f * float(k), c = std::cos(a), sn = std::sin(a);
        const glm::vec3 out(c, 0.0f, sn), side(-sn, 0.0f, c);
        s.add(grid(0.7f * out + 0.6f * side + glm::vec3(0, 0.5f, 0),
                   8.0f * out - 2.0f * side + glm::vec3(0, -1.5f, 0),
                   glm::vec3(0, 0.9f, 0) + 0.2f * side, 4, 1),
              false);
    }
    s.add(grid({-10.0f, -3.0f, -10.0f}, {20.0f, 0, 0}, {0, 0, 20.0f}, 4, 4), false);
    return s;
}

std::vector<GridCase> gridCases() {
    std::vector<GridCase> out;
    out.push_back(
        {generatedScene("blob"), rectLight({2.5f, 4.0f, 1.5f}, {0.9f, 0, 0.3f}, {0, 0.2f, 0.6f})});
    out.push_back(
        {generatedScene("boxes"), rectLight({2.0f, 3.5f, 1.0f}, {1.5f, 0, 0}, {0, 0, 0.4f})});
    // A light among occluders close around it: the near list and every face are used.
    Light disk = pointLight({0.0f, 0.0f, 0.0f});
    disk.shape = AreaShape::kDisk;
    disk.areaNormal = {0.2f, 1.0f, 0.1f};
    disk.radius = 0.2f;
    out.push_back({generatedScene("cube_edges"), disk});
    Light sphere = pointLight({0.2f, 3.5f, 0.1f});
    sphere.shape = AreaShape::kSphere;
    sphere.radius = 0.4f;
    out.push_back({generatedScene("room"), sphere});
    out.push_back({corniceScene(), rectLight({0, 0, 0}, {0.3f, 0, 0}, {0, 0, 0.3f})});
    return out;
}

// The documented mapping, written out again: face of a light-frame direction (largest
// component, ties to the lower axis), face coordinates, cell and slice.
bool cellOfPoint(const SoftGrid& g, const glm::vec3& world, std::uint32_t& cell) {
    const AreaLight& a = g.light();
    const glm::vec3 q = world - a.centre;
    const glm::vec3 L(glm::dot(a.u, q), glm::dot(a.v, q), glm::dot(a.w, q));
    int k = 0;
    for (int i = 1; i < 3; ++i)
        if (std::fabs(L[i]) > std::fabs(L[k])) k = i;
    const std::uint32_t f = std::uint32_t(2 * k + (L[k] < 0.0f ? 1 : 0));
    const float w = std::fabs(L[k]);
    const float x = L[(k + 1) % 3] / w, y = L[(k + 2) % 3] / w;
    const detail::SoftFace& face = g.face(f);
    if (!face.active || w > face.wHi) return false;  // beyond every receiver: not needed
    const std::uint32_t res = g.resolution();
    auto idx = [&](float c, std::uint32_t n) {
        return std::uint32_t(std::clamp(int(std::floor(c)), 0, int(n) - 1));
    };
    const float depth = (1.0f / face.wLo - 1.0f / w) / (1.0f / face.wLo - 1.0f / face.wHi);
    cell = g.cellIndex(f, idx((x + 1.0f) * 0.5f * float(res), res),
                       idx((y + 1.0f) * 0.5f * float(res), res),
                       idx(depth * float(g.slices()), g.slices()));
    return true;
}

TEST(SoftGrid, EveryPointOfAnInsertedTriangleIsListedWhereItsRaysLook) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    SerialScheduler serial;
    for (const GridCase& c : gridCases()) {
        const TriangleInput in = c.scene.input();
        SoftGrid g;
        g.build(in, detail::makeAreaLight(c.light), sceneBox(c.scene), 23, 3, serial);
        std::size_t checked = 0, missing = 0, nearChecked = 0;
        const std::set<std::uint32_t> nearSet(g.nearTriangles().begin(), g.nearTriangles().end());
        for (std::uint32_t id = 0; id < in.count; ++id) {
            const glm::vec3* v = in.positions + 3 * id;
            for (int s = 0; s < 64; ++s) {
                float a = u01(rng), b = u01(rng);
                if (a + b > 1.0f) {
                    a = 1.0f - a;
                    b = 1.0f - b;
                }
                const glm::vec3 p = v[0] + a * (v[1] - v[0]) + b * (v[2] - v[0]);
                // Closed triangles facing every point of the light are culled: not listed.
                const glm::vec3 n = glm::cross(v[1] - v[0], v[2] - v[0]);
                const float lowest = glm::dot(g.light().centre - v[0], n) - g.light().support(n);
                if ((c.scene.flags[id] & kTriangleClosed) && lowest > 1e-4f * glm::length(n))
                    continue;
                const glm::vec3 L = g.toFrame(p - g.light().centre);
                const float m = std::max(std::fabs(L.x), std::max(std::fabs(L.y), std::fabs(L.z)));
                // Keep off the near cube's boundary by a margin: there both answers are right.
                if (m < g.nearHalf() * 0.999f) {
                    ++nearChecked;
                    missing += nearSet.count(id) == 0;
                    continue;
                }
                if (m < g.nearHalf() * 1.001f) continue;
                std::uint32_t cell;
                if (!cellOfPoint(g, p, cell)) continue;
                ++checked;
                const auto list = g.cellTriangles(cell);
                missing += std::find(list.begin(), list.end(), id) == list.end();
            }
        }
        EXPECT_EQ(missing, 0u) << c.scene.name << ": " << checked << " cell and " << nearChecked
                               << " near-list points checked";
        EXPECT_GT(checked, 1000u) << c.scene.name;
    }
}

// The strips' bounding boxes span most of a face in every slice they cross, while they reach a
// diagonal band of its cells: listed narrowed (grid/soft_face_cells.h), they hold a fraction of
// their boxes' cells (the test above checks that every point is still listed where its rays
// look). The boxes are computed here from the vertices by the documented mapping.
TEST(SoftGrid, ALongThinTriangleIsListedInTheCellsItReachesNotItsBox) {
    TestScene scene;
    scene.name = "strip";
    scene.add(grid({1.2f, 0.9f, 0.45f}, {9.0f, 0, 0}, {0, 0.04f, 0.03f}, 1, 1), false);
    const TriangleInput in = scene.input();
    constexpr std::uint32_t kRes = 64, kSlices = 4;
    SerialScheduler serial;
    SoftGrid g;
    ASSERT_TRUE(g.build(in, detail::makeAreaLight(rectLight({0, 0, 0}, {0.3f, 0, 0}, {0, 0, 0.3f})),
                        sceneBox(scene), kRes, kSlices, serial));
    // Every vertex is on face +x (the largest light-frame coordinate is x), so each triangle's
    // box there is its vertices' cell box, over the slices between its nearest and farthest.
    const detail::SoftFace& face = g.face(0);
    ASSERT_TRUE(face.active);
    auto cellOf = [&](float c, std::uint32_t n) {
        return std::clamp(int(std::floor(c)), 0, int(n) - 1);
    };
    std::uint64_t boxCells = 0;
    for (std::uint32_t id = 0; id < in.count; ++id) {
        int x0 = kRes, y0 = kRes, z0 = kSlices, x1 = -1, y1 = -1, z1 = -1;
        for (int j = 0; j < 3; ++j) {
            const glm::vec3 L = g.toFrame(in.positions[3 * id + j] - g.light().centre);
            ASSERT_GT(L.x, std::max(std::fabs(L.y), std::fabs(L.z)));
            const int x = cellOf((L.y / L.x + 1.0f) * 0.5f * kRes, kRes);
            const int y = cellOf((L.z / L.x + 1.0f) * 0.5f * kRes, kRes);
            const float depth =
                (1.0f / face.wLo - 1.0f / L.x) / (1.0f / face.wLo - 1.0f / face.wHi);
            const int z = cellOf(depth * kSlices, kSlices);
            x0 = std::min(x0, x), x1 = std::max(x1, x);
            y0 = std::min(y0, y), y1 = std::max(y1, y);
            z0 = std::min(z0, z), z1 = std::max(z1, z);
        }
        boxCells += std::uint64_t(x1 - x0 + 1) * (y1 - y0 + 1) * (z1 - z0 + 1);
    }
    EXPECT_GT(boxCells, 2000u);
    EXPECT_GT(g.references(), 0u);
    EXPECT_LT(g.references() * 4, boxCells)
        << g.references() << " references, boxes of " << boxCells << " cells";
}

// Slices are uniform in 1 / w, so a face's last one spans [w, w (1 + (W / wLo - 1) / n)] in
// depth up to W, where the farthest-starting caster begins; the grid doubles its slices from the
// fewest asked until that is at most 4x, up to 16.
TEST(SoftGrid, DeepFacesGetMoreSlicesShallowOnesTheFewestAsked) {
    auto twoQuads = [](float nearDepth, float farDepth) {
        TestScene s;
        s.name = "quads";
        s.add(grid({nearDepth, -0.2f, -0.2f}, {0, 0.4f, 0}, {0, 0, 0.4f}, 1, 1), false);
        s.add(grid({farDepth, -0.2f, -0.2f}, {0, 0.4f, 0}, {0, 0, 0.4f}, 1, 1), false);
        return s;
    };
    const AreaLight light = detail::makeAreaLight(rectLight({0, 0, 0}, {0.1f, 0, 0}, {0, 0, 0.1f}));
    SerialScheduler serial;
    struct Case {
        float nearDepth, farDepth;
        std::uint32_t fewest, expected;
    };
    // Depth ratios 2 (1.25 with 4 slices), 10 (3.25 with 4), 13.5 (4.125 with 4, 2.56 with 8),
    // 40 (3.44 with 16, the most), and the fewest asked above what depth needs.
    for (const Case& c : {Case{1, 2, 4, 4}, Case{1, 10, 4, 4}, Case{1, 13.5f, 4, 8},
                          Case{1, 40, 4, 16}, Case{1, 40, 2, 16}, Case{1, 2, 32, 32}}) {
        const TestScene scene = twoQuads(c.nearDepth, c.farDepth);
        SoftGrid g;
        ASSERT_TRUE(g.build(scene.input(), light, sceneBox(scene), 16, c.fewest, serial));
        EXPECT_EQ(g.slices(), c.expected)
            << "casters at " << c.nearDepth << " and " << c.farDepth << ", fewest " << c.fewest;
        EXPECT_EQ(g.cellsPerFace(), 16u * 16u * c.expected);
    }
    // What counts is where the farthest caster begins: a floor running from depth 1 to 40 lies
    // in every slice whatever their number, so it keeps the fewest.
    TestScene floor;
    floor.name = "floor";
    floor.add(grid({1.0f, -0.2f, -0.2f}, {39.0f, 0, 0}, {0, 0, 0.4f}, 1, 1), false);
    floor.add(grid({1.0f, -0.2f, -0.2f}, {0, 0.4f, 0}, {0, 0, 0.4f}, 1, 1), false);
    SoftGrid g;
    ASSERT_TRUE(g.build(floor.input(), light, sceneBox(floor), 16, 4, serial));
    EXPECT_EQ(g.slices(), 4u);
    EXPECT_GT(g.face(0).wHi, 30.0f * g.face(0).wLo);
}

// The slices added for depth multiply the references of triangles that run along the depth; a
// grid over the budget with them is built with the fewest asked instead, if that fits.
TEST(SoftGrid, OverTheBudgetWithAddedSlicesItFallsBackToTheFewestAsked) {
    const TestScene scene = corniceScene();
    const TriangleInput in = scene.input();
    const AreaLight light = detail::makeAreaLight(rectLight({0, 0, 0}, {0.3f, 0, 0}, {0, 0, 0.3f}));
    SerialScheduler serial;
    SoftGrid deep, fewest, none;
    ASSERT_TRUE(deep.build(in, light, sceneBox(scene), 32, 2, serial));
    ASSERT_GT(deep.slices(), 2u);
    // The budget counts the cells' references (the near list is not binned).
    const std::uint64_t deepRefs = deep.references() - deep.nearTriangles().size();
    ASSERT_TRUE(fewest.build(in, light, sceneBox(scene), 32, 2, serial, deepRefs - 1));
    EXPECT_EQ(fewest.slices(), 2u);
    EXPECT_LT(fewest.references() - fewest.nearTriangles().size(), deepRefs);
    EXPECT_FALSE(none.build(in, light, sceneBox(scene), 32, 2, serial, 10));
}

// Margins of a double-precision segment test: how far the answer is from flipping.
struct SegmentTruth {
    bool blocked = false;
    bool tie = false;
};

SegmentTruth segmentTruth(const TriangleInput& in, const glm::dvec3& a, const glm::dvec3& b) {
    SegmentTruth t;
    const glm::dvec3 d = b - a;
    for (std::size_t i = 0; i < in.count; ++i) {
        const glm::dvec3 v0(in.positions[3 * i]), v1(in.positions[3 * i + 1]),
            v2(in.positions[3 * i + 2]);
        const glm::dvec3 e1 = v1 - v0, e2 = v2 - v0, pv = glm::cross(d, e2);
        const double det = glm::dot(e1, pv);
        if (det == 0.0) continue;
        const glm::dvec3 s = a - v0, qv = glm::cross(s, e1);
        const double u = glm::dot(s, pv) / det, v = glm::dot(d, qv) / det;
        const double tt = glm::dot(e2, qv) / det;
        const double inside = std::min(std::min(u, v), 1.0 - u - v);
        const double along = std::min(tt, 1.0 - tt);
        // Scale-free margins: barycentric distance to an edge, fraction of the segment.
        if (std::abs(inside) < 1e-4 && along > -1e-4) t.tie = true;
        if (inside >= 0.0 && std::abs(along) < 1e-4) t.tie = true;
        if (inside >= 0.0 && along > 0.0) t.blocked = true;
    }
    return t;
}

TEST(SoftTraversal, AnyHitMatchesADoublePrecisionSegmentTest) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    SerialScheduler serial;
    for (GridCase c : gridCases()) {
        // Two-sided everywhere: segments end at free points (possibly inside a solid), where
        // front-face culling would not apply.
        std::fill(c.scene.flags.begin(), c.scene.flags.end(), 0);
        const TriangleInput in = c.scene.input();
        const detail::Box box = sceneBox(c.scene);
        SoftGrid g;
        const AreaLight light = detail::makeAreaLight(c.light);
        g.build(in, light, box, 17, 4, serial);
        detail::SoftScratch scratch;
        std::size_t compared = 0, ties = 0, blocked = 0, wrong = 0, wrongFirst = 0;
        std::size_t namedWrong = 0;
        // Triangles tested before the walk, as the tile pass passes the previous pixel's
        // blockers: the last packet's, and one of the grid's at random (only listed triangles
        // have a setup).
        std::vector<std::uint32_t> listed(g.nearTriangles().begin(), g.nearTriangles().end());
        for (std::uint32_t cell = 0; cell < SoftGrid::kFaces * g.cellsPerFace(); ++cell)
            for (std::uint32_t id : g.cellTriangles(cell))
                listed.push_back(id);
        ASSERT_FALSE(listed.empty()) << c.scene.name;
        std::vector<std::uint32_t> testFirst;
        for (int r = 0; r < 3000; ++r) {
            const glm::vec3 x =
                box.min + glm::vec3(u01(rng), u01(rng), u01(rng)) * (box.max - box.min);
            const detail::AreaSampler sampler(light, detail::Strata{4, 1}, std::uint32_t(r),
                                              x - light.centre);
            detail::SoftPacket p;
            p.o = x - light.centre;
            p.oL = g.toFrame(p.o);
            for (std::uint32_t k = 0; k < 4; ++k) {
                const glm::vec3 s = sampler.sample(k);
                p.add(s, g.toFrame(s));
            }
            detail::SoftPacket q = p;
            testFirst.push_back(listed[rng() % listed.size()]);
            detail::traceSoftPacket(g, in, kNoTriangle, p, scratch, nullptr);
            detail::traceSoftPacket(g, in, kNoTriangle, q, scratch, nullptr, nullptr, testFirst);
            testFirst.clear();
            for (std::uint32_t k = 0; k < 4; ++k) {
                if (p.occluded[k]) testFirst.push_back(p.blocker[k]);
                const glm::dvec3 from(light.centre + p.s[k]);
                const SegmentTruth t = segmentTruth(in, from, glm::dvec3(x));
                if (t.tie) {
                    ++ties;
                    continue;
                }
                ++compared;
                blocked += t.blocked;
                wrong += t.blocked != (p.occluded[k] != 0);
                wrongFirst += t.blocked != (q.occluded[k] != 0);
                // The blocker named blocks the segment by itself.
                for (const detail::SoftPacket* a : {&p, &q}) {
                    if (!a->occluded[k]) continue;
                    TriangleInput one;
                    one.positions = in.positions + 3 * std::size_t(a->blocker[k]);
                    one.count = 1;
                    const SegmentTruth b = segmentTruth(one, from, glm::dvec3(x));
                    namedWrong += !b.blocked && !b.tie;
                }
            }
        }
        EXPECT_EQ(wrong, 0u) << c.scene.name << ": " << compared << " segments (" << blocked
                             << " blocked), " << ties << " ties";
        EXPECT_EQ(wrongFirst, 0u) << c.scene.name << ", with triangles tested first";
        EXPECT_EQ(namedWrong, 0u) << c.scene.name << ": blockers that do not block";
        EXPECT_GT(blocked, compared / 20) << c.scene.name << ": too few blocked segments";
        EXPECT_LT(ties, compared / 50) << c.scene.name;
    }
}

TEST(SoftGrid, BuildIsTheSameForAnySchedulerOrder) {
    for (const GridCase& c : gridCases()) {
        const TriangleInput in = c.scene.input();
        SerialScheduler serial;
        ScrambledScheduler scrambled;
        SoftGrid a, b;
        const AreaLight light = detail::makeAreaLight(c.light);
        a.build(in, light, sceneBox(c.scene), 31, 4, serial);
        b.build(in, light, sceneBox(c.scene), 31, 4, scrambled);
        ASSERT_EQ(a.references(), b.references()) << c.scene.name;
        for (std::uint32_t f = 0; f < SoftGrid::kFaces; ++f) {
            EXPECT_EQ(a.face(f).wLo, b.face(f).wLo);
            EXPECT_EQ(a.face(f).wHi, b.face(f).wHi);
        }
        for (std::uint32_t cell = 0; cell < SoftGrid::kFaces * a.cellsPerFace(); ++cell) {
            const auto la = a.cellTriangles(cell), lb = b.cellTriangles(cell);
            ASSERT_TRUE(std::equal(la.begin(), la.end(), lb.begin(), lb.end()))
                << c.scene.name << " cell " << cell;
            ASSERT_TRUE(std::is_sorted(la.begin(), la.end()));
        }
        EXPECT_TRUE(std::equal(a.nearTriangles().begin(), a.nearTriangles().end(),
                               b.nearTriangles().begin(), b.nearTriangles().end()));
    }
}

TEST(SoftGrid, ClosedMeshesLeaveOutWhatEveryPointOfTheLightSeesFromTheFront) {
    // A closed box below a rect light: its top faces the whole light (culled), its sides face
    // some of it from behind (kept), its bottom faces away (kept).
    TestScene s;
    s.add(transformed(box(glm::vec3(0.5f)), glm::mat4(1.0f)), true);
    const TriangleInput in = s.input();
    SerialScheduler serial;
    SoftGrid g;
    detail::Box all;
    all.extend(glm::vec3(-10.0f));
    all.extend(glm::vec3(10.0f));
    g.build(in, detail::makeAreaLight(rectLight({0, 3, 0}, {0.4f, 0, 0}, {0, 0, 0.4f})), all, 8, 2,
            serial);
    EXPECT_EQ(g.insertedTriangles(), 10u);  // 12 minus the two of the top face
    // A light wider than the box and grazing its top plane: the top is seen edge-on or from
    // behind by part of the light (kept); only the +z side faces all of it.
    SoftGrid grazing;
    grazing.build(in, detail::makeAreaLight(rectLight({0, 0.5f, 3}, {0.4f, 0, 0}, {0, 0.4f, 0})),
                  all, 8, 2, serial);
    EXPECT_EQ(grazing.insertedTriangles(), 10u);
    // The same box two-sided: all 12.
    std::fill(s.flags.begin(), s.flags.end(), 0);
    SoftGrid open;
    open.build(s.input(), detail::makeAreaLight(rectLight({0, 3, 0}, {0.4f, 0, 0}, {0, 0, 0.4f})),
               all, 8, 2, serial);
    EXPECT_EQ(open.insertedTriangles(), 12u);
}

TEST(RegularGridCount, EqualsTheCellsADenselySampledSegmentVisits) {
    detail::Box box;
    box.extend(glm::vec3(-1.0f, -0.5f, -2.0f));
    box.extend(glm::vec3(3.0f, 1.5f, 1.0f));
    detail::RegularGridCount grid;
    grid.reset(box, 1000);
    EXPECT_NEAR(double(grid.cellCount()), 1000.0, 300.0);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-3.0f, 4.0f);
    const glm::vec3 e = box.max - box.min;
    // Cells per axis as reset() chooses them, recomputed: lround(e / h), h^3 = volume / cells.
    const double h = std::cbrt(double(e.x) * e.y * e.z / 1000.0);
    const int n[3] = {int(std::lround(e.x / h)), int(std::lround(e.y / h)),
                      int(std::lround(e.z / h))};
    for (int r = 0; r < 300; ++r) {
        const glm::vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
        std::set<std::tuple<int, int, int>> cells;
        for (int i = 0; i <= 200000; ++i) {
            const glm::vec3 x = a + (float(i) / 200000.0f) * (b - a);
            if (glm::any(glm::lessThan(x, box.min)) || glm::any(glm::greaterThan(x, box.max)))
                continue;
            int c[3];
            for (int k = 0; k < 3; ++k)
                c[k] = std::clamp(int(std::floor((x[k] - box.min[k]) / e[k] * n[k])), 0, n[k] - 1);
            cells.insert({c[0], c[1], c[2]});
        }
        // Dense sampling can skip a corner the segment only grazes: it never sees more.
        const std::uint32_t counted = grid.cellsCrossed(a, b);
        EXPECT_GE(counted, cells.size());
        EXPECT_LE(counted, cells.size() + 1) << "segment " << r;
    }
}

TEST(AreaSampling, SamplesLieOnTheLightOnePerStratum) {
    Light rect = rectLight({1, 2, 3}, {2.0f, 0, 0.5f}, {0, 1.0f, 0});
    Light disk = pointLight({1, 2, 3});
    disk.shape = AreaShape::kDisk;
    disk.areaNormal = {0.3f, -1.0f, 0.2f};
    disk.radius = 0.7f;
    Light sphere = pointLight({1, 2, 3});
    sphere.shape = AreaShape::kSphere;
    sphere.radius = 0.5f;
    const glm::vec3 toPoint(3.0f, -4.0f, 1.0f);
    for (const Light& l : {rect, disk, sphere}) {
        const AreaLight a = detail::makeAreaLight(l);
        for (std::uint32_t n : {1u, 7u, 8u, 12u, 64u}) {
            const detail::Strata st = detail::lightStrata(a, n);
            ASSERT_EQ(st.nx * st.ny, n);
            const detail::AreaSampler sampler(a, st, 12345u, toPoint);
            for (std::uint32_t i = 0; i < n; ++i) {
                const glm::vec3 s = sampler.sample(i);
                EXPECT_LE(
                    std::max(std::fabs(glm::dot(a.u, s)),
                             std::max(std::fabs(glm::dot(a.v, s)), std::fabs(glm::dot(a.w, s)))),
                    a.halfExtent() * 1.0001f);
                if (l.shape == AreaShape::kDisk) {
                    EXPECT_NEAR(glm::dot(a.w, s), 0.0f, 1e-6f);
                    EXPECT_LE(glm::length(s), l.radius * 1.0001f);
                }
                if (l.shape == AreaShape::kSphere) {
                    EXPECT_NEAR(glm::length(s), l.radius, 1e-5f);
                    // On the cap the point sees: s . (toPoint - s) >= 0 (not behind the limb).
                    EXPECT_GE(glm::dot(s, toPoint - s), -1e-5f);
                }
                if (l.shape == AreaShape::kRect) {
                    // Its stratum of the (U, V) parameter square: (i mod nx, i / nx).
                    const glm::mat2 uv(glm::dot(l.edgeU, l.edgeU), glm::dot(l.edgeU, l.edgeV),
                                       glm::dot(l.edgeU, l.edgeV), glm::dot(l.edgeV, l.edgeV));
                    const glm::vec2 rhs(glm::dot(l.edgeU, s), glm::dot(l.edgeV, s));
                    const glm::vec2 ab = glm::inverse(uv) * rhs + glm::vec2(0.5f);
                    EXPECT_EQ(std::clamp(int(std::floor(ab.x * float(st.nx))), 0, int(st.nx) - 1),
                              int(i % st.nx));
                    EXPECT_EQ(std::clamp(int(std::floor(ab.y * float(st.ny))), 0, int(st.ny) - 1),
                              int(i / st.nx));
                }
            }
        }
    }
}

}  // namespace
}  // namespace gnomon::testing
