// Included inside an ISA namespace by grid/grid_kernels_isa.cpp; no includes of its own.
// The cells of narrowed rows (grid/face_rows.h), N rows at a time: one row of each of N
// triangles (the setup's lanes, grid/light_rect_kernel.inl), or N rows of one tall triangle
// (tallRowCells). Every lane runs the same IEEE operations, so every width lists the same
// cells, and a tall triangle's rows are what the setup would have stored.

template <int N>
struct FaceTriangleLanes {
    typename Simd<N>::F x[3], y[3];  // ascending y
    typename Simd<N>::F slope[3];    // dx/dy along edges 0-2, 0-1 and 1-2; 0 where dy is 0
    typename Simd<N>::F margin;
};

// From the projected vertices in cells, each of magnitude at most 2^24.
template <int N>
FaceTriangleLanes<N> faceTriangleLanes(const typename Simd<N>::F (&x)[3],
                                       const typename Simd<N>::F (&y)[3], std::uint32_t res) {
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    FaceTriangleLanes<N> p;
    F reach = S::splat(0.0f);
    for (int j = 0; j < 3; ++j) {
        p.x[j] = x[j], p.y[j] = y[j];
        reach = S::maxNum(reach, S::maxNum(S::abs(x[j]), S::abs(y[j])));
    }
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
    // The rectangle grows by kBoundsGrowth x (extent + |u|) in face units u, which is
    // kBoundsGrowth x res x (1 + |u| / extent) / 2 in cells, at most kBoundsGrowth x (res + |x|)
    // since |x| >= res x (|u| / extent - 1) / 2. Eight times that is four times the growth.
    p.margin = (8.0f * kBoundsGrowth) * (float(res) + reach);
    return p;
}

// Row `row`'s cells within [rx0, rx1], as offsets from rx0 (first | last << 16), or
// kEmptyRowCells (first 1 > last 0).
inline constexpr std::uint32_t kEmptyRowCells = 1;
template <int N>
typename Simd<N>::U faceRowCellsLanes(const FaceTriangleLanes<N>& p, typename Simd<N>::I row,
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

// Rows [first, first + count) of a tall triangle's rectangle of columns [x0, x1], N at a time.
template <int N>
void tallRowCellsRows(const FaceTriangle& t, std::uint32_t x0, std::uint32_t x1, std::uint32_t res,
                      std::uint32_t first, std::uint32_t count, std::uint32_t* cells) {
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    using U = typename S::U;
    F x[3], y[3];
    for (int j = 0; j < 3; ++j)
        x[j] = S::splat(t.x[j]), y[j] = S::splat(t.y[j]);
    const FaceTriangleLanes<N> p = faceTriangleLanes<N>(x, y, res);
    const I rx0 = S::splat(std::int32_t(x0)), rx1 = S::splat(std::int32_t(x1));
    for (std::uint32_t k = 0; k < count; k += N) {
        const I row = S::laneIndex() + std::int32_t(first + k);
        const U rows = faceRowCellsLanes<N>(p, row, rx0, rx1, res);
        std::uint32_t lanes[N];
        std::memcpy(lanes, &rows, sizeof rows);
        const std::uint32_t n = count - k < std::uint32_t(N) ? count - k : std::uint32_t(N);
        std::memcpy(cells + k, lanes, n * sizeof(std::uint32_t));
    }
}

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
    const FaceTriangleLanes<N> p = faceTriangleLanes<N>(x, y, job.resolution);

    const I rows = y1 - y0 + 1;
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
        const U c = faceRowCellsLanes<N>(p, y0 + k, x0, x1, job.resolution);
        std::memcpy(cells[k], &c, sizeof c);
    }
    for (std::uint32_t m = S::bits(narrow); m != 0; m &= m - 1) {
        const int i = __builtin_ctz(m);
        const std::size_t t = first + std::size_t(i);
        job.rects[t * LightGrid::kMaxFaces + S::lane(U(face), i)].y1 |= FaceRect::kNarrowed;
        FaceRows& out = job.faceRows[t];
        out.tall = S::lane(U(tall), i) ? 1 : 0;
        if (out.tall) {
            for (int j = 0; j < 3; ++j) {
                out.triangle.x[j] = S::lane(x[j], i);
                out.triangle.y[j] = S::lane(y[j], i);
            }
            continue;
        }
        for (int k = 0; k < rowsLane[i]; ++k) {
            out.cells[k][0] = std::uint8_t(cells[k][i]);
            out.cells[k][1] = std::uint8_t(cells[k][i] >> 16);
        }
    }
}
