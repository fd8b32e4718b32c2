// Included inside an ISA namespace by grid/grid_kernels_isa.cpp; no includes of its own.
// The cells of a triangle in one row of a grid, N rows at a time (of N triangles or of one):
// the cells [cy, cy + 1] x [x0, x1] of row cy that the triangle grown by a margin meets, from
// its vertices in cells (the grid's cell coordinate before the floor). A row's band is grown by
// the margin, and the triangle's x range within the band by it again; the margin is the
// caller's bound on every rounding between a ray and its cell (grid/face_rows.h). Every lane
// runs the same IEEE operations, so every width gives the same cells.

template <int N>
struct RowTriangleLanes {
    typename Simd<N>::F x[3], y[3];  // ascending y
    typename Simd<N>::F slope[3];    // dx/dy along edges 0-2, 0-1 and 1-2; 0 where dy is 0
    typename Simd<N>::F margin;
};

// From the vertices in cells (each of magnitude at most 2^24) and the margin, in cells.
template <int N>
RowTriangleLanes<N> rowTriangleLanes(const typename Simd<N>::F (&x)[3],
                                     const typename Simd<N>::F (&y)[3],
                                     typename Simd<N>::F margin) {
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    RowTriangleLanes<N> p;
    for (int j = 0; j < 3; ++j)
        p.x[j] = x[j], p.y[j] = y[j];
    p.margin = margin;
    auto order = [&](int a, int b) {
        const I swap = p.y[b] < p.y[a];
        const F xa = p.x[a], ya = p.y[a];
        p.x[a] = swap ? p.x[b] : xa, p.y[a] = swap ? p.y[b] : ya;
        p.x[b] = swap ? xa : p.x[b], p.y[b] = swap ? ya : p.y[b];
    };
    order(0, 1);
    order(1, 2);
    order(0, 1);
    // Finite or infinite, never NaN: |x| <= 2^24, and a slope is read only where dy > 0.
    auto slope = [&](int a, int b) {
        const F dy = p.y[b] - p.y[a];
        const I rising = dy > 0.0f;
        return rising ? (p.x[b] - p.x[a]) / (rising ? dy : S::splat(1.0f)) : S::splat(0.0f);
    };
    p.slope[0] = slope(0, 2), p.slope[1] = slope(0, 1), p.slope[2] = slope(1, 2);
    return p;
}

// Row `row`'s cells within [rx0, rx1], as offsets from rx0 (first | last << 16), or
// kEmptyRowCells (first 1 > last 0).
inline constexpr std::uint32_t kEmptyRowCells = 1;
template <int N>
typename Simd<N>::U rowCellsLanes(const RowTriangleLanes<N>& p, typename Simd<N>::I row,
                                  typename Simd<N>::I rx0, typename Simd<N>::I rx1,
                                  std::uint32_t res) {
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    using U = typename S::U;
    const F r = S::toFloat(row);
    // lightCellCoord clamps, so the first and last rows also hold every c beyond the face.
    F b0 = row == 0 ? S::splat(-INFINITY) : r - p.margin;
    F b1 = row == std::int32_t(res - 1) ? S::splat(INFINITY) : (r + 1.0f) + p.margin;
    const I reach = I(b1 >= p.y[0]) & I(b0 <= p.y[2]);
    b0 = b0 > p.y[0] ? b0 : p.y[0];
    b1 = b1 < p.y[2] ? b1 : p.y[2];
    // The triangle within the band (convex) spans x between its vertices in the band and the
    // crossings of its edges with the band's bounds: the long edge 0-2 and the chain 0-1-2.
    auto along = [&](int from, int edge, F y) {
        return y > p.y[from] ? p.x[from] + (y - p.y[from]) * p.slope[edge] : p.x[from];
    };
    auto chain = [&](F y) { return y < p.y[1] ? along(0, 1, y) : along(1, 2, y); };
    const F a0 = along(0, 0, b0), a1 = along(0, 0, b1), c0 = chain(b0), c1 = chain(b1);
    F lo = a0 < a1 ? a0 : a1, hi = a0 > a1 ? a0 : a1;
    lo = c0 < lo ? c0 : lo, hi = c0 > hi ? c0 : hi;
    lo = c1 < lo ? c1 : lo, hi = c1 > hi ? c1 : hi;
    for (int j = 0; j < 3; ++j) {
        const I inBand = I(b0 <= p.y[j]) & I(p.y[j] <= b1);
        lo = inBand & I(p.x[j] < lo) ? p.x[j] : lo;
        hi = inBand & I(p.x[j] > hi) ? p.x[j] : hi;
    }
    lo = lo - p.margin;
    hi = hi + p.margin;
    const F fx0 = S::toFloat(rx0), fx1 = S::toFloat(rx1);
    const I any = reach & I(lo < fx1 + 1.0f) & I(hi >= fx0);
    // Clamped into the rectangle before the conversion, which then floors (non-negative).
    lo = lo > fx0 ? (lo < fx1 ? lo : fx1) : fx0;
    hi = hi < fx1 ? (hi > fx0 ? hi : fx0) : fx1;
    const U cells = U(S::toInt(lo) - rx0) | U(S::toInt(hi) - rx0) << 16;
    return any ? cells : S::splat(kEmptyRowCells);
}

// Rows [first, first + count) of a triangle's rectangle of columns [x0, x1], N at a time.
template <int N>
void rowCellsRows(const RowTriangle& t, std::uint32_t x0, std::uint32_t x1, std::uint32_t res,
                  std::uint32_t first, std::uint32_t count, std::uint32_t* cells) {
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    using U = typename S::U;
    F x[3], y[3];
    for (int j = 0; j < 3; ++j)
        x[j] = S::splat(t.x[j]), y[j] = S::splat(t.y[j]);
    const RowTriangleLanes<N> p = rowTriangleLanes<N>(x, y, S::splat(t.margin));
    const I rx0 = S::splat(std::int32_t(x0)), rx1 = S::splat(std::int32_t(x1));
    for (std::uint32_t k = 0; k < count; k += N) {
        const I row = S::laneIndex() + std::int32_t(first + k);
        const U rows = rowCellsLanes<N>(p, row, rx0, rx1, res);
        std::uint32_t lanes[N];
        std::memcpy(lanes, &rows, sizeof rows);
        const std::uint32_t n = count - k < std::uint32_t(N) ? count - k : std::uint32_t(N);
        std::memcpy(cells + k, lanes, n * sizeof(std::uint32_t));
    }
}
