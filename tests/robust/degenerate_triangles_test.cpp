// Triangles the module cannot trace (a NaN or infinite coordinate, zero area, an area that
// underflows or overflows float) are skipped and counted in FrameStats::skippedTriangles, and
// change nothing else: the frame with them interleaved matches the brute-force reference and
// is bitwise the frame without them (ids mapped back). Empty and null inputs get a clear
// status, never a crash.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "reference_compare.h"
#include "test_scenes.h"

namespace gnomon::testing {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

struct BadTriangle {
    const char* kind;
    glm::vec3 v[3];
    /// Finite in double with a real area: the reference would trace it, so the reference's
    /// copy gets NaN instead (the module's float setup overflows or underflows to zero area).
    bool finiteInDouble = false;
};

// One of each kind, all placed where the boxes scene's views look.
std::vector<BadTriangle> badTriangles() {
    const glm::vec3 o(0.25f, 0.5f, 0.125f);
    return {
        {"NaN coordinate", {o, o + glm::vec3(1, 0, 0), glm::vec3(kNaN, 0.5f, 0.5f)}},
        {"+inf coordinate", {o, glm::vec3(0.5f, kInf, 0.0f), o + glm::vec3(0, 0, 1)}},
        {"-inf coordinate", {glm::vec3(-kInf, 0, 0), o, o + glm::vec3(0, 1, 0)}},
        {"all NaN", {glm::vec3(kNaN), glm::vec3(kNaN), glm::vec3(kNaN)}},
        {"three equal vertices", {o, o, o}},
        {"two equal vertices", {o, o + glm::vec3(1, 0, 0), o}},
        // b - a and c - a are exact, and exactly parallel.
        {"collinear", {o, o + glm::vec3(1, 1, 1), o + glm::vec3(2, 2, 2)}},
        // Edges of 1e-24: their cross product (1e-48) underflows to zero in float.
        {"area underflows", {glm::vec3(0), glm::vec3(1e-24f, 0, 0), glm::vec3(0, 1e-24f, 0)}, true},
        // Edges of 1e20: their cross product (1e40) overflows to infinity in float.
        {"area overflows",
         {glm::vec3(1e20f, 0, 0), glm::vec3(0, 1e20f, 0), glm::vec3(0, 0, 1e20f)},
         true},
    };
}

/// `clean` with a bad triangle inserted after every `every`-th good one (cycling through the
/// kinds); `goodId[i]` is the id in `clean` of triangle i of the result, or -1 for a bad one.
struct Dirty {
    TestScene module;     // what the module renders
    TestScene reference;  // the same with finite-in-double bad triangles made NaN
    std::vector<long> goodId;
    std::size_t bad = 0;
};

Dirty interleave(const TestScene& clean, std::size_t every) {
    const std::vector<BadTriangle> kinds = badTriangles();
    Dirty d;
    d.module.name = d.reference.name = clean.name + " with bad triangles";
    d.module.views = d.reference.views = clean.views;
    d.module.lights = d.reference.lights = clean.lights;
    auto push = [](TestScene& s, const glm::vec3* v, std::uint8_t flag) {
        s.positions.insert(s.positions.end(), v, v + 3);
        s.flags.push_back(flag);
    };
    for (std::size_t t = 0; t < clean.triangleCount(); ++t) {
        if (t % every == 0) {
            const BadTriangle& b = kinds[d.bad % kinds.size()];
            // Closed or not must not matter: alternate.
            const std::uint8_t flag = (d.bad / kinds.size()) % 2 ? kTriangleClosed : 0;
            push(d.module, b.v, flag);
            const glm::vec3 nan[3] = {glm::vec3(kNaN), glm::vec3(kNaN), glm::vec3(kNaN)};
            push(d.reference, b.finiteInDouble ? nan : b.v, flag);
            d.goodId.push_back(-1);
            ++d.bad;
        }
        push(d.module, &clean.positions[3 * t], clean.flags[t]);
        push(d.reference, &clean.positions[3 * t], clean.flags[t]);
        d.goodId.push_back(long(t));
    }
    return d;
}

TEST(DegenerateTriangles, SkippedCountedAndInvisibleAgainstTheReference) {
    const TestScene clean = generatedScene("boxes");
    const Dirty d = interleave(clean, 3);
    ASSERT_GT(d.bad, 2 * badTriangles().size());
    for (std::size_t v = 0; v < clean.views.size(); ++v) {
        Camera cam = clean.views[v];
        cam.width = 160;
        cam.height = 120;
        const std::string label = d.module.name + " view " + std::to_string(v);
        // The reference's copy differs only where it would otherwise trace a triangle the
        // module cannot represent; the module renders the real thing.
        SerialScheduler serial;
        const ModuleFrame m = renderWithModule(d.module.input(), cam, d.module.lights, {}, serial);
        ASSERT_TRUE(m.result.ok()) << m.result.message;
        EXPECT_EQ(m.stats.skippedTriangles, d.bad) << label;
        for (std::size_t i = 0; i < m.ids.size(); ++i) {
            if (m.ids[i] == kNoTriangle) continue;
            ASSERT_GE(d.goodId[m.ids[i]], 0)
                << label << ": pixel " << i << " shows bad triangle " << m.ids[i];
        }
        std::vector<std::uint32_t> all(std::size_t(cam.width) * cam.height);
        std::iota(all.begin(), all.end(), 0u);
        expectPixelsMatchReference(label, d.reference.input(), cam, d.reference.lights, m, all);

        // Bitwise the clean frame: the bad triangles took no part in anything.
        const ModuleFrame c = renderWithModule(clean.input(), cam, clean.lights, {}, serial);
        ASSERT_TRUE(c.result.ok()) << c.result.message;
        EXPECT_EQ(c.stats.skippedTriangles, 0u);
        std::size_t idMismatches = 0;
        for (std::size_t i = 0; i < m.ids.size(); ++i) {
            const long want = c.ids[i] == kNoTriangle ? -1 : long(c.ids[i]);
            const long got = m.ids[i] == kNoTriangle ? -1 : d.goodId[m.ids[i]];
            idMismatches += want != got;
        }
        EXPECT_EQ(idMismatches, 0u) << label;
        EXPECT_EQ(std::memcmp(m.depth.data(), c.depth.data(), m.depth.size() * sizeof(float)), 0)
            << label << ": depth differs from the clean frame";
        EXPECT_EQ(m.masks, c.masks) << label << ": masks differ from the clean frame";
        EXPECT_EQ(m.color, c.color) << label << ": colour differs from the clean frame";
    }
}

TEST(DegenerateTriangles, OnlyBadTrianglesGiveBackgroundEverywhere) {
    TestScene s;
    s.name = "only bad";
    const std::vector<BadTriangle> kinds = badTriangles();
    for (int i = 0; i < 1000; ++i) {
        const BadTriangle& b = kinds[i % kinds.size()];
        s.positions.insert(s.positions.end(), b.v, b.v + 3);
        s.flags.push_back(i % 2 ? kTriangleClosed : 0);
    }
    const std::vector<Light> lights = {pointLight({0, 3, 0}),
                                       spotLight({0, 3, 0}, {0, -1, 0}, 90.0f)};
    Camera cam = view({1, 2, 3}, {0, 0, 0}, 60.0f);
    cam.width = 64;
    cam.height = 48;
    SerialScheduler serial;
    const ModuleFrame m = renderWithModule(s.input(), cam, lights, {}, serial);
    ASSERT_TRUE(m.result.ok()) << m.result.message;
    EXPECT_EQ(m.stats.skippedTriangles, 1000u);
    EXPECT_EQ(m.stats.eyeTriangleRefs, 0u);
    EXPECT_EQ(m.stats.lightTriangleRefs, 0u);
    EXPECT_EQ(m.stats.shadowQueries, 0u);
    for (std::size_t i = 0; i < m.ids.size(); ++i) {
        ASSERT_EQ(m.ids[i], kNoTriangle) << i;
        ASSERT_TRUE(std::isinf(m.depth[i]) && m.depth[i] > 0.0f) << i;
    }
    for (std::uint8_t v : m.masks)
        ASSERT_EQ(v, 128);
    for (std::size_t i = 4; i < m.color.size(); ++i)
        ASSERT_EQ(m.color[i], m.color[i % 4]) << "background colour is constant";
    EXPECT_EQ(m.color[3], 255);
}

TEST(DegenerateTriangles, EmptyInputIsBackgroundAndNullPositionsAreRejected) {
    const std::vector<Light> lights = {pointLight({0, 3, 0})};
    Camera cam = view({1, 2, 3}, {0, 0, 0}, 60.0f);
    cam.width = 33;
    cam.height = 17;
    SerialScheduler serial;
    TriangleInput empty;  // count 0, positions null: a valid empty scene
    const ModuleFrame m = renderWithModule(empty, cam, lights, {}, serial);
    ASSERT_TRUE(m.result.ok()) << m.result.message;
    EXPECT_EQ(m.stats.skippedTriangles, 0u);
    for (std::size_t i = 0; i < m.ids.size(); ++i) {
        EXPECT_EQ(m.ids[i], kNoTriangle);
        EXPECT_EQ(m.masks[i], 128);
    }
    // No lights either.
    EXPECT_TRUE(renderWithModule(empty, cam, {}, {}, serial).result.ok());

    TriangleInput broken;
    broken.count = 5;  // but no positions
    const ModuleFrame b = renderWithModule(broken, cam, lights, {}, serial);
    EXPECT_EQ(b.result.status, Status::kInvalidArgument);
    EXPECT_NE(b.result.message.find("positions"), std::string::npos) << b.result.message;
}

TEST(DegenerateTriangles, NonFiniteNormalsAndColoursDoNotReachTheMasksOrTheToneRange) {
    // Positions are fine; the attributes are not (TriangleInput asks for colours in [0, 1]).
    // Shading falls back to the geometric normal, so NaN normals shade like no normals.
    const TestScene s = generatedScene("blob");
    Camera cam = s.views[0];
    cam.width = 96;
    cam.height = 64;
    const std::size_t corners = s.positions.size();
    const std::vector<glm::vec3> nanNormals(corners, glm::vec3(kNaN, 0.0f, 1.0f));
    std::vector<glm::vec3> colours(corners, glm::vec3(0.8f));
    for (std::size_t i = 0; i < corners; i += 7)
        colours[i] = glm::vec3(kNaN, kInf, -kInf);
    SerialScheduler serial;
    TriangleInput plain = s.input();
    TriangleInput withNaN = plain;
    withNaN.normals = nanNormals.data();
    const ModuleFrame a = renderWithModule(plain, cam, s.lights, {}, serial);
    const ModuleFrame b = renderWithModule(withNaN, cam, s.lights, {}, serial);
    ASSERT_TRUE(a.result.ok() && b.result.ok()) << a.result.message << b.result.message;
    EXPECT_EQ(b.stats.skippedTriangles, 0u);
    EXPECT_EQ(a.color, b.color) << "NaN normals must shade like geometric normals";
    EXPECT_EQ(a.masks, b.masks);

    TriangleInput badColours = plain;
    badColours.colors = colours.data();
    const ModuleFrame c = renderWithModule(badColours, cam, s.lights, {}, serial);
    ASSERT_TRUE(c.result.ok()) << c.result.message;
    EXPECT_EQ(a.masks, c.masks);
    EXPECT_EQ(a.ids, c.ids);
    for (std::size_t i = 3; i < c.color.size(); i += 4)
        ASSERT_EQ(c.color[i], 255);
}

}  // namespace
}  // namespace gnomon::testing
