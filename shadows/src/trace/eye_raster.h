#pragma once
// The eye-ray kernel: one triangle against the pixel centres of its rectangle within a tile,
// keeping the nearest hit per pixel (paper 5.1: per tile, in object order). One source
// (trace/eye_raster_kernel.inl) compiled once per ISA; eyeRasterFor() picks the entry point.

#include <cstdint>

#include "grid/eye_grid.h"
#include "simd/kernel_isa.h"
#include "trace/tile_tracer.h"

namespace gnomon::detail {

#define GNOMON_DECLARE_EYE_RASTER(isa)                                                       \
    namespace isa {                                                                          \
    void rasterizeEyeTriangle(const EyeTriangle& et, std::uint32_t id, const TileRect& rect, \
                              std::uint32_t stride, float* t, std::uint32_t* tri);           \
    }
GNOMON_DECLARE_EYE_RASTER(scalar)
GNOMON_DECLARE_EYE_RASTER(sse2)
GNOMON_DECLARE_EYE_RASTER(avx2)
GNOMON_DECLARE_EYE_RASTER(avx512)
#undef GNOMON_DECLARE_EYE_RASTER

inline EyeRasterFn eyeRasterFor(KernelIsa isa) {
#if defined(GNOMON_SCALAR_KERNELS_ONLY)
    (void)isa;
    return scalar::rasterizeEyeTriangle;
#else
    switch (isa) {
        case KernelIsa::kScalar:
            return scalar::rasterizeEyeTriangle;
        case KernelIsa::kSse2:
            return sse2::rasterizeEyeTriangle;
        case KernelIsa::kAvx2:
            return avx2::rasterizeEyeTriangle;
        case KernelIsa::kAvx512:
            return avx512::rasterizeEyeTriangle;
    }
    return scalar::rasterizeEyeTriangle;
#endif
}

}  // namespace gnomon::detail
