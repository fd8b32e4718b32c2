// Included inside an ISA namespace by trace/tile_kernels_isa.cpp; no includes of its own.
// The lanes run the scalar code's exact IEEE operations in the same order, (c0 + py * cy) +
// px * cx and det / plane (contraction off), so every width gives bit-identical hits — and a
// shared edge still evaluates to exactly opposite values in its two triangles (no cracks).

// Alpha-masked triangles (kAlpha) look up their mask (trace/alpha_lanes.inl) in every lane
// that would otherwise take the hit: only those lookups are counted in `lookups`, as an eye
// ray tests the mask only where the triangle is the nearest so far.
template <int N, bool kAlpha = false>
void rasterizeRows(const EyeTriangle& et, std::uint32_t id, const TileRect& rect,
                   std::uint32_t stride, float* t, std::uint32_t* tri,
                   const TriangleInput* alpha = nullptr, std::uint64_t* lookups = nullptr) {
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    using M = typename S::M;
    const int x0 = et.x0 > int(rect.x0) ? et.x0 : int(rect.x0);
    const int x1 = et.x1 < int(rect.x1) - 1 ? et.x1 : int(rect.x1) - 1;
    const int y0 = et.y0 > int(rect.y0) ? et.y0 : int(rect.y0);
    const int y1 = et.y1 < int(rect.y1) - 1 ? et.y1 : int(rect.y1) - 1;
    if (x0 > x1 || y0 > y1) return;
    // Tile-local columns; vectors start at a multiple of N so they stay inside the padded row.
    const int lx0 = x0 - int(rect.x0), lx1 = x1 - int(rect.x0);
    const int ax0 = lx0 & ~(N - 1);
    const I lane = S::laneIndex();
    const F laneF = S::toFloat(lane);
    const typename S::U idv = S::splat(id);
    // The mask, uvs and size class of an alpha-tested triangle, once for all its vectors.
    struct NoAlpha {};
    using Alpha = std::conditional_t<kAlpha, AlphaTriangle, NoAlpha>;
    const Alpha alphaTri = [&] {
        if constexpr (kAlpha)
            return AlphaTriangle(*alpha, id);
        else
            return NoAlpha{};
    }();
    for (int y = y0; y <= y1; ++y) {
        const float py = float(y) + 0.5f;
        const float r0 = et.c0[0] + py * et.cy[0];
        const float r1 = et.c0[1] + py * et.cy[1];
        const float r2 = et.c0[2] + py * et.cy[2];
        const float r3 = et.c0[3] + py * et.cy[3];
        float* tRow = t + std::size_t(y - int(rect.y0)) * stride;
        std::uint32_t* idRow = tri + std::size_t(y - int(rect.y0)) * stride;
        for (int lx = ax0; lx <= lx1; lx += N) {
            // float(x) + 0.5f per lane: integers below 2^24 add exactly.
            const F px = (S::splat(float(lx + int(rect.x0))) + laneF) + 0.5f;
            const F e0 = r0 + px * et.cx[0];
            const F e1 = r1 + px * et.cx[1];
            const F e2 = r2 + px * et.cx[2];
            const F plane = r3 + px * et.cx[3];
            const F tt = et.det / plane;
            const F old = S::load(tRow + lx);
            const F zero = S::splat(0.0f);
            const I col = lane + lx;
            M hit = S::ge(col, I{} + lx0) & S::le(col, I{} + lx1) & S::ge(e0, zero) &
                    S::ge(e1, zero) & S::ge(e2, zero) & S::gt(plane, zero) & S::lt(tt, old);
            if constexpr (kAlpha) {
                if (!S::anyOf(hit)) continue;
                *lookups += S::countOf(hit);
                hit = alphaSolidLanes<N>(*alpha, id, alphaTri, e0, e1, e2, hit);  // alpha_lanes.inl
            }
            S::store(tRow + lx, S::select(hit, tt, old));
            const typename S::U oldId = S::load(idRow + lx);
            S::store(idRow + lx, S::select(hit, idv, oldId));
        }
    }
}

// The farthest hit the tile's buffers hold (infinity while a pixel has none), the occlusion
// test's other side (trace/eye_tile.cpp). Rows are `stride` long, a multiple of N, and their
// columns from w on hold 0 (traceEyeTile), so whole vectors are read. Four maxima in flight:
// one chain of dependent maxima made the scan cost more than the culling saved.
template <int N>
float farthestRows(const float* t, std::uint32_t stride, std::uint32_t h) {
    using S = Simd<N>;
    using F = typename S::F;
    F far[4] = {S::splat(0.0f), S::splat(0.0f), S::splat(0.0f), S::splat(0.0f)};
    const std::size_t count = std::size_t(stride) * h;
    std::size_t i = 0;
    for (; i + 4 * N <= count; i += 4 * N) {
        for (int k = 0; k < 4; ++k)
            far[k] = S::max(far[k], S::load(t + i + k * N));
        // A pixel without a hit so far (the sky of an outdoor view) ends the scan.
        if (S::any(S::max(S::max(far[0], far[1]), S::max(far[2], far[3])) == INFINITY))
            return INFINITY;
    }
    for (; i < count; i += N)
        far[0] = S::max(far[0], S::load(t + i));
    const F all = S::max(S::max(far[0], far[1]), S::max(far[2], far[3]));
    float m = 0.0f;
    for (int k = 0; k < N; ++k)
        m = std::max(m, S::lane(all, k));
    return m;
}
