// Each debug view of the courtyard demo (demo/courtyard/debug_view.h), made by its
// TraceSession over the box yard and shown through OSMesa. The colour view is the ShadowsHard
// case. Each view's pixels are checked against the reference at sampled pixels.

#include <algorithm>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "debug_view.h"
#include "gnomon/engine/frame_loop.h"
#include "reference_samples.h"
#include "trace_session.h"
#include "yard_case.h"

namespace gnomon::screenshot {
namespace {

using walkthrough::DebugView;

struct ViewRun {
    Image shown;
    std::vector<Sample> samples;
};

// The yard under the lamp above the box, in `view`.
ViewRun runView(DebugView view) {
    Light light;
    light.position = {0.0f, 5.0f, 0.0f};
    const std::vector<Light> lights = {light};
    const Yard yard = boxYard();
    engine::Scene scene = yard.scene();
    const Camera camera = yardCamera(kYardWidth, kYardHeight);
    walkthrough::TraceSession session(scene, 2, Options{}, {});
    engine::FrameTimings timings;
    const RenderResult result = session.render(0.0, camera, lights, view, 0, timings);
    EXPECT_TRUE(result.ok()) << result.message;
    ViewRun run;
    run.shown = present(session.image(), session.width(), session.height());
    expectShowsTraced(run.shown, session.image(), kYardWidth, kYardHeight);
    run.samples = referenceSamples(yard.triangles(), camera, lights,
                                   samplePixels(kYardWidth, kYardHeight, kSampleStride));
    return run;
}

bool shows(const Image& image, const Pixel& p, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    const std::uint8_t* c = image.pixel(p.x, p.y);
    return c[0] == r && c[1] == g && c[2] == b && c[3] == 255;
}

bool showsBackground(const Image& image, const Pixel& p) {
    using walkthrough::kBackground;
    return shows(image, p, kBackground[0], kBackground[1], kBackground[2]);
}

// Counts the samples that are decided, and fails on those whose pixel is not `expected`.
template <class Expected>
std::size_t expectEachSample(const ViewRun& run, const char* view, Expected&& expected) {
    std::size_t checked = 0, wrong = 0;
    for (const Sample& s : run.samples) {
        if (s.eyeTie || (s.eye.hit() && s.shadowTie[0])) continue;
        ++checked;
        std::uint8_t want[3];
        expected(s, want);
        if (!shows(run.shown, s.pixel, want[0], want[1], want[2]) && ++wrong <= 8) {
            const std::uint8_t* c = run.shown.pixel(s.pixel.x, s.pixel.y);
            ADD_FAILURE() << view << " view, pixel (" << s.pixel.x << ", " << s.pixel.y
                          << "): shows " << int(c[0]) << " " << int(c[1]) << " " << int(c[2])
                          << ", the reference says " << int(want[0]) << " " << int(want[1]) << " "
                          << int(want[2]);
        }
    }
    EXPECT_EQ(wrong, 0u);
    EXPECT_GT(checked, run.samples.size() * 9 / 10);
    return checked;
}

TEST(Screenshot, DebugViewShadowMask) {
    const ViewRun run = runView(DebugView::kMask);
    std::size_t black = 0;
    expectEachSample(run, "mask", [&](const Sample& s, std::uint8_t rgb[3]) {
        if (!s.eye.hit()) {
            std::memcpy(rgb, walkthrough::kBackground, 3);
            return;
        }
        const std::uint8_t v = s.mask(0);
        black += v == 0;
        rgb[0] = rgb[1] = rgb[2] = v;
    });
    EXPECT_GT(black, 10u) << "the box's shadow should cover some samples";
    expectMatchesGolden("debug_view_mask", run.shown);
}

TEST(Screenshot, DebugViewTriangleIds) {
    const ViewRun run = runView(DebugView::kTriangleId);
    expectEachSample(run, "triangle id", [](const Sample& s, std::uint8_t rgb[3]) {
        walkthrough::triangleIdColor(s.eye.hit() ? s.eye.triangle : kNoTriangle, rgb);
    });
    expectMatchesGolden("debug_view_triangle_ids", run.shown);
}

TEST(Screenshot, DebugViewDepth) {
    const ViewRun run = runView(DebugView::kDepth);
    // Background exactly; surfaces grey, never brighter farther away (grey falls with
    // log(1 + distance)). Pairs closer than 0.1% in distance are not ordered (float depth).
    std::vector<std::pair<double, int>> greys;  // reference distance, shown grey
    for (const Sample& s : run.samples) {
        if (s.eyeTie) continue;
        if (!s.eye.hit()) {
            EXPECT_TRUE(showsBackground(run.shown, s.pixel))
                << "pixel (" << s.pixel.x << ", " << s.pixel.y << ") should be background";
            continue;
        }
        const std::uint8_t* c = run.shown.pixel(s.pixel.x, s.pixel.y);
        EXPECT_TRUE(c[0] == c[1] && c[1] == c[2])
            << "pixel (" << s.pixel.x << ", " << s.pixel.y << ") is not grey";
        greys.emplace_back(s.eye.distance, c[0]);
    }
    ASSERT_GT(greys.size(), 200u);
    std::sort(greys.begin(), greys.end());
    std::size_t disordered = 0;
    int brightestFarther = 0;  // over samples farther than the current one by 0.1%
    for (std::size_t i = greys.size(), j = greys.size(); i-- > 0;) {
        while (j > 0 && greys[j - 1].first > greys[i].first * 1.001)
            brightestFarther = std::max(brightestFarther, greys[--j].second);
        disordered += brightestFarther > greys[i].second;
    }
    EXPECT_EQ(disordered, 0u) << "samples brighter than a nearer one";
    // The nearest sample is near white and the farthest near 40 (the range is the frame's).
    EXPECT_GE(greys.front().second, 240);
    EXPECT_LE(greys.back().second, 56);
    expectMatchesGolden("debug_view_depth", run.shown);
}

}  // namespace
}  // namespace gnomon::screenshot
