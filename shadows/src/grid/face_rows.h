#pragma once
// The rows of a triangle's cell rectangle on a light grid face, narrowed to the cells the
// projected triangle can reach. The rectangle is the triangle's bounding box in cells; a
// triangle larger than a cell covers about half of it (a right triangle: half the box plus the
// cells along its diagonal). Listing whole boxes put 2.97M references in Sponza's point-light
// cube where the narrowed rows list 1.53M, and 461k in the courtyard's where they list 323k:
// fewer entries for the build to sort and for each shadow ray to test. gnomon-render
// 1920x1200, 2 threads, interleaved rounds: courtyard build +0.26 ms, shadow -0.69 ms; Sponza
// build -0.92 ms, shadow -1.6 ms.
//
// Exact by the rectangle's own argument (grid/light_face_rect.h): a ray located in cell
// (cx, cy) has cell coordinates (lightCellCoord's c, before the floor) within a rounding bound
// of the exact projection of a point of the triangle, and the projected vertices here are
// within that bound of the exact ones. So a row lists every cell that the triangle grown by a
// margin meets: row cy's band of c is [cy, cy + 1] grown by the margin, and the triangle's x
// range within the band is grown by it again. The margin is four times the rectangle's growth,
// in cells, which also covers the rounding of the interpolation (a few ulps of the coordinates).
//
// One face per triangle is narrowed, the one with the largest rectangle (most triangles touch
// one face); its FaceRect carries kNarrowed. The setup kernel computes the rows once
// (grid/face_rows_kernel.inl): the bin sort asks for a triangle's cells twice, and evaluating
// them there cost more than the shorter lists saved (+1.2 ms of build on the courtyard).

#include <cstdint>

namespace gnomon::detail {

/// A triangle's vertices in a grid's cells (the cell coordinate before the floor) and the
/// margin its rows are grown by, for rows computed as the bin sort asks for them
/// (GridKernels::rowCells, grid/row_cells.inl).
struct RowTriangle {
    float x[3], y[3];
    float margin;
};

/// The narrowed rows of the one face whose rectangle has FaceRect::kNarrowed set.
struct FaceRows {
    /// Rectangles at most this many rows high and 255 cells wide store their rows' cells
    /// (99.98% of the courtyard's narrowed rectangles are at most 16 rows high, 94.6% of
    /// Sponza's); others store the projected triangle, whose rows the kernel computes as the bin
    /// sort asks for them.
    static constexpr std::uint32_t kInlineRows = 16;
    static constexpr std::uint32_t kInlineWidth = 255;
    /// Whether a narrowed rectangle of `rows` x `width` cells stores its rows' cells.
    static constexpr bool storesCells(std::uint32_t rows, std::uint32_t width) {
        return rows <= kInlineRows && width <= kInlineWidth;
    }

    union {
        // Per row from the rectangle's first, its cells as offsets [first, last] from the
        // rectangle's x0; first > last where the row has none.
        std::uint8_t cells[kInlineRows][2];
        RowTriangle triangle;
    };
};

static_assert(sizeof(FaceRows) == 32, "two per cache line");

}  // namespace gnomon::detail
