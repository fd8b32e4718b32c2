#pragma once
// Entry points of the grid-build kernels, compiled once per ISA (grid/grid_kernels_isa.cpp)
// like the tile kernels (trace/tile_kernels.h), and the table that picks them.

#include <cstddef>
#include <cstdint>

#include <glm/vec3.hpp>

#include "geometry/box.h"
#include "gnomon/triangle_input.h"
#include "grid/directional_grid.h"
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
    // The box of LightGrid::build's `blockers`: a triangle whose own box misses it is not
    // inserted (unbounded: every triangle may block).
    glm::vec3 blockersMin{-INFINITY}, blockersMax{INFINITY};
    FaceRect* rects = nullptr;          // LightGrid::kMaxFaces per triangle
    std::uint32_t* refCount = nullptr;  // per triangle; 0 when it is not inserted
    LightTriangle* setup = nullptr;     // per triangle; written for inserted ones
    float* minDistance = nullptr;       // per triangle; written for inserted ones
    FaceRows* faceRows = nullptr;       // per triangle; written for narrowed ones
    std::uint8_t* faceMask = nullptr;   // per triangle; written for inserted ones: bit f where
                                        // face f's rectangle is not empty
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

/// A directional light's setup step (grid/sun_setup_kernel.inl): the light's frame and the
/// receivers' extent on its plane, as DirectionalGrid::build computed them.
struct SunSetupJob {
    const TriangleInput* input = nullptr;
    glm::vec3 u{0.0f}, v{0.0f}, w{0.0f};  // the light plane's axes and the travel direction
    glm::vec3 centre{0.0f};               // the receivers' centre
    bool empty = true;                    // no receivers: nothing is inserted
    float minU = 0.0f, minV = 0.0f, maxU = 0.0f, maxV = 0.0f;
    float scaleU = 1.0f, scaleV = 1.0f;  // cells per unit
    float maxDepth = 0.0f;               // the farthest receiver along the light
    std::uint32_t resolution = 1;
    SunTriangle* setup = nullptr;       // per triangle; written for inserted ones
    std::uint32_t* refCount = nullptr;  // per triangle; 0 when it is not inserted
    std::uint32_t* rect = nullptr;      // 4 per triangle, x0 y0 x1 y1; for inserted ones
    float* minDepth = nullptr;          // per triangle; for inserted ones
};
// The per-triangle depth bound is shrunk by this much relative to the coordinates' size: its
// dot products round by a few ulps of that size (the stored value must stay a lower bound).
inline constexpr float kSunDepthRounding = 1e-6f;
// A rectangle flagged in its y1 has its rows narrowed to the triangle (grid/row_cells.inl),
// computed by the kernel as the bin sort asks, so only rectangles large enough to pay for the
// two calls per triangle are. gnomon-render 1920x1200, 2 threads, a sun along (0.3, -1, 0.2),
// against whole rectangles: from 64 cells, frame -0.19 ms on the courtyard (references of the
// sun's grid 558k -> 428k) and -1.1 ms on Sponza (1.37M -> 0.93M); from 16 cells, +0.42 and
// -0.87 ms; from 4, +1.3 ms on the courtyard.
inline constexpr std::uint32_t kSunNarrowedRows = 0x80000000u;
inline constexpr std::uint32_t kSunNarrowedRowsArea = 64;

/// One face row's cells of a band of finished lists, for the cell bounds of a light grid that
/// keeps its cells' nearest triangles (grid/cell_bound_kernel.inl, LightGrid::boundCells).
inline constexpr std::uint32_t kCellPlaneBounded = 2;  // entries bounded by their planes
struct CellBoundJob {
    const std::uint32_t* items = nullptr;  // the lists (BinSort::BandLists)
    const std::uint32_t* start = nullptr;
    std::uint32_t end = 0, stop = 0;        // the band's end cell, and where its last list ends
    const float* distance = nullptr;        // per triangle: the nearest-point bound
    const LightTriangle* setups = nullptr;  // by triangle id
    LightFace face{};
    float extent = 1.0f;
    std::uint32_t resolution = 1;
    std::uint32_t rowStart = 0;        // the row's first cell
    float y0 = 0.0f, y1 = 0.0f;        // the row's widened edges (grid/cell_plane_bound.h)
    const float* lowEdges = nullptr;   // per column: its widened low edge
    const float* highEdges = nullptr;  // per column + 1: its widened high edge
    bool borderRow = false;            // a spot face's first or last row: no plane bounds
    bool borderColumns = false;        // a spot face: none in its first and last columns
    float* cellMin = nullptr;          // outputs, by cell
    std::uint32_t* nearest = nullptr;
    float* others = nullptr;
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
    /// Triangles [begin, end) of the job: refCount, and for the inserted ones (refCount > 0)
    /// setup, rect and minDepth.
    void (*sunSetup)(const SunSetupJob& job, std::size_t begin, std::size_t end);
    /// Columns [column, column + count) of the job's row.
    void (*cellBounds)(const CellBoundJob& job, std::uint32_t column, std::uint32_t count);
};

#define GNOMON_DECLARE_GRID_KERNELS(isa)                                                 \
    namespace isa {                                                                      \
    void lightRects(const LightRectJob& job, std::size_t begin, std::size_t end);        \
    EyeSetupCounts eyeSetup(const EyeSetupJob& job, std::size_t begin, std::size_t end,  \
                            Box& receivers);                                             \
    void rowCells(const RowTriangle& triangle, std::uint32_t x0, std::uint32_t x1,       \
                  std::uint32_t resolution, std::uint32_t first, std::uint32_t count,    \
                  std::uint32_t* cells);                                                 \
    void sunSetup(const SunSetupJob& job, std::size_t begin, std::size_t end);           \
    void cellBounds(const CellBoundJob& job, std::uint32_t column, std::uint32_t count); \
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
    return {scalar::lightRects, scalar::eyeSetup, scalar::rowCells, scalar::sunSetup,
            scalar::cellBounds};
#else
    switch (isa) {
        case KernelIsa::kScalar:
            return {scalar::lightRects, scalar::eyeSetup, scalar::rowCells, scalar::sunSetup,
                    scalar::cellBounds};
        case KernelIsa::kSse2:
            return {sse2::lightRects, sse2::eyeSetup, sse2::rowCells, sse2::sunSetup,
                    sse2::cellBounds};
        case KernelIsa::kAvx2:
            return {avx2::lightRects, avx2::eyeSetup, avx2::rowCells, avx2::sunSetup,
                    avx2::cellBounds};
        case KernelIsa::kAvx512:
            return {avx512::lightRects, avx512::eyeSetup, avx512::rowCells, avx512::sunSetup,
                    avx512::cellBounds};
    }
    return {scalar::lightRects, scalar::eyeSetup, scalar::rowCells, scalar::sunSetup,
            scalar::cellBounds};
#endif
}

}  // namespace gnomon::detail
