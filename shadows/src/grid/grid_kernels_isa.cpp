// Compiled once per ISA, as trace/tile_kernels_isa.cpp is (shadows/CMakeLists.txt).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "geometry/alpha_sample.h"
#include "geometry/box.h"
#include "geometry/frustum_clip.h"
#include "geometry/hit_offset.h"
#include "geometry/min_num.h"
#include "geometry/plane_rounding.h"
#include "grid/cell_plane_bound.h"
#include "grid/distance_order.h"
#include "grid/eye_pixel_rect.h"
#include "grid/eye_rect_bounds.h"
#include "grid/grid_kernels.h"
#include "grid/prefetch_for_write.h"
#include "simd/simd_width.h"

#ifndef GNOMON_ISA
#error "GNOMON_ISA (namespace) and GNOMON_ISA_LANES must be defined by the build"
#endif

namespace gnomon::detail::GNOMON_ISA {

#include "simd/lane_vec3.inl"
// The gather and usability test of the light and sun setups.
#include "grid/triangle_lanes.inl"
// The kernels, after the helpers they use.
#include "grid/eye_setup_kernel.inl"
// Before the rect step, which calls it.
#include "grid/light_setup_kernel.inl"

// The rows of a grid's rectangle narrowed to its triangle, for the stored rows below and on
// their own (rowCells).
#include "grid/row_cells.inl"
// Before the rect step, which calls it.
#include "grid/face_rows_kernel.inl"

#include "grid/light_rect_kernel.inl"

#include "grid/sun_setup_kernel.inl"

#include "grid/cell_bound_kernel.inl"

void lightRects(const LightRectJob& job, std::size_t begin, std::size_t end) {
    lightRectRows<GNOMON_ISA_LANES>(job, begin, end);
}

void rowCells(const RowTriangle& triangle, std::uint32_t x0, std::uint32_t x1,
              std::uint32_t resolution, std::uint32_t first, std::uint32_t count,
              std::uint32_t* cells) {
    rowCellsRows<GNOMON_ISA_LANES>(triangle, x0, x1, resolution, first, count, cells);
}

void sunSetup(const SunSetupJob& job, std::size_t begin, std::size_t end) {
    sunSetupRows<GNOMON_ISA_LANES>(job, begin, end);
}

void cellBounds(const CellBoundJob& job, std::uint32_t column, std::uint32_t count) {
    cellBoundRows<GNOMON_ISA_LANES>(job, column, count);
}

EyeSetupCounts eyeSetup(const EyeSetupJob& job, std::size_t begin, std::size_t end,
                        Box& receivers) {
    return eyeSetupRows<GNOMON_ISA_LANES>(job, begin, end, receivers);
}

}  // namespace gnomon::detail::GNOMON_ISA
