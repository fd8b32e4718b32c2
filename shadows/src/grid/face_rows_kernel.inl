// Included inside an ISA namespace by grid/grid_kernels_isa.cpp, after grid/row_cells.inl; no
// includes of its own. The narrowed rows of a light grid (grid/face_rows.h): stored by the
// setup for its lanes (grid/light_rect_kernel.inl), N triangles at a time, or computed for one
// tall triangle as the bin sort asks (rowCells, grid/row_cells.inl, from the vertices and margin
// stored here). The same operations either way, so a tall triangle's rows are what the setup
// would have stored.

// The narrowed rows of the lanes in `narrow` on their face `face`, from the vertices projected
// onto it (face units) and its rectangle [x0, x1] x [y0, y1]; flags that face's rectangle. Lanes
// whose projection reaches beyond 2^24 cells keep the whole rectangle: such a triangle spans
// the face anyway, and the bound keeps the arithmetic above free of NaN.
template <int N>
void faceRowsLanes(const LightRectJob& job, std::size_t first, typename Simd<N>::I narrow,
                   typename Simd<N>::I face, const typename Simd<N>::F (&px)[3],
                   const typename Simd<N>::F (&py)[3], typename Simd<N>::I x0,
                   typename Simd<N>::I x1, typename Simd<N>::I y0, typename Simd<N>::I y1) {
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    using U = typename S::U;
    const float extent = job.extent, res = float(job.resolution);
    F x[3], y[3], reach = S::splat(0.0f);
    for (int j = 0; j < 3; ++j) {
        x[j] = (px[j] / extent + 1.0f) * 0.5f * res;  // lightCellCoord's c
        y[j] = (py[j] / extent + 1.0f) * 0.5f * res;
        reach = S::maxNum(reach, S::maxNum(S::abs(x[j]), S::abs(y[j])));
    }
    narrow &= reach <= 16777216.0f;
    if (!S::any(narrow)) return;
    // The rectangle grows by kBoundsGrowth x (extent + |u|) in face units u, which is
    // kBoundsGrowth x res x (1 + |u| / extent) / 2 in cells, at most kBoundsGrowth x (res + |x|)
    // since |x| >= res x (|u| / extent - 1) / 2. The margin is eight times that: four times the
    // growth.
    const F margin = (8.0f * kBoundsGrowth) * (res + reach);
    const RowTriangleLanes<N> p = rowTriangleLanes<N>(x, y, margin);

    const I rows = y1 - y0 + 1;
    // FaceRows::storesCells, per lane.
    const I tall = I(rows > std::int32_t(FaceRows::kInlineRows)) |
                   I(x1 - x0 >= std::int32_t(FaceRows::kInlineWidth));
    const I inlined = S::andNot(tall, narrow);
    std::int32_t rowsLane[N];
    std::memcpy(rowsLane, &rows, sizeof rows);
    int height = 0;
    for (std::uint32_t m = S::bits(inlined); m != 0; m &= m - 1) {
        const int i = __builtin_ctz(m);
        height = rowsLane[i] > height ? rowsLane[i] : height;
    }
    std::uint32_t cells[FaceRows::kInlineRows][N];
    for (int k = 0; k < height; ++k) {
        const U c = rowCellsLanes<N>(p, y0 + k, x0, x1, job.resolution);
        std::memcpy(cells[k], &c, sizeof c);
    }
    for (std::uint32_t m = S::bits(narrow); m != 0; m &= m - 1) {
        const int i = __builtin_ctz(m);
        const std::size_t t = first + std::size_t(i);
        job.rects[t * LightGrid::kMaxFaces + S::lane(U(face), i)].y1 |= FaceRect::kNarrowed;
        FaceRows& out = job.faceRows[t];
        if (S::lane(U(tall), i)) {
            for (int j = 0; j < 3; ++j) {
                out.triangle.x[j] = S::lane(x[j], i);
                out.triangle.y[j] = S::lane(y[j], i);
            }
            out.triangle.margin = S::lane(p.margin, i);
            continue;
        }
        for (int k = 0; k < rowsLane[i]; ++k) {
            out.cells[k][0] = std::uint8_t(cells[k][i]);
            out.cells[k][1] = std::uint8_t(cells[k][i] >> 16);
        }
    }
}
