#pragma once
// Our side's per-ISA glue for the any-hit kernel (bench/simd_anyhit_kernel.inl), as the module
// does it for the eye kernel (trace/eye_raster.h): simd_anyhit_isa.cpp compiled once per ISA
// into a namespace of that name, and a table from the ISA to the entry point.

#include <cstdint>

#include "grid/light_grid.h"
#include "simd/kernel_isa.h"

namespace gnomon::detail {

using OccludedLanesFn = std::uint32_t (*)(const float* qx, const float* qy, const float* qz,
                                          const std::uint32_t* exclude, const LightTriangle* setup,
                                          const std::uint32_t* ids, std::uint32_t count);

#define GNOMON_DECLARE_ANYHIT(isa)                                                          \
    namespace isa {                                                                         \
    std::uint32_t occludedLanes16(const float* qx, const float* qy, const float* qz,        \
                                  const std::uint32_t* exclude, const LightTriangle* setup, \
                                  const std::uint32_t* ids, std::uint32_t count);           \
    }
GNOMON_DECLARE_ANYHIT(scalar)
GNOMON_DECLARE_ANYHIT(sse2)
GNOMON_DECLARE_ANYHIT(avx2)
GNOMON_DECLARE_ANYHIT(avx512)
#undef GNOMON_DECLARE_ANYHIT

inline OccludedLanesFn occludedLanesFor(KernelIsa isa) {
    switch (isa) {
        case KernelIsa::kScalar:
            return scalar::occludedLanes16;
        case KernelIsa::kSse2:
            return sse2::occludedLanes16;
        case KernelIsa::kAvx2:
            return avx2::occludedLanes16;
        case KernelIsa::kAvx512:
            return avx512::occludedLanes16;
    }
    return scalar::occludedLanes16;
}

}  // namespace gnomon::detail
