// Compiled once per ISA by bench/simd_bench.cmake (GNOMON_ISA, GNOMON_ISA_LANES and the -m
// flags), exactly as the module compiles trace/eye_raster_isa.cpp.

#include <cstdint>

#include "grid/light_grid.h"
#include "simd/simd_width.h"
#include "simd_anyhit_isa.h"

#ifndef GNOMON_ISA
#error "GNOMON_ISA (namespace) and GNOMON_ISA_LANES must be defined by the build"
#endif

namespace gnomon::detail::GNOMON_ISA {

#include "simd_anyhit_kernel.inl"

std::uint32_t occludedLanes16(const float* qx, const float* qy, const float* qz,
                              const std::uint32_t* exclude, const LightTriangle* setup,
                              const std::uint32_t* ids, std::uint32_t count) {
    return occludedLanes16<GNOMON_ISA_LANES>(qx, qy, qz, exclude, setup, ids, count);
}

}  // namespace gnomon::detail::GNOMON_ISA
