// The grids of the traced point, spot and directional lights, shared by full frames
// (frame/shadow_system.cpp) and hybrid frames (frame/hybrid_frame.cpp).

#include <chrono>
#include <string>

#include "frame/shadow_system_impl.h"

namespace gnomon::detail {
namespace {

using Clock = std::chrono::steady_clock;

LightStats::Cost statsCost(LightCost c) {
    return c == LightCost::kTraced       ? LightStats::Cost::kTraced
           : c == LightCost::kUnshadowed ? LightStats::Cost::kUnshadowed
                                         : LightStats::Cost::kCulled;
}

}  // namespace

RenderResult ShadowSystemImpl::buildLightGrids(const TriangleInput& triangles,
                                               std::span<const Light> lights, const Box& receivers,
                                               float receiverScale, TaskScheduler& scheduler) {
    const std::size_t lightCount = lights.size();
    // Grids are assigned and grown first: nothing is resized while builds run.
    lightGridsUsed_ = sunGridsUsed_ = 0;
    lightStats_.resize(lightCount);
    tracedLights_.clear();
    for (std::size_t i = 0; i < lightCount; ++i) {
        LightPlan& plan = plans_[i];
        lightStats_[i] = LightStats{};
        lightStats_[i].cost = statsCost(plan.cost);
        if (plan.cost != LightCost::kTraced || plan.soft) continue;
        plan.grid = lights[i].type == LightType::kDirectional ? std::uint32_t(sunGridsUsed_++)
                                                              : std::uint32_t(lightGridsUsed_++);
        tracedLights_.push_back(std::uint32_t(i));
    }
    if (sunGrids_.size() < sunGridsUsed_) sunGrids_.resize(sunGridsUsed_);
    if (lightGrids_.size() < lightGridsUsed_) lightGrids_.resize(lightGridsUsed_);
    if (gridBuilt_.size() < lightCount) gridBuilt_.resize(lightCount);
    if (plannedResolution_.size() < lightCount) plannedResolution_.resize(lightCount);

    // Built concurrently: each build is itself a parallelFor, run nested inside the outer one,
    // so the serial steps of one grid overlap the parallel steps of the others.
    const std::uint64_t budget = options.maxGridReferences;
    scheduler.parallelFor(
        tracedLights_.size(), 1, [&](std::size_t b, std::size_t e, std::uint32_t) {
            for (std::size_t k = b; k < e; ++k) {
                const std::uint32_t i = tracedLights_[k];
                const Light& l = lights[i];
                LightStats& ls = lightStats_[i];
                const Clock::time_point start = Clock::now();
                if (l.type == LightType::kDirectional) {
                    DirectionalGrid& g = sunGrids_[plans_[i].grid];
                    gridBuilt_[i] = g.build(triangles, l, receivers, options.directionalResolution,
                                            scheduler, budget, &gridKernels_);
                    plannedResolution_[i] = options.directionalResolution;
                    ls.cells = g.cellCount();
                    ls.resolution = g.resolution();
                    ls.triangleRefs = g.references();
                    ls.triangles = g.insertedTriangles();
                    ls.distanceOrdered = g.distanceOrdered();
                    ls.gridBytes = g.memoryBytes();
                } else {
                    LightGrid& g = lightGrids_[plans_[i].grid];
                    const Box blockers = blockerBounds(receivers, receiverScale, l.position);
                    gridBuilt_[i] = g.build(triangles, l,
                                            l.type == LightType::kPoint ? options.cubeFaceResolution
                                                                        : options.spotResolution,
                                            scheduler, budget, &gridKernels_,
                                            options.adaptLightResolution, &blockers);
                    plannedResolution_[i] = g.plannedResolution();
                    ls.cells = g.faceCount() * g.cellsPerFace();
                    ls.resolution = g.resolution();
                    ls.triangleRefs = g.references();
                    ls.triangles = g.insertedTriangles();
                    ls.distanceOrdered = g.distanceOrdered();
                    ls.gridBytes = g.memoryBytes();
                }
                ls.buildMs =
                    std::chrono::duration<double, std::milli>(Clock::now() - start).count();
            }
        });

    // Notes and errors are written here, after the builds: strings only when there is news.
    RenderResult result;
    for (const std::uint32_t i : tracedLights_) {
        const std::uint32_t planned = plannedResolution_[i];
        const std::string name = "lights[" + std::to_string(i) + "]";
        if (!gridBuilt_[i])
            return {Status::kOutOfMemory, name + ": its shadow grid would hold " +
                                              std::to_string(lightStats_[i].triangleRefs) +
                                              " triangle references even at resolution 1, over "
                                              "options.maxGridReferences (" +
                                              std::to_string(budget) + ")"};
        if (lightStats_[i].resolution < planned)
            result.message +=
                std::string(result.message.empty() ? "" : "; ") + name +
                ": shadow grid resolution reduced from " + std::to_string(planned) + " to " +
                std::to_string(lightStats_[i].resolution) +
                " to keep its triangle references within options.maxGridReferences (" +
                std::to_string(budget) + ")";
    }
    return result;
}

void ShadowSystemImpl::addLightGridStats(FrameStats& st) const {
    for (std::size_t i = 0; i < lightGrids_.size(); ++i) {
        if (i < lightGridsUsed_) st.lightTriangleRefs += lightGrids_[i].references();
        st.gridBytes += lightGrids_[i].memoryBytes();
    }
    for (std::size_t i = 0; i < sunGrids_.size(); ++i) {
        if (i < sunGridsUsed_) st.lightTriangleRefs += sunGrids_[i].references();
        st.gridBytes += sunGrids_[i].memoryBytes();
    }
    for (const LightPlan& plan : plans_) {
        st.lightsTraced += plan.cost == LightCost::kTraced;
        st.lightsUnshadowed += plan.cost == LightCost::kUnshadowed;
        st.lightsCulled += plan.cost == LightCost::kCulled;
    }
    st.lights = lightStats_;
}

}  // namespace gnomon::detail
