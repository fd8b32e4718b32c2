// A steady-state frame allocates nothing: after the first frames have grown every grid,
// scratch and flattening buffer, frames of a scene whose triangle count does not grow make no
// heap allocation at all, in the engine's frame loop or the module (issue: frames without
// allocation). Counted by replacing the global operator new of this test binary.

#include <algorithm>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "asset_scenes.h"
#include "gnomon/engine/frame_loop.h"
#include "gnomon/engine/job_system.h"
#include "gnomon/engine/scene_loader.h"

#include "count_allocations.h"

namespace gnomon::testing {
namespace {

// A scene file of the repository, the view its frames are rendered from, how far its last node
// rises per second (the first light moves twice that along x per frame) and the first frame
// whose allocations are counted.
struct SteadyView {
    const char* asset;
    glm::vec3 eye, target;
    float fovDegrees;
    float motion;
    int firstCounted;
};
const SteadyView kCourtyard{
    "assets/courtyard.glb", {5.5f, 2.4f, 15.5f}, {-1.0f, 1.8f, -12.0f}, 60.0f, 0.1f, 3};

// What a run must show besides allocating nothing.
struct SteadyExpect {
    /// Each frame's light grid holds 16 or more references per triangle, so it is built and
    /// traced in distance order (grid/distance_order.h); `lights` is then one light.
    bool ordered = false;
    /// Each frame's eye grid lists its tiles nearest first (grid/eye_grid.cpp), which the small
    /// image's one-pixel-grown rectangles give.
    bool eyeOrdered = false;
    /// > 0: the first light's grid is built below this resolution in every counted frame
    /// (Options::adaptLightResolution: the coarser grid's buffers are reused as well).
    std::uint32_t adaptedBelow = 0;
    /// > 0: the first light's grid is built above this resolution in some counted frame
    /// (refined: small triangles).
    std::uint32_t refinedAbove = 0;
    /// The loader's closure (kForceOpen: every mesh two-sided).
    engine::ClosureOverride closure = engine::ClosureOverride::kAuto;
    SteadyView view = kCourtyard;
};

// Frames view.firstCounted to 7 (3-7 of the courtyard) with `lights`, at 1, 2 and 8 threads,
// must not allocate, and show what `expect` asks.
void expectNoSteadyStateAllocation(std::vector<Light> lights, const Options& options,
                                   const SteadyExpect& expect = {}) {
    const SteadyView& view = expect.view;
    const std::filesystem::path path = sourcePath(view.asset);
    engine::LoadOptions load;
    load.closure = expect.closure;
    engine::LoadResult loaded = engine::loadScene(path, load);
    ASSERT_TRUE(loaded.ok) << loaded.error;

    for (const std::uint32_t threads : {1u, 2u, 8u}) {
        engine::JobSystem jobs(threads);
        engine::FrameLoop loop(loaded.scene, jobs, options);
        Camera camera;
        camera.eye = view.eye;
        camera.target = view.target;
        camera.fovYDegrees = view.fovDegrees;
        camera.width = expect.eyeOrdered ? 160 : 333;  // not a multiple of the tile size
        camera.height = expect.eyeOrdered ? 100 : 201;
        std::vector<std::uint8_t> color(camera.width * camera.height * 4);
        std::vector<std::uint8_t> masks(lights.size() * camera.width * camera.height);
        std::vector<float> depth(camera.width * camera.height);
        FrameOutput out;
        out.color = color.data();
        out.masks = masks.data();
        out.depth = depth.data();
        engine::FrameTimings timings;
        // Something moves every frame, as in the walkthrough: the grids are rebuilt anyway.
        loop.onUpdate = [&view](engine::Scene& scene, double t) {
            if (!scene.nodes.empty()) scene.nodes.back().translation.y = float(view.motion * t);
        };
        for (int frame = 0; frame < view.firstCounted; ++frame)
            ASSERT_TRUE(loop.runFrame(frame, camera, lights, out, timings).ok());

        AllocationCount::begin();
        std::uint64_t fewestRefs = ~std::uint64_t(0);
        bool lightAlwaysOrdered = true;
        bool eyeAlwaysOrdered = true;
        std::uint32_t finest = 0;
        for (int frame = view.firstCounted; frame < 8; ++frame) {
            lights[0].position.x = 2.0f * view.motion * float(frame);  // lights move too
            lights[0].direction.x = 0.3f + 0.01f * float(frame);
            ASSERT_TRUE(loop.runFrame(frame, camera, lights, out, timings).ok());
            fewestRefs = std::min(fewestRefs, timings.module.lightTriangleRefs);
            // Traced through a grid (resolution > 0) and ordered, every light of every frame.
            lightAlwaysOrdered &= !timings.module.lights.empty();
            for (const LightStats& l : timings.module.lights)
                lightAlwaysOrdered &= l.resolution > 0 && l.distanceOrdered;
            eyeAlwaysOrdered &= timings.module.eyeDepthOrdered;
            if (!timings.module.lights.empty())
                finest = std::max(finest, timings.module.lights[0].resolution);
        }
        EXPECT_EQ(AllocationCount::end(), 0u) << "at " << threads << " threads";
        if (expect.ordered) {
            EXPECT_TRUE(lightAlwaysOrdered) << "the light's grid should be distance-ordered";
        }
        if (expect.eyeOrdered) {
            EXPECT_TRUE(eyeAlwaysOrdered) << "the eye grid should be depth-ordered";
        }
        if (expect.adaptedBelow > 0) {
            EXPECT_GT(finest, 0u);
            EXPECT_LT(finest, expect.adaptedBelow)
                << "the light's grid should have been built coarser";
        }
        if (expect.refinedAbove > 0) {
            EXPECT_GT(finest, expect.refinedAbove)
                << "the light's grid should have been built finer";
        }
        std::printf("[steady state] %u threads: %.1f light references per triangle\n", threads,
                    double(fewestRefs) / double(loop.triangleCount()));
    }
}

TEST(SteadyStateFrame, MakesNoHeapAllocation) {
    if (!kCountsAllocations) GTEST_SKIP() << "sanitizer build: operator new not counted";
    std::vector<Light> lights(2);
    lights[0].position = {1.0f, 5.4f, 0.5f};
    lights[1].type = LightType::kSpot;
    lights[1].position = {-15.0f, 5.0f, 15.0f};
    lights[1].direction = {1.0f, -0.6f, -1.0f};
    expectNoSteadyStateAllocation(lights, Options{});
}

// Fine grids hold many references per triangle, so the point light's cube and the sun's grid
// take the distance order, whose buffers must be reused as well.
TEST(SteadyStateFrame, MakesNoHeapAllocationWithDistanceOrderedGrids) {
    if (!kCountsAllocations) GTEST_SKIP() << "sanitizer build: operator new not counted";
    Options options;
    options.adaptLightResolution = false;  // an adapted cube would drop below the order's 16
    options.cubeFaceResolution = 400;
    options.directionalResolution = 1024;
    std::vector<Light> point(1), sun(1);
    point[0].position = {1.0f, 5.4f, 0.5f};
    sun[0].type = LightType::kDirectional;
    sun[0].direction = {0.3f, -1.0f, 0.2f};
    expectNoSteadyStateAllocation(point, options, {.ordered = true});
    expectNoSteadyStateAllocation(sun, options, {.ordered = true});
}

// With every mesh two-sided, a distance-ordered cube keeps its cells' nearest triangles and
// their plane bounds (LightGrid::boundCells), whose buffers must be reused as well.
TEST(SteadyStateFrame, MakesNoHeapAllocationWhenTheCellsKeepTheirNearestTriangles) {
    if (!kCountsAllocations) GTEST_SKIP() << "sanitizer build: operator new not counted";
    Options options;
    options.adaptLightResolution = false;
    options.cubeFaceResolution = 400;
    std::vector<Light> point(1);
    point[0].position = {1.0f, 5.4f, 0.5f};
    expectNoSteadyStateAllocation(
        point, options, {.ordered = true, .closure = engine::ClosureOverride::kForceOpen});
}

// A cube asked for at 400 cells per face is built coarser after the first frame (the
// courtyard's triangles then cover ~80 cells each); the lights move every frame, so its
// resolution may move too, and still nothing is allocated.
TEST(SteadyStateFrame, MakesNoHeapAllocationWhileTheCubeResolutionAdapts) {
    if (!kCountsAllocations) GTEST_SKIP() << "sanitizer build: operator new not counted";
    Options options;
    options.cubeFaceResolution = 400;
    std::vector<Light> point(1);
    point[0].position = {1.0f, 5.4f, 0.5f};
    expectNoSteadyStateAllocation(point, options, {.adaptedBelow = 400});
}

// The bunny's small triangles get a finer cube than the 150 cells asked for, climbing over the
// frames (150, 233, then 300); the grid takes the room of its finest build when it first
// refines, in the second frame, so the rest of the climb allocates nothing. Counted from the
// third frame, as the engine fills the second of its two triangle buffers in the second.
// (Without that room frames 3-8 allocated.)
TEST(SteadyStateFrame, MakesNoHeapAllocationWhileTheCubeIsRefined) {
    if (!kCountsAllocations) GTEST_SKIP() << "sanitizer build: operator new not counted";
    const SteadyView bunny{"tests/data/stanford_bunny/bunny.glb",
                           {-0.0168f, 0.12f, 0.4f},
                           {-0.0168f, 0.11f, -0.0015f},
                           35.0f,
                           0.002f,
                           2};
    std::vector<Light> point(1);
    point[0].position = {0.3f, 0.5f, 0.5f};
    expectNoSteadyStateAllocation(point, Options{}, {.refinedAbove = 150, .view = bunny});
}

// The eye grid's distance order and the tile pass's culling reuse their buffers too.
TEST(SteadyStateFrame, MakesNoHeapAllocationWithADepthOrderedEyeGrid) {
    if (!kCountsAllocations) GTEST_SKIP() << "sanitizer build: operator new not counted";
    std::vector<Light> lights(1);
    lights[0].position = {1.0f, 5.4f, 0.5f};
    expectNoSteadyStateAllocation(lights, Options{}, {.eyeOrdered = true});
}

}  // namespace
}  // namespace gnomon::testing
