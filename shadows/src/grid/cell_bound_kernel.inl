// Included inside an ISA namespace by grid/grid_kernels_isa.cpp; no includes of its own.
// The distance bounds of a light grid's cells that keep their nearest triangle
// (LightGrid::boundCells), N cells of one face row at a time: each of the first
// kCellPlaneBounded entries of a list bounded by its plane over the cell's directions as well
// as by its nearest point (grid/cell_plane_bound.h), the least of the later entries' nearest
// points, and which entry is nearest. Scalar, this was 1.4% of a 1-thread Sponza frame against
// the 0.5% of the nearest-point bound alone. Every lane runs the one-lane instance's operations
// in the same order, so all widths agree bit for bit.

template <int N>
void cellBoundRows(const CellBoundJob& job, std::uint32_t column, std::uint32_t count) {
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    using U = typename S::U;
    using M = typename S::M;
    const LightFace& face = job.face;
    // The setups' normals and dets, gathered in place: a packed copy written by the setup step
    // cost that step more (+0.3% of a 1-thread Sponza frame) than it saved here (0.1%).
    static_assert(
        sizeof(LightTriangle) % sizeof(float) == 0 &&
            offsetof(LightTriangle, det) == offsetof(LightTriangle, normal) + 3 * sizeof(float),
        "LightTriangle is gathered as floats, its det after its normal");
    constexpr std::int32_t kSetupFloats = std::int32_t(sizeof(LightTriangle) / sizeof(float));
    const float* planes = reinterpret_cast<const float*>(job.setups) +
                          offsetof(LightTriangle, normal) / sizeof(float);
    static_assert(kCellPlaneBounded == 2, "the kernel bounds the first two entries by plane");
    const F inf = S::splat(INFINITY), zero = S::splat(0.0f);
    const F y0 = S::splat(job.y0), y1 = S::splat(job.y1);
    const float myScalar = job.y0 > 0.0f ? job.y0 : (job.y1 < 0.0f ? -job.y1 : 0.0f);
    const F my2 = S::splat(myScalar * myScalar);
    const I lane = S::laneIndex();
    const std::uint32_t lastColumn = job.resolution - 1;
    for (std::uint32_t k = 0; k < count; k += N) {
        const int n = count - k < std::uint32_t(N) ? int(count - k) : N;
        const std::uint32_t col = column + k, cell = job.rowStart + col;
        // List starts and ends; the band's last list ends at `stop`, not at the next start
        // (the next band's, which may still be being written).
        std::uint32_t begin[N], end[N];
        float x0s[N], x1s[N];
        for (int i = 0; i < N; ++i) {
            const int j = i < n ? i : 0;
            begin[i] = job.start[cell + std::uint32_t(j)];
            end[i] = cell + std::uint32_t(j) + 1 < job.end ? job.start[cell + std::uint32_t(j) + 1]
                                                           : job.stop;
            x0s[i] = job.lowEdges[col + std::uint32_t(j)];
            x1s[i] = job.highEdges[col + std::uint32_t(j) + 1];
        }
        U first, last;
        F x0, x1;
        std::memcpy(&first, begin, sizeof first);
        std::memcpy(&last, end, sizeof last);
        std::memcpy(&x0, x0s, sizeof x0);
        std::memcpy(&x1, x1s, sizeof x1);
        const I length = I(last - first);
        const M valid = S::firstLanes(n);
        const M one = valid & S::ge(length, I{} + 1), two = valid & S::ge(length, I{} + 2);
        F nearest = inf, others = inf;
        U nearestId = S::splat(kNoNearestTriangle);
        if (S::anyOf(one)) {
            // Lanes without the entry read the first lane's, whose list has at least one.
            const U safe = S::splat(S::lane(first, __builtin_ctz(S::bitsOf(one))));
            const U id0 = S::select(one, first, safe);
            const U id1 = S::select(two, first + 1u, safe);
            const U t0 = U(S::gatherInt(reinterpret_cast<const std::int32_t*>(job.items), I(id0)));
            const U t1 = U(S::gatherInt(reinterpret_cast<const std::int32_t*>(job.items), I(id1)));
            // The length of the rectangle's point nearest the axis (grid/cell_plane_bound.h).
            const F mx =
                S::select(S::gt(x0, zero), x0, S::select(S::lt(x1, zero), zero - x1, zero));
            const F minLength = S::sqrt((1.0f + mx * mx) + my2) * kCellShrink;
            const I columnIndex = lane + std::int32_t(col);
            const M border =
                job.borderRow
                    ? valid
                    : (job.borderColumns ? S::eq(columnIndex, I{}) |
                                               S::eq(columnIndex, I{} + std::int32_t(lastColumn))
                                         : M{});
            auto bound = [&](U id) {
                const F d = S::gather(job.distance, I(id));
                const I at = I(id) * kSetupFloats;
                const F nx = S::gather(planes, at), ny = S::gather(planes + 1, at),
                        nz = S::gather(planes + 2, at), det = S::gather(planes + 3, at);
                // The plane bound of grid/cell_plane_bound.h: B's terms in the face's frame.
                const F nu = (nx * face.u.x + ny * face.u.y) + nz * face.u.z;
                const F nv = (nx * face.v.x + ny * face.v.y) + nz * face.v.z;
                const F nw = (nx * face.w.x + ny * face.w.y) + nz * face.w.z;
                const F l1 = (S::abs(nx) + S::abs(ny)) + S::abs(nz);
                const F margin = kCellRelativeMargin *
                                 (l1 + ((S::abs(nu) + S::abs(nv)) + S::abs(nw))) *
                                 (1.0f + job.extent);
                const F top = ((nw + S::max(x0 * nu, x1 * nu)) + S::max(y0 * nv, y1 * nv)) + margin;
                const F planeBound = det * minLength / top * kCellShrink;
                // top <= 0: no ray of the cell is blocked; NaN (no inserted triangle has one)
                // leaves the nearest-point bound.
                const F plane =
                    S::select(S::gt(top, zero), planeBound, S::select(S::le(top, zero), inf, zero));
                return S::select(border, d, S::select(S::gt(plane, d), plane, d));
            };
            const F b0 = bound(t0), b1 = S::select(two, bound(t1), inf);
            const M second = S::lt(b1, b0);
            nearest = S::select(one, S::select(second, b1, b0), inf);
            others = S::select(one, S::select(second, b0, b1), inf);
            nearestId = S::select(one, S::select(second, t1, t0), nearestId);
        }
        // The later entries by their nearest points: the least is among those of the first
        // one's key (listMinimum).
        const M more = valid & S::ge(length, I{} + std::int32_t(kCellPlaneBounded + 1));
        if (S::anyOf(more)) {
            float rest[N];
            for (int i = 0; i < N; ++i)
                rest[i] = INFINITY;
            for (std::uint32_t m = S::bitsOf(more); m != 0; m &= m - 1) {
                const int i = __builtin_ctz(m);
                rest[i] = listMinimum(job.items + begin[i] + kCellPlaneBounded, job.items + end[i],
                                      job.distance, true);
            }
            F r;
            std::memcpy(&r, rest, sizeof r);
            const M lower = more & S::lt(r, nearest);
            others = S::select(lower, r, S::select(more & S::lt(r, others), r, others));
            nearest = S::select(lower, r, nearest);
            nearestId = S::select(lower, S::splat(kNoNearestTriangle), nearestId);
        }
        S::storeFirst(job.cellMin + cell, nearest, n);
        S::storeFirst(job.nearest + cell, nearestId, n);
        S::storeFirst(job.others + cell, others, n);
    }
}
