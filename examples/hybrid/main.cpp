// gnomon-hybrid-example: Gnomon's hybrid mode in an OpenGL renderer. The courtyard is
// rasterized with OpenGL (OSMesa, headless), Gnomon traces the shadow rays of that depth
// buffer and returns one mask per light, a shading pass lights the scene with the masks, and
// the masks are measured against the full Gnomon frame of the same view.
//
//   gnomon-hybrid-example [--scene F] [--width W] [--height H] [--near N] [--far F]
//                         [--threads T] [--out hybrid.png] [--out-gnomon gnomon.png]

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "hybrid_example.h"

namespace {

using gnomon::example::ExampleOptions;
using gnomon::example::MaskAgreement;

bool parseNumber(const char* flag, const char* text, double lo, double& out) {
    char* end = nullptr;
    out = std::strtod(text, &end);
    if (end == text || *end != '\0' || !(out >= lo)) {
        std::fprintf(stderr, "gnomon-hybrid-example: %s %s: expected a number >= %g\n", flag, text,
                     lo);
        return false;
    }
    return true;
}

void printAgreement(const char* what, const MaskAgreement& a) {
    std::printf(
        "masks, %s: %.4f%% of %llu surface pixel-light pairs disagree; %.4f%% of the %llu "
        "outside a one-pixel band around mask edges, depth discontinuities and creases (%llu "
        "of them shadowed where the full frame is lit)\n",
        what, 100.0 * a.share(), static_cast<unsigned long long>(a.surfacePairs),
        100.0 * a.shareAway(), static_cast<unsigned long long>(a.awayPairs),
        static_cast<unsigned long long>(a.darkerAway));
}

}  // namespace

int main(int argc, char** argv) {
    ExampleOptions o;
    o.scene = "assets/courtyard.glb";
#ifdef GNOMON_SOURCE_DIR
    if (!std::filesystem::exists(o.scene)) o.scene = GNOMON_SOURCE_DIR "/assets/courtyard.glb";
#endif
    for (int i = 1; i < argc; ++i) {
        const char* flag = argv[i];
        if (i + 1 >= argc) {
            std::fprintf(stderr, "gnomon-hybrid-example: %s needs a value\n", flag);
            return 2;
        }
        const char* value = argv[++i];
        double v = 0.0;
        if (!std::strcmp(flag, "--scene")) {
            o.scene = value;
        } else if (!std::strcmp(flag, "--out")) {
            o.hybridPng = value;
        } else if (!std::strcmp(flag, "--out-gnomon")) {
            o.gnomonPng = value;
        } else if (!std::strcmp(flag, "--width") || !std::strcmp(flag, "--height") ||
                   !std::strcmp(flag, "--threads")) {
            if (!parseNumber(flag, value, 0.0, v) || v != std::floor(v) || v > 16384.0) {
                std::fprintf(stderr, "gnomon-hybrid-example: %s %s: expected an integer\n", flag,
                             value);
                return 2;
            }
            (flag[2] == 'w'   ? o.width
             : flag[2] == 'h' ? o.height
                              : o.threads) = static_cast<std::uint32_t>(v);
        } else if (!std::strcmp(flag, "--near") || !std::strcmp(flag, "--far")) {
            if (!parseNumber(flag, value, 0.0, v)) return 2;
            (flag[2] == 'n' ? o.nearPlane : o.farPlane) = static_cast<float>(v);
        } else {
            std::fprintf(stderr, "gnomon-hybrid-example: unknown flag %s\n", flag);
            return 2;
        }
    }
    if (o.width == 0 || o.height == 0) {
        std::fprintf(stderr, "gnomon-hybrid-example: --width and --height must be >= 1\n");
        return 2;
    }
    if (!(o.nearPlane > 0.0f && o.farPlane > o.nearPlane)) {
        std::fprintf(stderr, "gnomon-hybrid-example: --near and --far need 0 < near < far\n");
        return 2;
    }

    const gnomon::example::ExampleResult r = gnomon::example::runHybridExample(o);
    if (!r.error.empty()) {
        std::fprintf(stderr, "gnomon-hybrid-example: %s\n", r.error.c_str());
        return 1;
    }
    std::printf("renderer: %s\n", r.renderer.c_str());
    std::printf("scene: %s, %zu triangles, %u x %u, %zu lights, near %g, far %g\n",
                o.scene.string().c_str(), r.triangles, o.width, o.height, r.lights.size(),
                double(o.nearPlane), double(o.farPlane));
    if (!r.hybridMessage.empty()) std::printf("hybrid frame: %s\n", r.hybridMessage.c_str());
    const gnomon::example::DepthPrecision& d = r.depth;
    std::printf(
        "OpenGL depth against the exact plane depth: max %.2f ulps; %.3f%% within half an ulp, "
        "%.3f%% within one, %llu of %llu beyond 4.5\n",
        d.maxUlps, d.samples ? 100.0 * double(d.withinHalfUlp) / double(d.samples) : 0.0,
        d.samples ? 100.0 * double(d.withinOneUlp) / double(d.samples) : 0.0,
        static_cast<unsigned long long>(d.beyondFourUlps),
        static_cast<unsigned long long>(d.samples));
    printAgreement("engine normals", r.engineNormals);
    printAgreement("normals from depth", r.derivedNormals);
    std::printf("coverage: %.4f%% of pixel-light pairs are surface in one rasterization only\n",
                r.engineNormals.surfacePairs
                    ? 100.0 * double(r.engineNormals.coverage) /
                          double(r.engineNormals.surfacePairs + r.engineNormals.coverage)
                    : 0.0);
    std::printf(
        "hybrid frame %.1f ms (build %.1f, depth read %.1f, shadow rays %.1f); full "
        "frame %.1f ms\n",
        r.hybridStats.totalMs, r.hybridStats.buildMs, r.hybridStats.eyeMs, r.hybridStats.shadowMs,
        r.fullStats.totalMs);
    if (!o.hybridPng.empty()) std::printf("wrote %s\n", o.hybridPng.string().c_str());
    if (!o.gnomonPng.empty()) std::printf("wrote %s\n", o.gnomonPng.string().c_str());
    return 0;
}
