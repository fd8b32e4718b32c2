// Test 4: the frame is bitwise identical whatever the worker count: colour, depth, masks and
// triangle ids for the serial scheduler and for the engine's job system at 1, 2 and 8 threads,
// over two frames (the second tone-maps with the first frame's range).

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "asset_scenes.h"
#include "gnomon/engine/job_system.h"
#include "gnomon/shadow_system.h"
#include "test_scenes.h"

namespace gnomon::testing {
namespace {

struct Frames {
    std::vector<std::uint8_t> color, masks;
    std::vector<float> depth;
    std::vector<std::uint32_t> ids;
};

Frames render(const TestScene& scene, const Camera& cam, const std::vector<Light>& lights,
              TaskScheduler& scheduler, int frames) {
    const std::size_t n = std::size_t(cam.width) * cam.height;
    Frames out;
    ShadowSystem system;
    FrameInput in;
    in.triangles = scene.input();
    in.camera = cam;
    in.lights = lights;
    for (int f = 0; f < frames; ++f) {
        const std::size_t c = out.color.size(), m = out.masks.size(), d = out.depth.size();
        out.color.resize(c + 4 * n, 0x5a);
        out.masks.resize(m + lights.size() * n, 0x5a);
        out.depth.resize(d + n, -7.0f);
        out.ids.resize(d + n, 0x5a5a5a5au);
        FrameOutput o;
        o.color = out.color.data() + c;
        o.masks = out.masks.data() + m;
        o.depth = out.depth.data() + d;
        o.triangleIds = out.ids.data() + d;
        const RenderResult r = system.renderFrame(in, scheduler, o);
        EXPECT_TRUE(r.ok()) << r.message;
    }
    return out;
}

template <class T>
void expectSameBytes(const std::vector<T>& a, const std::vector<T>& b, const char* what,
                     const std::string& who) {
    ASSERT_EQ(a.size(), b.size());
    if (std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0) return;
    std::size_t i = 0;
    while (std::memcmp(&a[i], &b[i], sizeof(T)) == 0)
        ++i;
    ADD_FAILURE() << what << " differs from the serial frame for " << who << " at element " << i;
}

void expectDeterministic(const TestScene& scene) {
    Camera cam = scene.views.front();
    cam.width = 320;  // 5 x 3.125 tiles of 64: partial tiles on both axes
    cam.height = 200;
    std::vector<Light> lights = {pointLight({0, 0, 0}), spotLight({0, 0, 0}, {0, -1, 0}, 60.0f)};
    for (const Light& l : scene.lights) {
        if (l.type == LightType::kPoint)
            lights[0] = l;
        else
            lights[1] = l;
    }
    SerialScheduler serial;
    const Frames ref = render(scene, cam, lights, serial, 2);
    // The comparison must be about something: lit and shadowed pixels are both there.
    std::size_t lit = 0, shadowed = 0;
    for (std::uint8_t m : ref.masks) {
        lit += m == 255;
        shadowed += m == 0;
    }
    std::printf("[determinism] %s %ux%u: %zu lit and %zu shadowed mask bytes over 2 frames\n",
                scene.name.c_str(), cam.width, cam.height, lit, shadowed);
    EXPECT_GT(lit, 1000u);
    EXPECT_GT(shadowed, 1000u);
    for (std::uint32_t threads : {1u, 2u, 8u}) {
        engine::JobSystem jobs(threads);
        ASSERT_EQ(jobs.workerCount(), threads);
        const Frames got = render(scene, cam, lights, jobs, 2);
        const std::string who = scene.name + " with " + std::to_string(threads) + " threads";
        expectSameBytes(ref.color, got.color, "color", who);
        expectSameBytes(ref.depth, got.depth, "depth", who);
        expectSameBytes(ref.masks, got.masks, "masks", who);
        expectSameBytes(ref.ids, got.ids, "triangle ids", who);
    }
}

TEST(Determinism, CourtyardSameBytesForAnyWorkerCount) {
    std::string why;
    const std::optional<TestScene> scene = courtyardScene(why);
    if (!scene) GTEST_SKIP() << why << " (the generated scenes below still run)";
    expectDeterministic(*scene);
}

TEST(Determinism, GeneratedScenesSameBytesForAnyWorkerCount) {
    for (const char* name : {"boxes", "room", "blob"})
        expectDeterministic(generatedScene(name));
}

}  // namespace
}  // namespace gnomon::testing
