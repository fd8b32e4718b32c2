// Compiled once per ISA (shadows/CMakeLists.txt sets GNOMON_ISA and GNOMON_ISA_LANES and the
// matching -m flags); each copy lives in its own namespace and instantiates its own lane count.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "geometry/alpha_sample.h"
#include "geometry/hit_offset.h"
#include "grid/spot_cone.h"
#include "shade/tone_map.h"
#include "simd/simd_width.h"
#include "trace/shadow_query_kind.h"
#include "trace/tile_kernels.h"

#ifndef GNOMON_ISA
#error "GNOMON_ISA (namespace) and GNOMON_ISA_LANES must be defined by the build"
#endif

namespace gnomon::detail::GNOMON_ISA {

#include "simd/lane_groups.inl"
// The kernels, after the helpers they use.
#include "shade/shade_kernel.inl"
#include "trace/alpha_lanes.inl"
#include "trace/eye_raster_kernel.inl"
#include "trace/eye_resolve_kernel.inl"
#include "trace/shadow_batch.inl"
#include "trace/shadow_local_kernel.inl"
#include "trace/shadow_sun_kernel.inl"

void rasterizeEyeTriangle(const EyeTriangle& et, std::uint32_t id, const TileRect& rect,
                          std::uint32_t stride, float* t, std::uint32_t* tri) {
    rasterizeRows<GNOMON_ISA_LANES>(et, id, rect, stride, t, tri);
}

void rasterizeAlphaEyeTriangle(const TriangleInput& in, const EyeTriangle& et, std::uint32_t id,
                               const TileRect& rect, std::uint32_t stride, float* t,
                               std::uint32_t* tri, std::uint64_t& lookups) {
    rasterizeRows<GNOMON_ISA_LANES, true>(et, id, rect, stride, t, tri, &in, &lookups);
}

float farthestEyeHit(const float* t, std::uint32_t stride, std::uint32_t h) {
    return farthestRows<GNOMON_ISA_LANES>(t, stride, h);
}

void resolveEyeTile(const TileFrame& frame, const TileRect& rect, TileScratch& s) {
    resolveRows<GNOMON_ISA_LANES>(frame, rect, s);
}

void traceLocalShadows(const TileFrame& frame, const TileRect& rect, TileScratch& s,
                       std::size_t light, const LightGrid& grid) {
    // Two instances: the other triangles' bounds are gathered only in grids that keep them.
    if (grid.keepsNearest())
        traceLocalRows<GNOMON_ISA_LANES, true>(frame, rect, s, light, grid);
    else
        traceLocalRows<GNOMON_ISA_LANES, false>(frame, rect, s, light, grid);
}

void traceSunShadows(const TileFrame& frame, const TileRect& rect, TileScratch& s,
                     std::size_t light, const DirectionalGrid& grid) {
    traceSunRows<GNOMON_ISA_LANES>(frame, rect, s, light, grid);
}

void shadeTile(const TileFrame& frame, const TileRect& rect, TileScratch& s) {
    shadeRows<GNOMON_ISA_LANES>(frame, rect, s);
}

}  // namespace gnomon::detail::GNOMON_ISA
