// A steady-state frame allocates nothing: after the first frames have grown every grid,
// scratch and flattening buffer, frames of a scene whose triangle count does not grow make no
// heap allocation at all, in the engine's frame loop or the module (issue: frames without
// allocation). Counted by replacing the global operator new of this test binary.

#include <vector>

#include <gtest/gtest.h>

#include "asset_scenes.h"
#include "gnomon/engine/frame_loop.h"
#include "gnomon/engine/job_system.h"
#include "gnomon/engine/scene_loader.h"

#include "count_allocations.h"

namespace gnomon::testing {
namespace {

TEST(SteadyStateFrame, MakesNoHeapAllocation) {
    if (!kCountsAllocations) GTEST_SKIP() << "sanitizer build: operator new not counted";
    const std::filesystem::path path = sourcePath("assets/courtyard.glb");
    engine::LoadResult loaded = engine::loadScene(path);
    ASSERT_TRUE(loaded.ok) << loaded.error;

    for (const std::uint32_t threads : {1u, 2u, 8u}) {
        engine::JobSystem jobs(threads);
        engine::FrameLoop loop(loaded.scene, jobs);
        Camera camera;
        camera.eye = {5.5f, 2.4f, 15.5f};
        camera.target = {-1.0f, 1.8f, -12.0f};
        camera.width = 333;  // not a multiple of the tile size
        camera.height = 201;
        Light lights[2];
        lights[0].position = {1.0f, 5.4f, 0.5f};
        lights[1].type = LightType::kSpot;
        lights[1].position = {-15.0f, 5.0f, 15.0f};
        lights[1].direction = {1.0f, -0.6f, -1.0f};
        std::vector<std::uint8_t> color(camera.width * camera.height * 4);
        std::vector<std::uint8_t> masks(2 * camera.width * camera.height);
        std::vector<float> depth(camera.width * camera.height);
        FrameOutput out;
        out.color = color.data();
        out.masks = masks.data();
        out.depth = depth.data();
        engine::FrameTimings timings;
        // Something moves every frame, as in the walkthrough: the grids are rebuilt anyway.
        loop.onUpdate = [](engine::Scene& scene, double t) {
            if (!scene.nodes.empty()) scene.nodes.back().translation.y = float(0.1 * t);
        };
        for (int frame = 0; frame < 3; ++frame)
            ASSERT_TRUE(loop.runFrame(frame, camera, lights, out, timings).ok());

        AllocationCount::begin();
        for (int frame = 3; frame < 8; ++frame) {
            lights[0].position.x = 0.2f * float(frame);  // lights move too
            ASSERT_TRUE(loop.runFrame(frame, camera, lights, out, timings).ok());
        }
        EXPECT_EQ(AllocationCount::end(), 0u) << "at " << threads << " threads";
    }
}

}  // namespace
}  // namespace gnomon::testing
