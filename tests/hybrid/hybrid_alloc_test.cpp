// A steady-state hybrid frame allocates nothing, alternating with full frames (they share the
// light grids and tile scratch), through the serial scheduler and the engine's job system.

#include <vector>

#include <gtest/gtest.h>

#include "gnomon/engine/job_system.h"
#include "gnomon/shadow_system.h"
#include "hybrid_frames.h"
#include "test_scenes.h"

#include "count_allocations.h"

namespace gnomon::testing {
namespace {

TEST(HybridFrame, SteadyStateMakesNoHeapAllocation) {
    if (!kCountsAllocations) GTEST_SKIP() << "sanitizer build: operator new not counted";
    const TestScene scene = generatedScene("blob");
    Camera camera = scene.views.front();
    camera.width = 203;  // not a multiple of the tile size
    camera.height = 117;
    SerialScheduler serial;
    engine::JobSystem jobs(2);
    for (TaskScheduler* scheduler :
         {static_cast<TaskScheduler*>(&serial), static_cast<TaskScheduler*>(&jobs)}) {
        ShadowSystem system;
        FullFrame full = renderFull(system, scene.input(), camera, scene.lights, *scheduler);
        ASSERT_TRUE(full.result.ok()) << full.result.message;
        const std::vector<glm::vec3> normals = geometricNormals(scene.input(), full.ids);
        HybridInput in = hybridInput(scene.input(), camera, scene.lights, full.depth, &normals);
        std::vector<std::uint8_t> masks(scene.lights.size() * camera.width * camera.height);
        FrameInput frame;
        frame.triangles = scene.input();
        frame.camera = camera;
        frame.lights = scene.lights;
        const FrameOutput fullOut{.color = full.color.data(),
                                  .depth = full.depth.data(),
                                  .masks = full.masks.data(),
                                  .triangleIds = full.ids.data()};
        const HybridOutput out{.masks = masks.data()};
        FrameStats stats;
        for (int i = 0; i < 2; ++i) {
            ASSERT_TRUE(system.renderShadowMasks(in, *scheduler, out, &stats).ok());
            ASSERT_TRUE(system.renderFrame(frame, *scheduler, fullOut, &stats).ok());
        }
        in.normals = {};  // normals derived from depth: the same buffers
        ASSERT_TRUE(system.renderShadowMasks(in, *scheduler, out, &stats).ok());

        AllocationCount::begin();
        for (int i = 0; i < 3; ++i) {
            in.normals = {};
            if (!system.renderShadowMasks(in, *scheduler, out, &stats).ok()) break;
            in.normals.data = normals.data();
            if (!system.renderShadowMasks(in, *scheduler, out, &stats).ok()) break;
            if (!system.renderFrame(frame, *scheduler, fullOut, &stats).ok()) break;
        }
        EXPECT_EQ(AllocationCount::end(), 0u)
            << (scheduler == &serial ? "serial scheduler" : "job system");
    }
}

}  // namespace
}  // namespace gnomon::testing
