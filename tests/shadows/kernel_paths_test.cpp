// Every SIMD path of the kernels against the scalar reference path: the lanes perform the
// scalar code's IEEE operations in the same order, so images, depths, masks and triangle ids
// must be identical byte for byte (a wider path that differed would be a kernel bug, not
// rounding). Paths this CPU cannot run fall back and are reported as skipped.

#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gnomon/shadow_system.h"
#include "test_scenes.h"

namespace gnomon::testing {
namespace {

struct Frame {
    std::vector<std::uint8_t> color, masks;
    std::vector<float> depth;
    std::vector<std::uint32_t> ids;
    std::string path;
};

Frame render(const TestScene& scene, Camera camera, SimdPath simd, std::uint32_t tileSize) {
    camera.width = 203;  // not a multiple of any tile size or lane count
    camera.height = 117;
    Options options;
    options.simd = simd;
    options.eyeTileSize = tileSize;
    ShadowSystem system(options);
    const std::size_t pixels = std::size_t(camera.width) * camera.height;
    Frame f;
    f.color.resize(4 * pixels);
    f.masks.resize(scene.lights.size() * pixels);
    f.depth.resize(pixels);
    f.ids.resize(pixels);
    FrameOutput out{f.color.data(), f.depth.data(), f.masks.data(), f.ids.data()};
    FrameInput in{scene.input(), camera, scene.lights, {}};
    SerialScheduler serial;
    FrameStats stats;
    EXPECT_TRUE(system.renderFrame(in, serial, out, &stats).ok());
    f.path = stats.kernelPath;
    return f;
}

TEST(KernelPaths, EverySimdPathMatchesScalarBitForBit) {
    const struct {
        SimdPath path;
        const char* name;
    } paths[] = {
        {SimdPath::kSse2, "sse2"}, {SimdPath::kAvx2, "avx2"}, {SimdPath::kAvx512, "avx512"}};
    int compared = 0;
    for (const std::string& name : generatedSceneNames()) {
        const TestScene scene = generatedScene(name);
        for (const Camera& camera : scene.views) {
            for (const std::uint32_t tile : {13u, 64u}) {
                const Frame ref = render(scene, camera, SimdPath::kScalar, tile);
                ASSERT_EQ(ref.path, "scalar");
                for (const auto& p : paths) {
                    const Frame got = render(scene, camera, p.path, tile);
                    if (got.path != p.name) continue;  // not on this CPU
                    ++compared;
                    const std::string where = name + " tile " + std::to_string(tile) + " " + p.name;
                    EXPECT_EQ(got.ids, ref.ids) << where;
                    EXPECT_EQ(0, std::memcmp(got.depth.data(), ref.depth.data(),
                                             ref.depth.size() * sizeof(float)))
                        << where;
                    EXPECT_EQ(got.masks, ref.masks) << where;
                    EXPECT_EQ(got.color, ref.color) << where;
                }
            }
        }
    }
    if (compared == 0) GTEST_SKIP() << "this CPU runs no SIMD path";
    std::printf("[kernels] %d frames compared with the scalar path\n", compared);
}

}  // namespace
}  // namespace gnomon::testing
