#pragma once
// Entry points of the grid-build kernels, compiled once per ISA (grid/grid_kernels_isa.cpp)
// like the tile kernels (trace/tile_kernels.h), and the table that picks them.

#include <cstddef>
#include <cstdint>

#include <glm/vec3.hpp>

#include "geometry/box.h"
#include "gnomon/triangle_input.h"
#include "grid/eye_grid.h"
#include "grid/eye_view.h"
#include "grid/face_rows.h"
#include "grid/light_face_rect.h"
#include "grid/light_grid.h"
#include "simd/kernel_isa.h"

namespace gnomon::detail {

/// How many triangles ahead the setup steps prefetch their outputs for writing
/// (grid/prefetch_for_write.h): 16 and 32 measured the same (light grid setup 1.57 / 1.59 ms,
/// eye grid setup 0.52 / 0.54, courtyard 1920x1200, 2 threads).
inline constexpr std::size_t kSetupWriteAhead = 16;

/// One light grid's setup step: which triangles it keeps (usable, not culled), the cell
/// rectangle each covers on each face (grid/light_rect_kernel.inl), and the any-hit setup of
/// those that cover some cell (grid/light_setup_kernel.inl).
struct LightRectJob {
    const TriangleInput* input = nullptr;
    glm::vec3 light{0.0f};
    bool cube = true;
    LightFace face{};  // a spot light's frame
    float extent = 1.0f;
    std::uint32_t resolution = 1;
    FaceRect* rects = nullptr;          // LightGrid::kMaxFaces per triangle
    std::uint32_t* refCount = nullptr;  // per triangle; 0 when it is not inserted
    LightTriangle* setup = nullptr;     // per triangle; written for inserted ones
    float* minDistance = nullptr;       // per triangle; written for inserted ones
    FaceRows* faceRows = nullptr;       // per triangle; written for narrowed ones
};

/// The eye grid's setup step (grid/eye_setup_kernel.inl).
struct EyeSetupJob {
    const TriangleInput* input = nullptr;
    EyeView view;
    std::uint32_t tileSize = 1;
    EyeTriangle* setup = nullptr;       // written for triangles that may be seen
    std::uint32_t* refCount = nullptr;  // tiles per triangle; 0 when it cannot be seen
    TileSpan* tileSpans = nullptr;      // written for triangles listed in some tile
    float* depthBound = nullptr;        // likewise (grid/eye_rect_bounds.h)
};

struct GridKernels {
    /// Triangles [begin, end) of the job: refCount, for kept triangles rects, and for the
    /// inserted ones (refCount > 0) setup and minDistance.
    void (*lightRects)(const LightRectJob& job, std::size_t begin, std::size_t end);
    /// Triangles [begin, end): refCount and setups, and `receivers` extended by the parts of
    /// the listed ones inside the frustum of pixel centres.
    EyeSetupCounts (*eyeSetup)(const EyeSetupJob& job, std::size_t begin, std::size_t end,
                               Box& receivers);
    /// Rows [first, first + count) of a triangle's rectangle of columns [x0, x1] in a grid of
    /// `resolution` rows, narrowed to the triangle (grid/row_cells.inl): cells[k] holds row
    /// first + k's cells as offsets from x0, first | last << 16, first > last where it has none.
    void (*rowCells)(const RowTriangle& triangle, std::uint32_t x0, std::uint32_t x1,
                     std::uint32_t resolution, std::uint32_t first, std::uint32_t count,
                     std::uint32_t* cells);
};

#define GNOMON_DECLARE_GRID_KERNELS(isa)                                                \
    namespace isa {                                                                     \
    void lightRects(const LightRectJob& job, std::size_t begin, std::size_t end);       \
    EyeSetupCounts eyeSetup(const EyeSetupJob& job, std::size_t begin, std::size_t end, \
                            Box& receivers);                                            \
    void rowCells(const RowTriangle& triangle, std::uint32_t x0, std::uint32_t x1,      \
                  std::uint32_t resolution, std::uint32_t first, std::uint32_t count,   \
                  std::uint32_t* cells);                                                \
    }
GNOMON_DECLARE_GRID_KERNELS(scalar)
GNOMON_DECLARE_GRID_KERNELS(sse2)
GNOMON_DECLARE_GRID_KERNELS(avx2)
GNOMON_DECLARE_GRID_KERNELS(avx512)
#undef GNOMON_DECLARE_GRID_KERNELS

/// Hands sink(firstCell, count) the runs of rows [y0, y1] of a rectangle of columns [x0, x1]
/// narrowed to `triangle` (GridKernels::rowCells, 64 rows a call), where column x of row y is
/// cell rowStart + y * resolution + x.
template <class Sink>
void sinkNarrowedRows(const GridKernels& kernels, const RowTriangle& triangle, std::uint32_t x0,
                      std::uint32_t x1, std::uint32_t y0, std::uint32_t y1,
                      std::uint32_t resolution, std::uint32_t rowStart, Sink&& sink) {
    constexpr std::uint32_t kBatch = 64;
    std::uint32_t cells[kBatch];
    for (std::uint32_t y = y0; y <= y1; y += kBatch) {
        const std::uint32_t n = y1 + 1u - y < kBatch ? y1 + 1u - y : kBatch;
        kernels.rowCells(triangle, x0, x1, resolution, y, n, cells);
        for (std::uint32_t k = 0; k < n; ++k) {
            const std::uint32_t first = cells[k] & 0xFFFFu, last = cells[k] >> 16;
            if (first <= last)
                sink(rowStart + (y + k) * resolution + x0 + first, last - first + 1u);
        }
    }
}

/// Positions are gathered with 32-bit indices relative to the group's first triangle, so any
/// triangle count works; the limit is only that of TriangleInput (2^31 - 1).
inline GridKernels gridKernelsFor(KernelIsa isa) {
#if defined(GNOMON_SCALAR_KERNELS_ONLY)
    (void)isa;
    return {scalar::lightRects, scalar::eyeSetup, scalar::rowCells};
#else
    switch (isa) {
        case KernelIsa::kScalar:
            return {scalar::lightRects, scalar::eyeSetup, scalar::rowCells};
        case KernelIsa::kSse2:
            return {sse2::lightRects, sse2::eyeSetup, sse2::rowCells};
        case KernelIsa::kAvx2:
            return {avx2::lightRects, avx2::eyeSetup, avx2::rowCells};
        case KernelIsa::kAvx512:
            return {avx512::lightRects, avx512::eyeSetup, avx512::rowCells};
    }
    return {scalar::lightRects, scalar::eyeSetup, scalar::rowCells};
#endif
}

}  // namespace gnomon::detail
