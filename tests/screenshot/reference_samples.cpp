#include "reference_samples.h"

#include <algorithm>
#include <sstream>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "tie_policy.h"

namespace gnomon::screenshot {
namespace {

constexpr std::size_t kReported = 8;
// A located point's ray must hit within this many pixel footprints of it (the footprint on
// the surface: distance x pixel angle / |cos|); the nearest pixel centre is within 0.71.
constexpr double kLocateFootprints = 1.0;

// Through a stream: GCC 12 misreports string concatenation here (-Wrestrict).
std::string at(const Pixel& p) {
    std::ostringstream s;
    s << "(" << p.x << ", " << p.y << ")";
    return s.str();
}

}  // namespace

std::vector<Pixel> samplePixels(std::uint32_t width, std::uint32_t height, std::uint32_t stride) {
    std::vector<Pixel> pixels;
    stride = std::max<std::uint32_t>(stride, 1);
    for (std::uint32_t y = stride / 2; y < height; y += stride)
        for (std::uint32_t x = stride / 2; x < width; x += stride)
            pixels.push_back({x, y});
    for (std::uint32_t x = 0; x < width; x += stride)
        pixels.push_back({x, height - 1});
    for (std::uint32_t y = 0; y + 1 < height; y += stride)
        pixels.push_back({width - 1, y});
    return pixels;
}

std::vector<Sample> referenceSamples(const reference::Triangles& triangles, const Camera& camera,
                                     std::span<const Light> lights, std::span<const Pixel> pixels) {
    std::vector<Sample> samples(pixels.size());
    const std::optional<reference::PixelCamera> pc = reference::makePixelCamera(camera);
    EXPECT_TRUE(pc.has_value()) << "degenerate camera";
    if (!pc) return {};
    std::vector<glm::dvec3> dirs(pixels.size());
    std::vector<reference::EyeHit> hits(pixels.size());
    for (std::size_t i = 0; i < pixels.size(); ++i)
        dirs[i] = pc->direction(pixels[i].x, pixels[i].y);
    const reference::OriginView fromEye(triangles, pc->eye);
    reference::traceEyeBatch(fromEye, triangles, dirs, hits);
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        samples[i].pixel = pixels[i];
        samples[i].eye = hits[i];
        samples[i].eyeTie = testing::isEyeTie(hits[i]);
    }
    std::vector<reference::ShadowHit> shadows(pixels.size());
    for (const Light& light : lights) {
        if (light.type == LightType::kDirectional) {
            const reference::ParallelView fromLight(triangles, glm::dvec3(light.direction),
                                                    reference::sceneScale(triangles));
            reference::traceShadowBatch(fromLight, triangles, light, pc->eye, hits, shadows);
        } else {
            const reference::OriginView fromLight(triangles, glm::dvec3(light.position));
            reference::traceShadowBatch(fromLight, triangles, light, pc->eye, hits, shadows);
        }
        for (std::size_t i = 0; i < pixels.size(); ++i) {
            samples[i].shadows.push_back(shadows[i]);
            samples[i].shadowTie.push_back(
                hits[i].hit() && testing::isShadowTie(hits[i], shadows[i], pc->eye, light));
        }
    }
    return samples;
}

void expectTraceMatches(const std::vector<Sample>& samples, const TracedFrame& frame,
                        Occlusion occlusion) {
    const std::size_t lights = frame.masks.size() / (std::size_t(frame.width) * frame.height);
    std::size_t compared = 0, ties = 0, lit = 0, shadowed = 0, background = 0, wrong = 0;
    std::ostringstream first;
    for (const Sample& s : samples) {
        if (s.eyeTie) {
            ++ties;
            continue;
        }
        ++compared;
        const std::size_t i = frame.index(s.pixel.x, s.pixel.y);
        if (frame.ids[i] != s.eye.triangle) {
            if (++wrong <= kReported) {
                first << "\n  pixel " << at(s.pixel) << ": module sees triangle " << frame.ids[i]
                      << ", reference " << s.eye.triangle;
            }
            continue;
        }
        background += !s.eye.hit();
        for (std::size_t l = 0; l < lights; ++l) {
            if (s.shadowTie[l]) {
                ++ties;
                continue;
            }
            const std::uint8_t want =
                occlusion == Occlusion::kTraced ? s.mask(l) : s.unoccludedMask(l);
            const std::uint8_t got = frame.mask(l, s.pixel.x, s.pixel.y);
            lit += want == 255;
            shadowed += want == 0;
            if (got == want) continue;
            if (++wrong <= kReported) {
                first << "\n  pixel " << at(s.pixel) << " light " << l << ": module mask "
                      << int(got) << ", reference " << int(want);
            }
        }
    }
    EXPECT_EQ(wrong, 0u) << wrong << " of " << compared << " sampled pixels disagree with the "
                         << "reference (" << ties << " ties left out):" << first.str();
    // Ties are rare (tie_policy.h measures under 1%); many would make the check hollow.
    EXPECT_LE(ties, samples.size() / 20 + 1) << "too many reference ties";
    EXPECT_GT(lit, 0u) << "no lit sample";
    if (occlusion == Occlusion::kTraced) {
        EXPECT_GT(shadowed, 0u) << "no shadowed sample";
    }
    EXPECT_GT(background, 0u) << "no background sample";
}

void expectShowsTraced(const Image& shown, const std::uint8_t* traced, std::uint32_t width,
                       std::uint32_t height) {
    ASSERT_EQ(shown.width, width);
    ASSERT_EQ(shown.height, height);
    std::size_t differing = 0;
    for (std::size_t i = 0; i < shown.rgba.size(); ++i)
        differing += shown.rgba[i] != traced[i];
    EXPECT_EQ(differing, 0u) << "the presenter changed " << differing << " bytes of the image";
}

SeenPoint locate(const reference::Triangles& triangles, const Camera& camera,
                 std::span<const Light> lights, const KnownPoint& known) {
    SeenPoint seen;
    const std::optional<Pixel> pixel = pixelOf(camera, known.point);
    EXPECT_TRUE(pixel.has_value()) << known.what << " is not in view";
    if (!pixel) return seen;
    seen.pixel = *pixel;
    const Pixel one[1] = {*pixel};
    seen.reference = referenceSamples(triangles, camera, lights, one).front();
    const Sample& s = seen.reference;
    EXPECT_TRUE(s.eye.hit() && !s.eyeTie) << known.what << " at pixel " << at(seen.pixel);
    if (!s.eye.hit()) return seen;
    const std::optional<reference::PixelCamera> pc = reference::makePixelCamera(camera);
    const double footprint = s.eye.distance * pc->pixelSize / std::max(s.eye.grazing, 0.1);
    EXPECT_LT(glm::length(s.eye.point - glm::dvec3(known.point)), kLocateFootprints * footprint)
        << known.what << ": pixel " << at(seen.pixel) << " sees (" << s.eye.point.x << ", "
        << s.eye.point.y << ", " << s.eye.point.z << ") instead";
    EXPECT_EQ(known.lit.size(), lights.size()) << known.what;
    for (std::size_t l = 0; l < std::min(known.lit.size(), lights.size()); ++l) {
        EXPECT_FALSE(s.shadowTie[l]) << known.what << ", light " << l << ": a tie";
        EXPECT_EQ(s.mask(l) == 255, bool(known.lit[l]))
            << known.what << ", light " << l << ": the hand geometry says "
            << (known.lit[l] ? "lit" : "shadowed") << ", the reference does not";
    }
    return seen;
}

void expectKnownMasks(const TracedFrame& frame, const SeenPoint& seen, const KnownPoint& known) {
    for (std::size_t l = 0; l < known.lit.size(); ++l) {
        EXPECT_EQ(int(frame.mask(l, seen.pixel.x, seen.pixel.y)), known.lit[l] ? 255 : 0)
            << known.what << " at pixel " << at(seen.pixel) << ", light " << l;
    }
}

double luma(const Image& image, const Pixel& p) {
    const std::uint8_t* c = image.pixel(p.x, p.y);
    return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
}

}  // namespace gnomon::screenshot
