#pragma once
// The eye raster and shadow any-hit kernels written once against Google Highway, compiled for
// every Highway target by foreach_target.h and called through HWY_DYNAMIC_DISPATCH
// (simd_hwy_kernels.cpp): the other side of the comparison in docs/simd.md.

#include <cstdint>
#include <vector>

#include "grid/eye_grid.h"
#include "grid/light_grid.h"
#include "trace/tile_tracer.h"

namespace gnomon::bench {

/// Same contract as the module's per-ISA rasterizeEyeTriangle (trace/eye_raster_kernel.inl).
void hwyRasterizeEye(const detail::EyeTriangle& et, std::uint32_t id, const detail::TileRect& rect,
                     std::uint32_t stride, float* t, std::uint32_t* tri);
/// Same contract as detail::OccludedLanesFn (bench/simd_anyhit_kernel.inl).
std::uint32_t hwyOccludedLanes16(const float* qx, const float* qy, const float* qz,
                                 const std::uint32_t* exclude, const detail::LightTriangle* setup,
                                 const std::uint32_t* ids, std::uint32_t count);

/// The Highway target dynamic dispatch goes to now (its name, e.g. "AVX3").
const char* hwyDispatchedTarget();
/// Targets compiled into this binary that this CPU runs, best first.
std::vector<std::int64_t> hwyRunnableTargets();
/// Dispatch only to `target` from now on; 0 restores the CPU's best.
void hwyForceTarget(std::int64_t target);
const char* hwyTargetName(std::int64_t target);

}  // namespace gnomon::bench
