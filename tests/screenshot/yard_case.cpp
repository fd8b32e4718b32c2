#include "yard_case.h"

#include <gtest/gtest.h>

namespace gnomon::screenshot {

YardRun runYardCase(const Yard& yard, std::span<const Light> lights, const Options& options,
                    std::span<const KnownPoint> known, std::uint32_t width, std::uint32_t height) {
    YardRun run;
    engine::Scene scene = yard.scene();
    const Camera camera = yardCamera(width, height);
    run.frame = traceFrame(scene, camera, lights, options);
    run.shown = present(run.frame);
    expectShowsTraced(run.shown, run.frame.color.data(), width, height);

    const reference::Triangles triangles = yard.triangles();
    const std::vector<Pixel> pixels = samplePixels(width, height, kSampleStride);
    const bool shadows = options.shadows != ShadowMode::kOff;
    expectTraceMatches(referenceSamples(triangles, camera, lights, pixels), run.frame,
                       shadows ? Occlusion::kTraced : Occlusion::kIgnored);
    for (const KnownPoint& k : known) {
        run.seen.push_back(locate(triangles, camera, lights, k));
        if (shadows) {
            expectKnownMasks(run.frame, run.seen.back(), k);
        } else {
            for (std::size_t l = 0; l < lights.size(); ++l) {
                EXPECT_EQ(int(run.frame.mask(l, run.seen.back().pixel.x, run.seen.back().pixel.y)),
                          255)
                    << k.what << ", light " << l
                    << ": with shadows off every facing surface is lit";
            }
        }
    }
    return run;
}

void expectBrighter(const YardRun& run, std::size_t lit, std::size_t dark, double factor) {
    if (run.shown.width == 0 || lit >= run.seen.size() || dark >= run.seen.size()) {
        ADD_FAILURE() << "nothing to compare";
        return;
    }
    const double a = luma(run.shown, run.at(lit)), b = luma(run.shown, run.at(dark));
    EXPECT_GT(a, factor * b) << "screenshot: point " << lit << " (luma " << a
                             << ") should be at least " << factor << " x point " << dark << " ("
                             << b << ")";
}

}  // namespace gnomon::screenshot
