// Compiled once per ISA (shadows/CMakeLists.txt sets GNOMON_ISA and GNOMON_ISA_LANES and the
// matching -m flags); each copy lives in its own namespace and instantiates its own lane count.

#include <cstddef>
#include <cstdint>

#include "simd/simd_width.h"
#include "trace/eye_raster.h"

#ifndef GNOMON_ISA
#error "GNOMON_ISA (namespace) and GNOMON_ISA_LANES must be defined by the build"
#endif

namespace gnomon::detail::GNOMON_ISA {

#include "trace/eye_raster_kernel.inl"

void rasterizeEyeTriangle(const EyeTriangle& et, std::uint32_t id, const TileRect& rect,
                          std::uint32_t stride, float* t, std::uint32_t* tri) {
    rasterizeRows<GNOMON_ISA_LANES>(et, id, rect, stride, t, tri);
}

}  // namespace gnomon::detail::GNOMON_ISA
