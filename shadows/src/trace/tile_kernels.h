#pragma once
// The tile pass's SIMD kernels, one source each (trace/*_kernel.inl) compiled once per ISA
// into a namespace of that name (trace/tile_kernels_isa.cpp); tileKernelsFor() picks the set
// for this CPU once per ShadowSystem. The scalar set is the reference every wider set must
// match bit for bit (tests/shadows/kernel_paths_test.cpp).

#include <cstddef>
#include <cstdint>

#include "simd/kernel_isa.h"
#include "trace/tile_tracer.h"

namespace gnomon::detail {

#define GNOMON_DECLARE_TILE_KERNELS(isa)                                                         \
    namespace isa {                                                                              \
    void rasterizeEyeTriangle(const EyeTriangle& et, std::uint32_t id, const TileRect& rect,     \
                              std::uint32_t stride, float* t, std::uint32_t* tri);               \
    void rasterizeAlphaEyeTriangle(const TriangleInput& in, const EyeTriangle& et,               \
                                   std::uint32_t id, const TileRect& rect, std::uint32_t stride, \
                                   float* t, std::uint32_t* tri, std::uint64_t& lookups);        \
    float farthestEyeHit(const float* t, std::uint32_t stride, std::uint32_t h);                 \
    void resolveEyeTile(const TileFrame& frame, const TileRect& rect, TileScratch& s);           \
    void traceLocalShadows(const TileFrame& frame, const TileRect& rect, TileScratch& s,         \
                           std::size_t light, const LightGrid& grid);                            \
    void traceSunShadows(const TileFrame& frame, const TileRect& rect, TileScratch& s,           \
                         std::size_t light, const DirectionalGrid& grid);                        \
    void shadeTile(const TileFrame& frame, const TileRect& rect, TileScratch& s);                \
    }
GNOMON_DECLARE_TILE_KERNELS(scalar)
GNOMON_DECLARE_TILE_KERNELS(sse2)
GNOMON_DECLARE_TILE_KERNELS(avx2)
GNOMON_DECLARE_TILE_KERNELS(avx512)
#undef GNOMON_DECLARE_TILE_KERNELS

/// The SIMD kernels gather triangle data with 32-bit element indices (20 floats per eye setup):
/// scenes with more triangles than this take the scalar kernels, which index with size_t.
inline constexpr std::size_t kMaxGatherTriangles = 100'000'000;

inline TileKernels tileKernelsFor(KernelIsa isa) {
#define GNOMON_TILE_KERNELS(isa)                \
    TileKernels{isa::rasterizeEyeTriangle,      \
                isa::rasterizeAlphaEyeTriangle, \
                isa::farthestEyeHit,            \
                isa::resolveEyeTile,            \
                isa::traceLocalShadows,         \
                isa::traceSunShadows,           \
                isa::shadeTile}
#if defined(GNOMON_SCALAR_KERNELS_ONLY)
    (void)isa;
    return GNOMON_TILE_KERNELS(scalar);
#else
    switch (isa) {
        case KernelIsa::kScalar:
            return GNOMON_TILE_KERNELS(scalar);
        case KernelIsa::kSse2:
            return GNOMON_TILE_KERNELS(sse2);
        case KernelIsa::kAvx2:
            return GNOMON_TILE_KERNELS(avx2);
        case KernelIsa::kAvx512:
            return GNOMON_TILE_KERNELS(avx512);
    }
    return GNOMON_TILE_KERNELS(scalar);
#endif
#undef GNOMON_TILE_KERNELS
}

}  // namespace gnomon::detail
