// Soft shadows of area lights (issue 5, paper 5.3) against the reference: the visible fraction
// of each pixel's light, from the brute-force double-precision tracer with 1024 stratified
// samples per pixel drawn by the test's own code (soft_reference.h).
// - At 256 rays per pixel the module's fraction is within 1% (mean absolute error).
// - At 8 rays per pixel it is unbiased: its mean over 64 frames with different seeds converges
//   to the reference (mean absolute error below 1%, mean signed error near 0, and the error
//   of the mean falls as frames are added).
// - Zero-size area lights take the exact hard path; hard mode treats an area light as the
//   point at its centre; point, spot and directional lights keep hard shadows in soft mode.
// - The noise is screen-stable (same seed, same masks), temporal accumulation converges and
//   restarts when something moves, the denoise lowers the error, and the frame is bitwise the
//   same for any worker count.

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "count_allocations.h"
#include "frame_compare.h"
#include "gnomon/shadow_system.h"
#include "soft_reference.h"
#include "test_scenes.h"
#ifdef GNOMON_TESTS_HAVE_ENGINE
#include "gnomon/engine/job_system.h"
#endif

namespace gnomon::testing {
namespace {

constexpr std::uint32_t kWidth = 32, kHeight = 24;
constexpr std::uint32_t kReferenceSamples = 1024;

Light areaLight(AreaShape shape, const glm::vec3& at) {
    Light l = pointLight(at);
    l.shape = shape;
    return l;
}
Light rect(const glm::vec3& at, const glm::vec3& u, const glm::vec3& v) {
    Light l = areaLight(AreaShape::kRect, at);
    l.edgeU = u;
    l.edgeV = v;
    return l;
}
Light disk(const glm::vec3& at, const glm::vec3& normal, float radius) {
    Light l = areaLight(AreaShape::kDisk, at);
    l.areaNormal = normal;
    l.radius = radius;
    return l;
}
Light sphere(const glm::vec3& at, float radius) {
    Light l = areaLight(AreaShape::kSphere, at);
    l.radius = radius;
    return l;
}

struct SoftCase {
    std::string name;
    TestScene scene;
    Camera camera;
    Light light;
};

SoftCase makeCase(const std::string& name, const std::string& scene, const Light& light) {
    SoftCase c{name, generatedScene(scene), {}, light};
    c.camera = c.scene.views[0];
    c.camera.width = kWidth;
    c.camera.height = kHeight;
    return c;
}

// Closed and open geometry, alpha-cut leaves, a light inside a closed room, a light among
// occluders on the edges of its cube: each area shape at least once.
std::vector<SoftCase> softCases() {
    return {
        makeCase("blob_rect", "blob", rect({2.5f, 4.0f, 1.5f}, {1.2f, 0, 0.4f}, {0, 0.3f, 0.9f})),
        makeCase("boxes_disk", "boxes", disk({2.0f, 3.5f, 1.0f}, {-0.3f, -1.0f, 0.2f}, 0.6f)),
        makeCase("foliage_rect", "foliage", rect({1.0f, 3.5f, 1.5f}, {0.8f, 0, 0}, {0, 0, 0.8f})),
        makeCase("room_sphere", "room", sphere({0.2f, 3.3f, 0.1f}, 0.4f)),
        makeCase("cube_edges_disk", "cube_edges", disk({0, 0, 0}, {0.2f, 1.0f, 0.1f}, 0.25f))};
}

// The reference of each case, computed once for the whole test binary.
const SoftReference& referenceOf(const SoftCase& c) {
    static std::map<std::string, std::unique_ptr<SoftReference>> cache;
    std::unique_ptr<SoftReference>& r = cache[c.name];
    if (!r)
        r = std::make_unique<SoftReference>(
            softReference(c.scene.input(), c.camera, c.light, kReferenceSamples));
    return *r;
}

Options softOptions(std::uint32_t samples, std::uint32_t seed = 0) {
    Options o;
    o.shadows = ShadowMode::kSoft;
    o.softSamples = samples;
    o.softSeed = seed;
    return o;
}

ModuleFrame renderSoft(const SoftCase& c, const Options& o) {
    SerialScheduler serial;
    const std::vector<Light> lights = {c.light};
    return renderWithModule(c.scene.input(), c.camera, lights, o, serial);
}

class SoftConvergence : public ::testing::TestWithParam<std::size_t> {};

TEST_P(SoftConvergence, TwoHundredFiftySixRaysPerPixelAreWithinOnePercent) {
    const SoftCase c = softCases()[GetParam()];
    const SoftReference& ref = referenceOf(c);
    const ModuleFrame m = renderSoft(c, softOptions(256));
    ASSERT_TRUE(m.result.ok()) << m.result.message;
    EXPECT_GT(m.stats.softRays, 0u);
    const SoftError e = compareSoft(ref, maskFractions(m.masks.data(), m.ids.size(), 256), m.ids);
    std::printf("[soft 256 spp] %s: %s\n", c.name.c_str(), e.summary().c_str());
    EXPECT_GT(e.compared, std::size_t(kWidth) * kHeight / 3);
    EXPECT_LT(e.meanAbs, 0.01) << c.name;
}

TEST_P(SoftConvergence, EightRaysPerPixelAreUnbiasedOverSeeds) {
    const SoftCase c = softCases()[GetParam()];
    const SoftReference& ref = referenceOf(c);
    const std::size_t pixels = std::size_t(kWidth) * kHeight;
    std::vector<double> sum(pixels, 0.0);
    std::vector<std::uint32_t> ids;
    double previous = 1.0, atFour = 1.0;
    SoftError e;
    for (std::uint32_t seed = 0; seed < 64; ++seed) {
        const ModuleFrame m = renderSoft(c, softOptions(8, seed));
        ASSERT_TRUE(m.result.ok()) << m.result.message;
        if (seed == 0) ids = m.ids;
        ASSERT_EQ(ids, m.ids) << "the visible surfaces do not depend on the seed";
        const std::vector<double> f = maskFractions(m.masks.data(), pixels, 8);
        for (std::size_t p = 0; p < pixels; ++p)
            sum[p] += f[p];
        const std::uint32_t frames = seed + 1;
        if ((frames & (frames - 1)) != 0) continue;  // report at powers of two
        std::vector<double> mean(pixels);
        for (std::size_t p = 0; p < pixels; ++p)
            mean[p] = sum[p] / frames;
        e = compareSoft(ref, mean, ids);
        std::printf("[soft 8 spp] %s: mean of %u frames: %s\n", c.name.c_str(), frames,
                    e.summary().c_str());
        if (frames == 4) atFour = e.meanAbs;
        previous = e.meanAbs;
    }
    EXPECT_LT(e.meanAbs, 0.01) << c.name;
    EXPECT_LT(std::abs(e.meanSigned), 0.003) << c.name << ": biased";
    // The error of the mean falls like 1 / sqrt(frames): 16 times the frames, a quarter of
    // the error (a margin for the reference's own noise).
    EXPECT_LT(previous, 0.5 * atFour) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Cases, SoftConvergence, ::testing::Range<std::size_t>(0, 5),
                         [](const auto& info) { return softCases()[info.param].name; });

// --- The hard path and the other light types -------------------------------------------------

std::vector<std::uint8_t> masksOf(const TestScene& s, const Camera& cam,
                                  const std::vector<Light>& lights, const Options& o,
                                  std::vector<std::uint8_t>* color = nullptr) {
    SerialScheduler serial;
    ModuleFrame m = renderWithModule(s.input(), cam, lights, o, serial);
    EXPECT_TRUE(m.result.ok()) << m.result.message;
    if (color) *color = m.color;
    return m.masks;
}

Camera smallView(const TestScene& s) {
    Camera c = s.views[0];
    c.width = 40;
    c.height = 30;
    return c;
}

TEST(SoftShadows, ZeroSizeAreaLightsTakeTheExactHardPath) {
    const TestScene s = generatedScene("blob");
    const Camera cam = smallView(s);
    const glm::vec3 at(2.5f, 4.0f, 1.5f);
    Options hard;
    const std::vector<std::uint8_t> point = masksOf(s, cam, {pointLight(at)}, hard);
    for (const Light& l : {rect(at, {1, 0, 0}, {2, 0, 0}), rect(at, {0, 0, 0}, {0, 0, 1}),
                           disk(at, {0, 1, 0}, 0.0f), sphere(at, 0.0f)})
        EXPECT_EQ(masksOf(s, cam, {l}, softOptions(8)), point);
}

TEST(SoftShadows, HardModeCastsTheShadowOfTheCentre) {
    const TestScene s = generatedScene("boxes");
    const Camera cam = smallView(s);
    const glm::vec3 at(2.0f, 3.5f, 1.0f);
    std::vector<std::uint8_t> pointColor, areaColor;
    const std::vector<std::uint8_t> point =
        masksOf(s, cam, {pointLight(at)}, Options{}, &pointColor);
    for (const Light& l :
         {rect(at, {1, 0, 0}, {0, 0, 1}), disk(at, {0, -1, 0}, 0.5f), sphere(at, 0.3f)}) {
        EXPECT_EQ(masksOf(s, cam, {l}, Options{}, &areaColor), point);
        EXPECT_EQ(areaColor, pointColor);
    }
}

TEST(SoftShadows, PointSpotAndDirectionalLightsKeepHardShadowsInSoftMode) {
    const TestScene s = generatedScene("blob");
    const Camera cam = smallView(s);
    std::vector<std::uint8_t> hardColor, softColor;
    const std::vector<std::uint8_t> hard = masksOf(s, cam, s.lights, Options{}, &hardColor);
    EXPECT_EQ(masksOf(s, cam, s.lights, softOptions(8), &softColor), hard);
    EXPECT_EQ(softColor, hardColor);
}

TEST(SoftShadows, MasksHoldIntermediateValuesAndShadingScalesWithThem) {
    const SoftCase c = softCases()[0];
    const ModuleFrame soft = renderSoft(c, softOptions(16));
    std::size_t partial = 0;
    for (std::size_t p = 0; p < soft.ids.size(); ++p)
        partial += soft.ids[p] != kNoTriangle && soft.masks[p] != 0 && soft.masks[p] != 255;
    EXPECT_GT(partial, soft.ids.size() / 50) << "no penumbra";
    EXPECT_EQ(soft.stats.softLights, 1u);
    EXPECT_GT(soft.stats.softCellVisits, 0u);
    EXPECT_GT(soft.stats.softTriangleTests, 0u);
    // Shading: ambient-only where nothing is visible, brighter where more of the light is.
    // Along one row of one surface, colour is monotone in the mask (same albedo, near-equal
    // cosine), so compare pixel pairs of one triangle.
    std::size_t pairs = 0, ordered = 0;
    for (std::size_t p = 0; p + 1 < soft.ids.size(); ++p) {
        if (soft.ids[p] == kNoTriangle || soft.ids[p] != soft.ids[p + 1]) continue;
        const int dm = int(soft.masks[p + 1]) - int(soft.masks[p]);
        if (std::abs(dm) < 64) continue;
        const int dc = int(soft.color[4 * (p + 1)]) - int(soft.color[4 * p]);
        ++pairs;
        ordered += (dm > 0) == (dc > 0);
    }
    EXPECT_GT(pairs, 0u);
    EXPECT_EQ(ordered, pairs);
}

TEST(SoftShadows, BadAreaFieldsAreNamed) {
    const TestScene s = generatedScene("blob");
    SerialScheduler serial;
    auto messageOf = [&](const Light& l) {
        const std::vector<Light> lights = {l};
        return renderWithModule(s.input(), smallView(s), lights, softOptions(8), serial)
            .result.message;
    };
    EXPECT_NE(messageOf(disk({0, 3, 0}, {0, 1, 0}, -1.0f)).find("lights[0].radius"),
              std::string::npos);
    EXPECT_NE(messageOf(disk({0, 3, 0}, {0, 0, 0}, 1.0f)).find("lights[0].areaNormal"),
              std::string::npos);
    EXPECT_NE(messageOf(rect({0, 3, 0}, {NAN, 0, 0}, {0, 0, 1})).find("lights[0].edgeU"),
              std::string::npos);
    Light spot = spotLight({0, 3, 0}, {0, -1, 0}, 40.0f);
    spot.shape = AreaShape::kSphere;
    spot.radius = 1.0f;
    EXPECT_NE(messageOf(spot).find("lights[0].shape"), std::string::npos);
}

// --- Noise, accumulation, denoise, determinism ----------------------------------------------

struct Renderer {
    explicit Renderer(const SoftCase& c, const Options& o) : c_(c), system_(o) {
        const std::size_t n = std::size_t(c.camera.width) * c.camera.height;
        masks.resize(n);
        color.resize(4 * n);
        ids.resize(n);
    }
    FrameStats frame(TaskScheduler& scheduler, const Light& light) {
        FrameInput in;
        in.triangles = c_.scene.input();
        in.camera = c_.camera;
        in.lights = std::span<const Light>(&light, 1);
        FrameOutput out;
        out.masks = masks.data();
        out.color = color.data();
        out.triangleIds = ids.data();
        FrameStats st;
        const RenderResult r = system_.renderFrame(in, scheduler, out, &st);
        EXPECT_TRUE(r.ok()) << r.message;
        return st;
    }
    const SoftCase& c_;
    ShadowSystem system_;
    std::vector<std::uint8_t> masks, color;
    std::vector<std::uint32_t> ids;
};

TEST(SoftShadows, NoiseIsScreenStable) {
    const SoftCase c = softCases()[1];
    SerialScheduler serial;
    Renderer r(c, softOptions(8, 5));
    r.frame(serial, c.light);
    const std::vector<std::uint8_t> first = r.masks;
    r.frame(serial, c.light);
    EXPECT_EQ(r.masks, first) << "a still frame must draw the same samples";
    Renderer other(c, softOptions(8, 6));
    other.frame(serial, c.light);
    EXPECT_NE(other.masks, first) << "the seed must change the samples";
}

TEST(SoftShadows, TemporalAccumulationConvergesAndRestartsOnChange) {
    const SoftCase c = softCases()[0];
    const SoftReference& ref = referenceOf(c);
    SerialScheduler serial;
    Options o = softOptions(8);
    o.softTemporal = true;
    Renderer r(c, o);
    double single = 0.0, accumulated = 0.0;
    for (std::uint32_t f = 1; f <= 32; ++f) {
        const FrameStats st = r.frame(serial, c.light);
        EXPECT_EQ(st.softAccumulated, f);
        const double e =
            compareSoft(ref, maskFractions(r.masks.data(), r.ids.size(), 255), r.ids).meanAbs;
        if (f == 1) single = e;
        accumulated = e;
    }
    std::printf("[soft temporal] 1 frame %.4f, 32 frames %.4f mean |error|\n", single, accumulated);
    EXPECT_LT(accumulated, 0.4 * single);
    EXPECT_LT(accumulated, 0.01);
    Light moved = c.light;
    moved.position.x += 0.01f;
    EXPECT_EQ(r.frame(serial, moved).softAccumulated, 1u);
}

// The denoise trades a little blur for less noise: it must pay where noise dominates (large
// lights, wide penumbrae) and cost little where the penumbra is narrow. At 96 x 72 the
// penumbrae span many pixels; the reference needs fewer samples here (144), its own noise being
// far below that of 8 rays.
struct DenoiseCase {
    SoftCase c;
    double maxRatio;  ///< denoised error over raw error must stay below this
};

TEST(SoftShadows, DenoiseLowersTheErrorOfEightRaysWherePenumbraeAreWide) {
    std::vector<DenoiseCase> cases = {
        {makeCase("blob_big_rect", "blob",
                  rect({2.5f, 4.0f, 1.5f}, {3.6f, 0, 1.2f}, {0, 0.9f, 2.7f})),
         0.75},
        {makeCase("boxes_big_disk", "boxes", disk({2.0f, 3.5f, 1.0f}, {-0.3f, -1.0f, 0.2f}, 1.5f)),
         0.75},
        {softCases()[3], 0.75},
        // A small light: narrow penumbrae and little noise; the filter may cost a little.
        {softCases()[0], 1.5}};
    SerialScheduler serial;
    for (DenoiseCase& d : cases) {
        SoftCase& c = d.c;
        c.camera.width = 96;
        c.camera.height = 72;
        const SoftReference ref = softReference(c.scene.input(), c.camera, c.light, 144);
        Options o = softOptions(8);
        const ModuleFrame raw = renderSoft(c, o);
        o.softDenoise = true;
        const ModuleFrame den = renderSoft(c, o);
        EXPECT_EQ(den.ids, raw.ids);
        EXPECT_GT(den.stats.softFilterMs, 0.0);
        const double a =
            compareSoft(ref, maskFractions(raw.masks.data(), raw.ids.size(), 8), raw.ids).meanAbs;
        const double b =
            compareSoft(ref, maskFractions(den.masks.data(), den.ids.size(), 255), den.ids).meanAbs;
        std::printf("[soft denoise] %s: %.4f raw, %.4f denoised\n", c.name.c_str(), a, b);
        EXPECT_LT(b, d.maxRatio * a) << c.name;
    }
}

#ifdef GNOMON_TESTS_HAVE_ENGINE
TEST(SoftShadows, FramesAreBitwiseTheSameForAnyWorkerCount) {
    const SoftCase c = softCases()[0];
    for (bool post : {false, true}) {
        Options o = softOptions(8, 3);
        o.softDenoise = o.softTemporal = post;
        SerialScheduler serial;
        Renderer ref(c, o);
        ref.frame(serial, c.light);
        ref.frame(serial, c.light);
        for (std::uint32_t threads : {1u, 2u, 4u}) {
            engine::JobSystem jobs(threads);
            Renderer r(c, o);
            r.frame(jobs, c.light);
            r.frame(jobs, c.light);
            EXPECT_EQ(r.masks, ref.masks) << threads << " threads, post " << post;
            EXPECT_EQ(r.color, ref.color) << threads << " threads, post " << post;
        }
    }
}

TEST(SoftShadows, SteadyStateFramesMakeNoHeapAllocation) {
    if (!kCountsAllocations) GTEST_SKIP() << "sanitizer build: operator new not counted";
    const SoftCase c = softCases()[2];  // alpha-cut leaves: the alpha path too
    for (bool post : {false, true}) {
        Options o = softOptions(8);
        o.softDenoise = o.softTemporal = o.softRegularGridStats = post;
        engine::JobSystem jobs(2);
        Renderer r(c, o);
        Light light = c.light;
        for (int f = 0; f < 3; ++f)
            r.frame(jobs, light);
        AllocationCount::begin();
        for (int f = 0; f < 4; ++f) {
            light.position.x += 0.01f;  // the light moves: grids rebuild, history restarts
            r.frame(jobs, light);
        }
        EXPECT_EQ(AllocationCount::end(), 0u) << "post " << post;
    }
}
#endif

}  // namespace
}  // namespace gnomon::testing
