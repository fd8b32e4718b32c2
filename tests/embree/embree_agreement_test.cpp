// Issue 4, "Measured exactness": Gnomon's hard-shadow masks and eye visibility against Embree 3
// on real and generated scenes, every light type, two cameras each, at 480 x 300. Embree casts
// the same query from Gnomon's visible point (embree_frame.h), so a mask disagreement is a
// shadow-ray disagreement. Each disagreement is then put to the double-precision brute force of
// tests/reference under tests/shadows/tie_policy.h: a tie there (an occluder edge or the
// segment's end within float uncertainty) may go either way; a decided answer says who is wrong.
// Asserted: per scene and light type (all views), below 0.01% of the pixels that are surface
// in both differ; per view, none differs away from the one-pixel band around the reference's
// shadow edges unless the brute force names it a tie, Gnomon contradicts no decided
// brute-force answer, and visible triangles differ only at depth ties. The table printed at the end
// (and the test properties) gives the figures issue 4's closing note quotes.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "agreement_scenes.h"
#include "brute_force_tracer.h"
#include "embree_frame.h"
#include "embree_scene.h"
#include "frame_compare.h"
#include "gnomon/engine/job_system.h"
#include "gnomon/mesh_closure.h"
#include "mask_agreement.h"
#include "tie_policy.h"

namespace gnomon::testing {
namespace {

using reference::EmbreeScene;
using reference::MaskAgreement;

constexpr std::uint32_t kWidth = 480, kHeight = 300;
/// Issue 4: mask disagreement on pixels lit or shadowed in both below 0.01%.
constexpr double kMaxDisagreement = 1e-4;
/// Two visible triangles are a tie when their depths agree to this (relative): a shared edge
/// or coplanar triangles, where either is the visible one.
constexpr double kEyeDepthTie = 1e-5;
/// In-band disagreements described per scene, view and light besides every one away from the
/// band and every one where Gnomon is wrong.
constexpr std::size_t kDescribeInBand = 2;

const char* lightTypeName(LightType t) {
    switch (t) {
        case LightType::kPoint:
            return "point";
        case LightType::kSpot:
            return "spot";
        case LightType::kDirectional:
            return "directional";
    }
    return "?";
}

struct EyeAgreement {
    std::uint64_t pixels = 0, differ = 0;
    std::uint64_t depthTies = 0;    ///< of differ: both depths equal to kEyeDepthTie
    std::uint64_t bruteTies = 0;    ///< of the others: an eye tie of the brute force
    std::uint64_t gnomonWrong = 0;  ///< of the others: Gnomon's triangle is not the brute force's
    std::uint64_t embreeWrong = 0;  ///< of the others: Embree's triangle is not the brute force's
};

// What the brute force says about the disagreeing pixels.
struct Verdicts {
    std::uint64_t ties = 0;             ///< a tie of the brute force: either answer is right
    std::uint64_t gnomonWrong = 0;      ///< decided, and Gnomon says otherwise
    std::uint64_t embreeWrong = 0;      ///< decided, and Embree says otherwise
    std::uint64_t awayUnexplained = 0;  ///< away from the band, not a tie, Gnomon wrong
    Verdicts& operator+=(const Verdicts& o) {
        ties += o.ties;
        gnomonWrong += o.gnomonWrong;
        embreeWrong += o.embreeWrong;
        awayUnexplained += o.awayUnexplained;
        return *this;
    }
};

struct Row {
    std::string scene, light;
    std::size_t view = 0;
    MaskAgreement mask;
    Verdicts verdicts;
    EyeAgreement eye;
};

std::vector<Row>& rows() {
    static std::vector<Row> r;
    return r;
}

std::string percent(std::uint64_t part, std::uint64_t whole) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4f%%", whole ? 100.0 * double(part) / double(whole) : 0.0);
    return text;
}

void printRow(const char* scene, const std::string& view, const std::string& light,
              const MaskAgreement& m, const Verdicts& v, const std::string& eye) {
    std::printf("%-15s %4s %-11s %9llu %8llu %6llu %9s %5llu %9s %5llu %6llu %6llu %s\n", scene,
                view.c_str(), light.c_str(), (unsigned long long)m.compared,
                (unsigned long long)m.inBand, (unsigned long long)m.differ,
                percent(m.differ, m.compared).c_str(), (unsigned long long)m.awayDiffer,
                percent(m.awayDiffer, m.compared).c_str(), (unsigned long long)v.ties,
                (unsigned long long)v.gnomonWrong, (unsigned long long)v.embreeWrong, eye.c_str());
}

// The figures of every case run in this process, then summed per scene and light type.
class AgreementTable : public ::testing::Environment {
public:
    void TearDown() override {
        if (rows().empty()) return;
        std::printf(
            "\nGnomon vs Embree 3, %u x %u, masks on pixels that are surface in both; "
            "'ties', 'G wrong', 'E wrong': the double-precision brute force on the "
            "differing pixels\n",
            kWidth, kHeight);
        const char* header = "%-15s %4s %-11s %9s %8s %6s %9s %5s %9s %5s %6s %6s %s\n";
        std::printf(header, "scene", "view", "light", "compared", "in band", "differ", "differ %",
                    "away", "away %", "ties", "G wrong", "E wrong",
                    "| eye ids differ (depth ties, brute-force ties, G wrong, E wrong) of pixels");
        for (const Row& r : rows()) {
            char eye[96];
            std::snprintf(eye, sizeof eye, "| %llu (%llu, %llu, %llu, %llu) of %llu",
                          (unsigned long long)r.eye.differ, (unsigned long long)r.eye.depthTies,
                          (unsigned long long)r.eye.bruteTies,
                          (unsigned long long)r.eye.gnomonWrong,
                          (unsigned long long)r.eye.embreeWrong, (unsigned long long)r.eye.pixels);
            printRow(r.scene.c_str(), std::to_string(r.view), r.light, r.mask, r.verdicts, eye);
        }
        std::printf("\nPer scene and light type (all views):\n");
        std::printf(header, "scene", "", "light", "compared", "in band", "differ", "differ %",
                    "away", "away %", "ties", "G wrong", "E wrong", "");
        std::vector<Row> sums;
        for (const Row& r : rows()) {
            auto it = std::find_if(sums.begin(), sums.end(), [&](const Row& s) {
                return s.scene == r.scene && s.light == r.light;
            });
            if (it == sums.end()) {
                sums.push_back(r);
            } else {
                it->mask += r.mask;
                it->verdicts += r.verdicts;
            }
        }
        for (const Row& s : sums)
            printRow(s.scene.c_str(), "all", s.light, s.mask, s.verdicts, "");
        std::fflush(stdout);
    }
};
[[maybe_unused]] const ::testing::Environment* const kTable =
    ::testing::AddGlobalTestEnvironment(new AgreementTable);

bool sharesVertex(const EmbreeScene& e, std::uint32_t a, std::uint32_t b) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (e.vertex(a, i) == e.vertex(b, j)) return true;
    return false;
}

std::string point3(const glm::dvec3& p) {
    std::ostringstream s;
    s.precision(9);
    s << "(" << p.x << ", " << p.y << ", " << p.z << ")";
    return s.str();
}

// The double-precision brute force of tests/reference for one view, as the arbiter of the
// pixels where Gnomon and Embree disagree. Its views cost O(triangles) to set up: built on the
// first disagreement that needs them.
class BruteForce {
public:
    BruteForce(const reference::Triangles& triangles, const TestScene& scene, const glm::dvec3& eye)
        : triangles_(triangles),
          scene_(scene),
          eye_(eye),
          local_(scene.lights.size()),
          sun_(scene.lights.size()) {}

    struct Verdict {
        reference::EyeHit eye;
        reference::ShadowHit shadow;
        const char* eyeTie = nullptr;     ///< eyeTieKind, if the visible triangle is a tie
        const char* shadowTie = nullptr;  ///< shadowTieKind, if the shadow is a tie
        std::uint8_t mask = 128;          ///< its answer
        bool tie() const { return eyeTie || shadowTie; }
    };

    reference::EyeHit eye(const glm::dvec3& dir) {
        if (!fromEye_) fromEye_.emplace(triangles_, eye_);
        return reference::traceEye(*fromEye_, triangles_, dir);
    }

    Verdict judge(std::size_t l, const glm::dvec3& dir) {
        Verdict v;
        v.eye = eye(dir);
        v.eyeTie = eyeTieKind(v.eye);
        const Light& light = scene_.lights[l];
        if (light.type == LightType::kDirectional) {
            if (!sun_[l])
                sun_[l].emplace(triangles_, glm::dvec3(light.direction),
                                reference::sceneScale(triangles_));
            v.shadow = reference::traceShadow(*sun_[l], triangles_, light, eye_, v.eye);
        } else {
            if (!local_[l]) local_[l].emplace(triangles_, glm::dvec3(light.position));
            v.shadow = reference::traceShadow(*local_[l], triangles_, light, eye_, v.eye);
        }
        if (v.eye.hit()) v.shadowTie = shadowTieKind(v.eye, v.shadow, eye_, light);
        v.mask = reference::maskValue(v.eye, v.shadow);
        return v;
    }

private:
    const reference::Triangles& triangles_;
    const TestScene& scene_;
    glm::dvec3 eye_;
    std::optional<reference::OriginView> fromEye_;
    std::vector<std::optional<reference::OriginView>> local_;
    std::vector<std::optional<reference::ParallelView>> sun_;
};

// Everything known about one disagreeing pixel: both answers, both visible triangles, the
// Embree ray with every triangle on it, and the brute force's verdict.
struct Case {
    const TestScene& scene;
    const EmbreeScene& embree;
    const reference::PixelRays& rays;
    const ModuleFrame& gnomon;
    const reference::EyeImage& eye;
    std::size_t view;
};

std::string describe(const Case& c, std::size_t l, std::uint32_t x, std::uint32_t y,
                     const BruteForce::Verdict& v) {
    const Light& light = c.scene.lights[l];
    const std::size_t n = std::size_t(kWidth) * kHeight, o = std::size_t(y) * kWidth + x;
    const std::uint32_t tri = c.gnomon.ids[o];
    const glm::dvec3 dir = c.rays.direction(x, y);
    const glm::dvec3 p = reference::hitPoint(c.embree, c.rays.eye, dir, tri);
    const reference::ShadowAnswer a = reference::shadowQuery(c.embree, light, c.rays.eye, tri, p);
    std::ostringstream s;
    s.precision(9);
    s << c.scene.name << " view " << c.view << " light " << l << " (" << lightTypeName(light.type)
      << ") pixel (" << x << ", " << y << "): gnomon " << int(c.gnomon.masks[l * n + o])
      << ", embree " << int(a.mask()) << " (" << reference::causeName(a.cause) << ", facing cos "
      << a.facing;
    if (light.type == LightType::kSpot) s << ", cone excess " << a.coneExcess << " rad";
    s << "), brute force " << int(v.mask);
    if (v.tie())
        s << " at a tie (" << (v.eyeTie ? "eye " : "") << (v.eyeTie ? v.eyeTie : v.shadowTie)
          << ")";
    else
        s << " (decided)";
    s << "\n    visible triangle: gnomon " << tri << " at depth " << c.gnomon.depth[o]
      << ", embree " << c.eye.ids[o] << " at depth " << c.eye.depth[o] << "; point " << point3(p);
    if (a.rayCast) {
        const double len = glm::length(glm::dvec3(a.dir));
        s << "\n    embree ray: t in (" << a.tnear << ", " << a.tfar << ") of |dir| " << len;
        const reference::EmbreeHit occ =
            c.embree.nearestOccluder(a.origin, a.dir, a.tnear, a.tfar, tri);
        if (occ.hit()) {
            const glm::dvec3 on = glm::normalize(c.embree.normal(occ.triangle));
            s << "; nearest occluder " << occ.triangle << " at t " << occ.distance << " ("
              << occ.distance * len << " from the point), vertices "
              << point3(c.embree.vertex(occ.triangle, 0)) << " "
              << point3(c.embree.vertex(occ.triangle, 1)) << " "
              << point3(c.embree.vertex(occ.triangle, 2)) << ", unit normal " << point3(on)
              << ", point's height over its plane "
              << glm::dot(on, p - c.embree.vertex(occ.triangle, 0));
        }
        s << "\n    on the ray from t = 0:";
        const auto all = c.embree.crossings(a.origin, a.dir, 0.0f, a.tfar, tri);
        for (std::size_t k = 0; k < all.size() && k < 8; ++k) {
            const reference::EmbreeCrossing& x = all[k];
            s << " [" << x.triangle << " t " << x.t << " = " << x.t * len << " away"
              << (c.embree.culls(x.triangle) ? ", closed" : "") << (x.culled ? ", culled" : "")
              << (x.excluded ? ", own" : "") << (x.hole ? ", hole" : "")
              << (!x.excluded && sharesVertex(c.embree, tri, x.triangle) ? ", shares a vertex" : "")
              << "]";
        }
        if (all.size() > 8) s << " ... (" << all.size() << " in all)";
    }
    const reference::ShadowHit& sh = v.shadow;
    s << "\n    brute force: visible " << v.eye.triangle << " (edge margin " << v.eye.edgeMargin
      << ", depth gap " << v.eye.depthGap << "), " << (sh.shadowed() ? "shadowed" : "lit");
    if (sh.occluded) s << " by " << sh.occluder;
    s << " (facing margin " << sh.facingMargin << ", edge margin " << sh.edgeMargin
      << ", end margin " << sh.endMargin << ", light distance " << sh.lightDistance << ")";
    return s.str();
}

class EmbreeAgreement : public ::testing::TestWithParam<std::string> {};

TEST_P(EmbreeAgreement, MasksAndVisibleTriangles) {
    std::string why;
    const std::optional<TestScene> scene = agreementScene(GetParam(), why);
    if (!scene) GTEST_SKIP() << why;
    engine::JobSystem jobs;
    const TriangleInput input = scene->input();
    const EmbreeScene embree(input);
    ASSERT_EQ(embree.error(), "");
    const reference::Triangles triangles = reference::toDouble(input);
    const std::size_t n = std::size_t(kWidth) * kHeight;
    std::vector<Row> perLight(scene->lights.size());  // over all views

    for (std::size_t v = 0; v < scene->views.size(); ++v) {
        Camera cam = scene->views[v];
        cam.width = kWidth;
        cam.height = kHeight;
        const ModuleFrame g = renderWithModule(input, cam, scene->lights, Options{}, jobs);
        ASSERT_TRUE(g.result.ok()) << scene->name << " view " << v << ": " << g.result.message;
        const reference::EyeImage e = reference::traceEyeImage(embree, cam, jobs);
        const reference::PixelRays rays = reference::pixelRays(cam);
        const Case c{*scene, embree, rays, g, e, v};
        BruteForce brute(triangles, *scene, rays.eye);

        // Eye visibility: a different triangle is allowed at the same depth, or where the
        // brute force names the eye ray a tie (a silhouette edge passing through the pixel
        // centre within float precision).
        EyeAgreement eye;
        std::vector<std::uint8_t> surface(n, 0);
        std::size_t eyeShown = 0;
        for (std::size_t o = 0; o < n; ++o) {
            ++eye.pixels;
            surface[o] = e.ids[o] != kNoTriangle;
            ASSERT_TRUE(g.ids[o] == kNoTriangle || g.ids[o] < input.count) << "pixel " << o;
            if (g.ids[o] == e.ids[o]) continue;
            ++eye.differ;
            const double dg = g.depth[o], de = e.depth[o];
            if (std::isfinite(dg) && std::isfinite(de) &&
                std::fabs(dg - de) <= kEyeDepthTie * std::max(dg, de)) {
                ++eye.depthTies;
                continue;
            }
            const auto x = std::uint32_t(o % kWidth), y = std::uint32_t(o / kWidth);
            const reference::EyeHit h = brute.eye(rays.direction(x, y));
            const char* tie = eyeTieKind(h);
            const bool gnomonWrong = !tie && g.ids[o] != h.triangle;
            eye.bruteTies += tie != nullptr;
            eye.gnomonWrong += gnomonWrong;
            eye.embreeWrong += !tie && e.ids[o] != h.triangle;
            if (gnomonWrong || eyeShown < kDescribeInBand) {
                ++eyeShown;
                std::ostringstream s;
                s.precision(9);
                s << scene->name << " view " << v << " pixel (" << x << ", " << y
                  << "): visible triangle gnomon " << g.ids[o] << " at depth " << dg << ", embree "
                  << e.ids[o] << " at depth " << de << "; brute force " << h.triangle
                  << " at depth " << h.distance << " ("
                  << (tie ? std::string("tie: ") + tie : std::string("decided")) << "; edge margin "
                  << h.edgeMargin << ", depth gap " << h.depthGap << " to triangle "
                  << h.secondTriangle << ", cull margin " << h.cullMargin << ")";
                std::printf("[eye%s] %s\n", gnomonWrong ? ", GNOMON WRONG" : "", s.str().c_str());
            }
        }
        EXPECT_EQ(eye.gnomonWrong, 0u)
            << scene->name << " view " << v
            << ": Gnomon's visible triangle contradicts a decided brute-force answer";

        const std::vector<std::uint8_t> ref =
            reference::traceShadowMasks(embree, cam, scene->lights, g.ids, jobs);
        for (std::size_t l = 0; l < scene->lights.size(); ++l) {
            const std::span<const std::uint8_t> want(ref.data() + l * n, n);
            const std::span<const std::uint8_t> got(g.masks.data() + l * n, n);
            const MaskAgreement a = reference::compareMasks(want, got, kWidth, kHeight, surface);
            const std::string light = lightTypeName(scene->lights[l].type);
            const std::string where = scene->name + " view " + std::to_string(v) + " " + light;

            // Every disagreement to the arbiter; the unexplained ones and a few others shown.
            Verdicts verdicts;
            std::size_t shown = 0;
            for (std::uint32_t y = 0; y < kHeight; ++y) {
                for (std::uint32_t x = 0; x < kWidth; ++x) {
                    const std::size_t o = std::size_t(y) * kWidth + x;
                    if (!surface[o] || want[o] == 128 || got[o] == 128 || want[o] == got[o])
                        continue;
                    const bool band = reference::inEdgeBand(want, kWidth, kHeight, x, y);
                    const BruteForce::Verdict verdict = brute.judge(l, rays.direction(x, y));
                    bool unexplained = false;
                    if (verdict.tie()) {
                        ++verdicts.ties;
                    } else {
                        verdicts.gnomonWrong += got[o] != verdict.mask;
                        verdicts.embreeWrong += want[o] != verdict.mask;
                        unexplained = got[o] != verdict.mask;
                        verdicts.awayUnexplained += unexplained && !band;
                    }
                    if (unexplained || !band || shown < kDescribeInBand) {
                        ++shown;
                        std::printf("[%s%s] %s\n", band ? "in band" : "AWAY FROM BAND",
                                    unexplained ? ", GNOMON WRONG" : "",
                                    describe(c, l, x, y, verdict).c_str());
                    }
                }
            }
            rows().push_back({scene->name, light, v, a, verdicts, eye});
            // Appended piece by piece: GCC 12's -Wrestrict misfires on "literal" + std::string.
            std::string key = "v";
            key += std::to_string(v);
            key += '_';
            key += light;
            RecordProperty(key + "_compared", std::to_string(a.compared));
            RecordProperty(key + "_differ", std::to_string(a.differ));
            RecordProperty(key + "_away_from_band", std::to_string(a.awayDiffer));
            RecordProperty(key + "_brute_force_ties", std::to_string(verdicts.ties));

            perLight[l].mask += a;
            perLight[l].verdicts += verdicts;
            EXPECT_EQ(verdicts.awayUnexplained, 0u)
                << where << ": disagreements away from the band that are no tie";
            EXPECT_EQ(verdicts.gnomonWrong, 0u)
                << where << ": Gnomon contradicts a decided brute-force answer";
        }
    }
    // Issue 4's figure, per scene and light type as its closing note reports it.
    for (std::size_t l = 0; l < scene->lights.size(); ++l) {
        const MaskAgreement& a = perLight[l].mask;
        EXPECT_LE(double(a.differ), kMaxDisagreement * double(a.compared))
            << scene->name << " " << lightTypeName(scene->lights[l].type)
            << ", all views: " << a.differ << " of " << a.compared << " pixels differ ("
            << a.differPercent() << "%), " << perLight[l].verdicts.ties
            << " of them brute-force ties";
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, EmbreeAgreement, ::testing::ValuesIn(agreementSceneNames()),
                         [](const auto& info) { return info.param; });

// Watertightness, the way issue 4 states it: a closed box around a point light (and a spot
// light) leaves everything outside dark, for the reference and for Gnomon, at a second
// resolution and with coarse grids.
TEST(EmbreeAgreementSealed, EverythingOutsideTheClosedBoxIsDark) {
    std::string why;
    const std::optional<TestScene> scene = agreementScene("sealed", why);
    ASSERT_TRUE(scene) << why;
    const std::vector<Light> inside(scene->lights.begin(), scene->lights.begin() + 2);
    ASSERT_EQ(inside[0].type, LightType::kPoint);
    ASSERT_EQ(inside[1].type, LightType::kSpot);
    engine::JobSystem jobs;
    const EmbreeScene embree(scene->input());
    ASSERT_EQ(embree.error(), "");
    for (const NamedOptions& o : comparisonOptions()) {
        for (const Camera& view : scene->views) {
            Camera cam = view;
            cam.width = 211;
            cam.height = 133;
            const ModuleFrame g = renderWithModule(scene->input(), cam, inside, o.options, jobs);
            ASSERT_TRUE(g.result.ok()) << g.result.message;
            const std::vector<std::uint8_t> ref =
                reference::traceShadowMasks(embree, cam, inside, g.ids, jobs);
            const std::size_t n = std::size_t(cam.width) * cam.height;
            std::size_t surfaces = 0, refLit = 0, gnomonLit = 0;
            for (std::size_t i = 0; i < inside.size() * n; ++i) {
                surfaces += ref[i] != 128;
                refLit += ref[i] == 255;
                gnomonLit += g.masks[i] == 255;
            }
            EXPECT_GT(surfaces, n / 2) << "the view should mostly see surfaces";
            EXPECT_EQ(refLit, 0u) << "embree: lit pixels outside the sealed box";
            EXPECT_EQ(gnomonLit, 0u) << o.name << ": gnomon: lit pixels outside the sealed box";
        }
    }
}

// The shells are what their scenes say: the sealed one closed, the lantern open.
TEST(EmbreeAgreementSealed, ShellClosure) {
    const IndexedMesh sealed = cubeShell({0.0f, 1.25f, 0.0f}, 1.0f, 8);
    EXPECT_TRUE(isEdgeManifold(sealed.positions.data(), sealed.positions.size(),
                               sealed.indices.data(), sealed.triangleCount()));
    const IndexedMesh holed = cubeShell({0.0f, 1.5f, 0.0f}, 0.75f, 4, {{2, 1, 1}});
    EXPECT_FALSE(isEdgeManifold(holed.positions.data(), holed.positions.size(),
                                holed.indices.data(), holed.triangleCount()));
    EXPECT_EQ(sealed.triangleCount(), 6u * 8u * 8u * 2u);
}

}  // namespace
}  // namespace gnomon::testing
