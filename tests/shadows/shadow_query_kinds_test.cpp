// FrameOutput::shadowQueryKinds and lightCellRefs (the debug outputs behind the demo's
// "early-out", "back-face culled" and "light-cell occupancy" views) against the brute-force
// reference: a pixel marked as facing away really faces away, one marked outside is outside
// the cone or range, early-lit and traced-lit pixels are lit, traced-shadowed ones are
// occluded; away from the reference's ties. Asking for them changes nothing else.

#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "brute_force_tracer.h"
#include "gnomon/shadow_system.h"
#include "test_scenes.h"
#include "tie_policy.h"
#include "trace/shadow_query_kind.h"

namespace gnomon::testing {
namespace {

using Kind = ShadowQueryKind;

struct KindFrame {
    RenderResult result;
    FrameStats stats;
    std::vector<std::uint32_t> ids;
    std::vector<std::uint8_t> masks, kinds, color;
    std::vector<std::uint16_t> refs;
};

KindFrame render(const TestScene& scene, const Camera& camera, std::span<const Light> lights,
                 const Options& options, bool debug) {
    KindFrame f;
    const std::size_t n = std::size_t(camera.width) * camera.height;
    f.ids.assign(n, 0);
    f.masks.assign(lights.size() * n, 77);
    f.color.assign(4 * n, 0);
    FrameOutput out;
    out.triangleIds = f.ids.data();
    out.masks = f.masks.data();
    out.color = f.color.data();
    if (debug) {
        f.kinds.assign(lights.size() * n, 0xee);
        f.refs.assign(lights.size() * n, 0xeeee);
        out.shadowQueryKinds = f.kinds.data();
        out.lightCellRefs = f.refs.data();
    }
    ShadowSystem system(options);
    SerialScheduler scheduler;
    FrameInput input;
    input.triangles = scene.input();
    input.camera = camera;
    input.lights = lights;
    f.result = system.renderFrame(input, scheduler, out, &f.stats);
    return f;
}

bool litKind(std::uint8_t k) {
    return k == std::uint8_t(Kind::kEarlyLit) || k == std::uint8_t(Kind::kTracedLit) ||
           k == std::uint8_t(Kind::kUnshadowed);
}
bool cellKind(std::uint8_t k) {
    return k == std::uint8_t(Kind::kEarlyLit) || k == std::uint8_t(Kind::kTracedLit) ||
           k == std::uint8_t(Kind::kTracedShadowed);
}

// The scene's lights plus a point light whose range ends inside the view, so "outside" also
// comes from a range.
std::vector<Light> testLights(const TestScene& scene) {
    std::vector<Light> lights = scene.lights;
    Light ranged = scene.lights.front();
    ranged.range = 2.5f;
    lights.push_back(ranged);
    return lights;
}

class ShadowQueryKinds : public ::testing::TestWithParam<std::string> {};

TEST_P(ShadowQueryKinds, AgreeWithReference) {
    const TestScene scene = generatedScene(GetParam());
    const std::vector<Light> lights = testLights(scene);
    const reference::Triangles tris = reference::toDouble(scene.input());
    std::array<std::size_t, kShadowQueryKindCount> seen{};
    for (Camera camera : scene.views) {
        camera.width = 96;
        camera.height = 72;
        const std::size_t n = std::size_t(camera.width) * camera.height;
        const KindFrame m = render(scene, camera, lights, {}, true);
        ASSERT_TRUE(m.result.ok()) << m.result.message;
        const reference::Frame ref = reference::renderFrame(tris, camera, lights);
        std::size_t early = 0, traced = 0, away = 0, checked = 0;
        for (std::size_t l = 0; l < lights.size(); ++l) {
            for (std::size_t i = 0; i < n; ++i) {
                const std::uint8_t k = m.kinds[l * n + i], mask = m.masks[l * n + i];
                const std::uint16_t refs = m.refs[l * n + i];
                const std::string where = scene.name + " light " + std::to_string(l) + " pixel " +
                                          std::to_string(i % camera.width) + "," +
                                          std::to_string(i / camera.width) + " kind " +
                                          std::to_string(k);
                ASSERT_LT(k, kShadowQueryKindCount) << where;
                ++seen[k];
                early += k == std::uint8_t(Kind::kEarlyLit);
                traced +=
                    k == std::uint8_t(Kind::kTracedLit) || k == std::uint8_t(Kind::kTracedShadowed);
                away += k == std::uint8_t(Kind::kFacesAway);
                // The module's own outputs agree with each other everywhere.
                EXPECT_EQ(k == std::uint8_t(Kind::kBackground), m.ids[i] == kNoTriangle) << where;
                if (k == std::uint8_t(Kind::kBackground)) {
                    EXPECT_EQ(mask, 128) << where;
                } else {
                    EXPECT_EQ(mask, litKind(k) ? 255 : 0) << where;
                }
                if (!cellKind(k)) {
                    EXPECT_EQ(refs, 0) << where;
                }
                // A ray found an occluder in its cell: the cell lists at least that one.
                if (k == std::uint8_t(Kind::kTracedShadowed)) {
                    EXPECT_GE(refs, 1) << where;
                }

                // Against the reference, where both see the same surface and it is decided.
                const reference::EyeHit& h = ref.eye[i];
                if (m.ids[i] != h.triangle || !h.hit() || isEyeTie(h)) continue;
                const reference::ShadowHit& s = ref.shadows[l][i];
                if (isShadowTie(h, s, ref.camera.eye, lights[l])) continue;
                ++checked;
                switch (Kind(k)) {
                    case Kind::kFacesAway:
                        EXPECT_TRUE(s.facingAway) << where;
                        break;
                    case Kind::kOutside:
                        EXPECT_TRUE(s.outsideCone || s.outsideRange) << where;
                        EXPECT_FALSE(s.facingAway) << where;
                        break;
                    case Kind::kEarlyLit:
                    case Kind::kTracedLit:
                        EXPECT_FALSE(s.shadowed()) << where;
                        break;
                    case Kind::kTracedShadowed:
                        EXPECT_TRUE(s.occluded) << where;
                        EXPECT_FALSE(s.facingAway || s.outsideCone || s.outsideRange) << where;
                        break;
                    case Kind::kCulled:  // reaches no visible surface
                        EXPECT_TRUE(s.outsideCone || s.outsideRange) << where;
                        break;
                    default:
                        ADD_FAILURE() << where << ": not a kind of a traced hard light";
                }
            }
        }
        EXPECT_EQ(early, m.stats.shadowEarlyLit);
        EXPECT_EQ(traced, m.stats.shadowRaysTraced);
        EXPECT_EQ(away, m.stats.shadowBackFacing);
        EXPECT_GT(checked, n);  // most pixels are decided
    }
    std::printf(
        "%s: background %zu, faces away %zu, outside %zu, early lit %zu, traced lit %zu, "
        "traced shadowed %zu\n",
        scene.name.c_str(), seen[0], seen[1], seen[2], seen[3], seen[4], seen[5]);
    // Every scene has lit and shadowed surfaces, both shortcuts and rays.
    EXPECT_GT(seen[std::size_t(Kind::kFacesAway)], 0u);
    EXPECT_GT(seen[std::size_t(Kind::kOutside)], 0u);
    EXPECT_GT(seen[std::size_t(Kind::kEarlyLit)] + seen[std::size_t(Kind::kTracedLit)], 0u);
    EXPECT_GT(seen[std::size_t(Kind::kTracedShadowed)], 0u);
}

INSTANTIATE_TEST_SUITE_P(Generated, ShadowQueryKinds,
                         ::testing::Values("blob", "boxes", "room", "grazing", "foliage"),
                         [](const auto& info) { return info.param; });

TEST(ShadowQueryKindsOutput, ChangesNothingElse) {
    const TestScene scene = generatedScene("boxes");
    const std::vector<Light> lights = testLights(scene);
    Camera camera = scene.views.front();
    camera.width = 80;
    camera.height = 60;
    const KindFrame plain = render(scene, camera, lights, {}, false);
    const KindFrame debug = render(scene, camera, lights, {}, true);
    ASSERT_TRUE(plain.result.ok() && debug.result.ok());
    EXPECT_EQ(plain.masks, debug.masks);
    EXPECT_EQ(plain.color, debug.color);
    EXPECT_EQ(plain.ids, debug.ids);
}

TEST(ShadowQueryKindsOutput, UnshadowedCulledAndSoftLights) {
    const TestScene scene = generatedScene("boxes");
    Camera camera = scene.views.front();
    camera.width = 64;
    camera.height = 48;
    const std::size_t n = std::size_t(camera.width) * camera.height;
    std::vector<Light> lights = {scene.lights[0], scene.lights[0], scene.lights[0]};
    lights[1].color *= 0.5f;  // the dimmer one is over the budget of one shadowed light
    lights[2].position = {0.0f, 500.0f, 0.0f};
    lights[2].range = 1.0f;  // reaches nothing

    Options budget;
    budget.maxShadowedLights = 1;
    const KindFrame m = render(scene, camera, lights, budget, true);
    ASSERT_TRUE(m.result.ok()) << m.result.message;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint8_t k1 = m.kinds[n + i], k2 = m.kinds[2 * n + i];
        if (m.ids[i] == kNoTriangle) continue;
        EXPECT_TRUE(k1 == std::uint8_t(Kind::kUnshadowed) || k1 == std::uint8_t(Kind::kFacesAway))
            << int(k1);
        EXPECT_EQ(k2, std::uint8_t(Kind::kCulled));
    }

    // A rect light in soft mode: each surface pixel traced or decided without rays.
    Light rect = scene.lights[0];
    rect.shape = AreaShape::kRect;
    rect.edgeU = {0.6f, 0.0f, 0.0f};
    rect.edgeV = {0.0f, 0.0f, 0.6f};
    Options soft;
    soft.shadows = ShadowMode::kSoft;
    soft.softSamples = 4;
    const KindFrame s = render(scene, camera, std::span(&rect, 1), soft, true);
    ASSERT_TRUE(s.result.ok()) << s.result.message;
    std::size_t softTraced = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint8_t k = s.kinds[i];
        if (m.ids[i] == kNoTriangle) {
            EXPECT_EQ(k, std::uint8_t(Kind::kBackground));
            continue;
        }
        EXPECT_TRUE(k == std::uint8_t(Kind::kSoftTraced) || k == std::uint8_t(Kind::kFacesAway))
            << int(k);
        if (k == std::uint8_t(Kind::kFacesAway)) {
            EXPECT_EQ(s.masks[i], 0);
        }
        softTraced += k == std::uint8_t(Kind::kSoftTraced);
        EXPECT_EQ(s.refs[i], 0);
    }
    EXPECT_GT(softTraced, 0u);
}

TEST(ShadowQueryKindsOutput, CellRefsSaturate) {
    EXPECT_EQ(detail::saturate16(0), 0);
    EXPECT_EQ(detail::saturate16(65535), 65535);
    EXPECT_EQ(detail::saturate16(65536), 65535);
    EXPECT_EQ(detail::saturate16(std::size_t(1) << 40), 65535);
}

}  // namespace
}  // namespace gnomon::testing
