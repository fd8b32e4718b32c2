// examples/hybrid in-process, headless: the courtyard rasterized by OpenGL (llvmpipe through
// OSMesa), its depth and normals given to renderShadowMasks, against the full Gnomon frame of
// the same view.
//
// The two rasterizers decide coverage differently: OpenGL's fill rule and its depth
// interpolation in window space against Gnomon's edge functions and plane distances in world
// space. Where a pixel centre lies within rounding of a triangle edge, they may see different
// triangles (a silhouette: another surface; an interior edge: the neighbour, same plane) and
// at alpha-tested leaves, texels apart. Disagreements therefore concentrate in a one-pixel band
// around mask edges, depth discontinuities and creases; away from it the masks should agree
// but for the rare point whose larger offset (OpenGL depth is far less precise than Gnomon's
// barycentric hit) lifts it past an occluder it touches.

#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "hybrid_example.h"

namespace gnomon::example {
namespace {

// Measured at 240 x 150 on llvmpipe (Mesa 22.3.6): 0.048% of the surface pixel-light pairs
// overall, none away from the band (at 1920 x 1200: 0.041%, 0.0002%).
constexpr double kMaxShare = 0.005, kMaxShareAway = 0.001;
// Normals from depth tilt at creases and across the facets of tessellated curves: measured
// 0.84%, none away from the band.
constexpr double kMaxDerivedShare = 0.03, kMaxDerivedShareAway = 0.005;

TEST(HybridExample, OpenGlDepthGivesTheFullFramesMasks) {
    ExampleOptions o;
    o.scene = std::filesystem::path(GNOMON_SOURCE_DIR) / "assets/courtyard.glb";
    o.width = 240;
    o.height = 150;
    o.threads = 2;
    const ExampleResult r = runHybridExample(o);
    ASSERT_TRUE(r.error.empty()) << r.error;
    std::printf("%s\n", r.renderer.c_str());
    std::printf("depth: max %.2f ulps, %llu of %llu within half an ulp, %llu beyond 4.5\n",
                r.depth.maxUlps, static_cast<unsigned long long>(r.depth.withinHalfUlp),
                static_cast<unsigned long long>(r.depth.samples),
                static_cast<unsigned long long>(r.depth.beyondFourUlps));
    const auto print = [](const char* what, const MaskAgreement& a) {
        std::printf(
            "%s: %.4f%% of %llu disagree, %.4f%% of %llu away from the band, coverage "
            "%llu\n",
            what, 100.0 * a.share(), static_cast<unsigned long long>(a.surfacePairs),
            100.0 * a.shareAway(), static_cast<unsigned long long>(a.awayPairs),
            static_cast<unsigned long long>(a.coverage));
    };
    print("engine normals", r.engineNormals);
    print("normals from depth", r.derivedNormals);

    // The reconstruction bound allows the producer 4 ulps of the stored depth beyond its final
    // rounding (shadows/src/geometry/depth_unproject.h); llvmpipe stays within that (measured:
    // at most 3.0 ulps here, 3.9 at 1920 x 1200).
    EXPECT_GT(r.depth.samples, 240u * 150u / 2u);
    EXPECT_EQ(r.depth.beyondFourUlps, 0u);
    EXPECT_TRUE(r.hybridMessage.empty()) << r.hybridMessage;
    EXPECT_EQ(r.lights.size(), 3u);
    // Most of the view is surface, and most of that away from the band: the bounds mean something.
    EXPECT_GT(r.engineNormals.surfacePairs, 3u * 240u * 150u / 2u);
    EXPECT_GT(r.engineNormals.awayPairs, r.engineNormals.surfacePairs / 2);
    EXPECT_LE(r.engineNormals.share(), kMaxShare);
    EXPECT_LE(r.engineNormals.shareAway(), kMaxShareAway);
    EXPECT_LE(r.derivedNormals.share(), kMaxDerivedShare);
    EXPECT_LE(r.derivedNormals.shareAway(), kMaxDerivedShareAway);
}

}  // namespace
}  // namespace gnomon::example
