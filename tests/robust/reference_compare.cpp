#include "reference_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "brute_force_tracer.h"

namespace gnomon::testing {
namespace {

void expectTally(const Tally& t, const CompareLimits& limits) {
    std::printf("%s\n", t.summary().c_str());
    std::string detail;
    for (const std::string& b : t.beyond)
        detail += "\n  " + b;
    if (t.beyondTies > t.beyond.size()) detail += "\n  ...";
    EXPECT_EQ(t.beyondTies, 0u) << t.summary() << detail;
    EXPECT_LE(t.tieFraction(), limits.maxTieFraction) << t.summary();
}

void expectFramesAgree(const std::string& label, const reference::Frame& ref,
                       const ModuleFrame& module, std::span<const Light> lights,
                       const CompareLimits& limits) {
    Tally eye = compareEye(ref, module);
    eye.label = "[eye] " + label;
    expectTally(eye, limits);
    for (std::size_t l = 0; l < lights.size(); ++l) {
        Tally mask = compareMask(ref, module, l, lights[l]);
        mask.label = "[mask] " + label + " light " + std::to_string(l);
        expectTally(mask, limits);
    }
}

}  // namespace

ModuleFrame expectFrameMatchesReference(const std::string& label, const TriangleInput& triangles,
                                        const Camera& camera, std::span<const Light> lights,
                                        const Options& options, const CompareLimits& limits) {
    SerialScheduler serial;
    ModuleFrame module = renderWithModule(triangles, camera, lights, options, serial);
    EXPECT_TRUE(module.result.ok()) << label << ": " << module.result.message;
    if (!module.result.ok()) return module;
    const reference::Triangles tris = reference::toDouble(triangles);
    const reference::Frame ref = reference::renderFrame(tris, camera, lights);
    EXPECT_EQ(ref.eye.size(), std::size_t(camera.width) * camera.height)
        << label << ": the reference rejects the camera";
    if (ref.eye.size() != std::size_t(camera.width) * camera.height) return module;
    expectFramesAgree(label, ref, module, lights, limits);
    return module;
}

void expectPixelsMatchReference(const std::string& label, const TriangleInput& triangles,
                                const Camera& camera, std::span<const Light> lights,
                                const ModuleFrame& module, std::span<const std::uint32_t> pixels,
                                const CompareLimits& limits) {
    const std::optional<reference::PixelCamera> pc = reference::makePixelCamera(camera);
    ASSERT_TRUE(pc) << label << ": the reference rejects the camera";
    const reference::Triangles tris = reference::toDouble(triangles);
    const std::size_t n = pixels.size();
    const std::size_t imagePixels = std::size_t(camera.width) * camera.height;

    // The sampled pixels as a 1-row reference frame and module frame.
    reference::Frame ref;
    ref.camera = *pc;
    ref.camera.width = std::uint32_t(n);
    ref.camera.height = 1;
    std::vector<glm::dvec3> dirs(n);
    for (std::size_t k = 0; k < n; ++k)
        dirs[k] = pc->direction(pixels[k] % camera.width, pixels[k] / camera.width);
    ref.eye.resize(n);
    reference::traceEyeBatch(reference::OriginView(tris, pc->eye), tris, dirs, ref.eye);
    for (const Light& light : lights) {
        std::vector<reference::ShadowHit>& out = ref.shadows.emplace_back(n);
        if (light.type == LightType::kDirectional) {
            const reference::ParallelView fromLight(tris, glm::dvec3(light.direction),
                                                    reference::sceneScale(tris));
            reference::traceShadowBatch(fromLight, tris, light, pc->eye, ref.eye, out);
        } else {
            const reference::OriginView fromLight(tris, glm::dvec3(light.position));
            reference::traceShadowBatch(fromLight, tris, light, pc->eye, ref.eye, out);
        }
    }

    ModuleFrame sub;
    sub.ids.resize(n);
    sub.depth.resize(n);
    sub.masks.resize(lights.size() * n);
    for (std::size_t k = 0; k < n; ++k) {
        sub.ids[k] = module.ids[pixels[k]];
        sub.depth[k] = module.depth[pixels[k]];
        for (std::size_t l = 0; l < lights.size(); ++l)
            sub.masks[l * n + k] = module.masks[l * imagePixels + pixels[k]];
    }
    expectFramesAgree(label + " (" + std::to_string(n) + " sampled pixels)", ref, sub, lights,
                      limits);
}

std::vector<std::uint32_t> samplePixels(std::uint32_t width, std::uint32_t height,
                                        std::uint32_t tileSize, std::size_t randomCount) {
    std::vector<std::uint32_t> out;
    auto row = [&](std::uint32_t y) {
        if (y >= height) return;
        for (std::uint32_t x = 0; x < width; ++x)
            out.push_back(y * width + x);
    };
    auto column = [&](std::uint32_t x) {
        if (x >= width) return;
        for (std::uint32_t y = 0; y < height; ++y)
            out.push_back(y * width + x);
    };
    // The image border, and both sides of the tile boundary nearest the centre.
    const std::uint32_t ty = (height / 2) / tileSize * tileSize,
                        tx = (width / 2) / tileSize * tileSize;
    for (std::uint32_t y : {0u, height - 1, ty == 0 ? 0u : ty - 1, ty})
        row(y);
    for (std::uint32_t x : {0u, width - 1, tx == 0 ? 0u : tx - 1, tx})
        column(x);
    std::mt19937_64 rng(0x9e3779b97f4a7c15ull);
    std::uniform_int_distribution<std::uint64_t> pick(0, std::uint64_t(width) * height - 1);
    for (std::size_t i = 0; i < randomCount; ++i)
        out.push_back(std::uint32_t(pick(rng)));
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

}  // namespace gnomon::testing
