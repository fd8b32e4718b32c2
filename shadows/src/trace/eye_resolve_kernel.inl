// Included inside an ISA namespace by trace/tile_kernels_isa.cpp; no includes of its own.
// The resolve step after the eye rays of a tile: for every hit, barycentrics from the triangle's
// edge functions (over the plane function: the accurate denominator, geometry/triangle_setup.h),
// the world point from barycentrics (it stays on its triangle's plane far better than
// eye + t * d would), the eye-facing normal, the point's error bound (geometry/hit_offset.h),
// and the depth and triangle-id outputs (only those in a visibility frame, TileFrame::shadows
// false). N pixels of a row at a time; a pixel's triangle data is loaded once per distinct
// triangle of the N pixels when they hold one or two (simd/lane_groups.inl), else gathered.
// Every lane runs the scalar expression's IEEE operations in the same order, so all widths
// agree bit for bit.

template <int N>
void resolveRows(const TileFrame& frame, const TileRect& rect, TileScratch& s) {
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    using U = typename S::U;
    using M = typename S::M;
    static_assert(sizeof(EyeTriangle) % sizeof(float) == 0, "EyeTriangle is gathered as floats");
    constexpr int kSetupFloats = int(sizeof(EyeTriangle) / sizeof(float));
    constexpr int kC0 = int(offsetof(EyeTriangle, c0) / sizeof(float));
    constexpr int kCx = int(offsetof(EyeTriangle, cx) / sizeof(float));
    constexpr int kCy = int(offsetof(EyeTriangle, cy) / sizeof(float));
    constexpr int kNormal = int(offsetof(EyeTriangle, normal) / sizeof(float));

    const EyeView& view = *frame.view;
    const FrameOutput& out = *frame.output;
    const float* setup = reinterpret_cast<const float*>(frame.eyeGrid->triangles());
    const float* positions = reinterpret_cast<const float*>(frame.triangles->positions);
    const std::uint32_t stride = s.stride;
    const int w = int(rect.x1 - rect.x0), h = int(rect.y1 - rect.y0);
    const I lane = S::laneIndex();
    const F laneF = S::toFloat(lane);
    const F inf = S::splat(INFINITY);

    for (int y = 0; y < h; ++y) {
        const float py = float(int(rect.y0) + y) + 0.5f;
        // The image-plane offset of the row, as EyeView::direction computes it.
        const float rowUp = (py - view.halfHeight) * view.pixelSize;
        for (int lx = 0; lx < w; lx += N) {
            const std::uint32_t p = std::uint32_t(y) * stride + std::uint32_t(lx);
            const U ids = S::load(s.tri.data() + p);
            const int count = w - lx < N ? w - lx : N;
            const M hit = S::firstLanes(count) & S::ne(ids, S::splat(kNoTriangle));
            const std::size_t o = std::size_t(int(rect.y0) + y) * view.width + rect.x0 + lx;
            // The images are written once and not read back in the frame: streamed
            // (Simd::streamFirst, fenced before the task ends).
            if (!S::anyOf(hit)) {
                if (out.depth) S::streamFirst(out.depth + o, inf, count);
                if (out.triangleIds) S::streamFirst(out.triangleIds + o, ids, count);
                continue;
            }
            const F px = (S::splat(float(int(rect.x0) + lx)) + laneF) + 0.5f;
            if (out.depth) {
                // |direction(px, py)| of EyeView, component by component.
                const F right = (px - view.halfWidth) * view.pixelSize;
                F d2 = S::splat(0.0f);
                for (int c = 0; c < 3; ++c) {
                    const F dc = (view.forward[c] + right * view.right[c]) - rowUp * view.up[c];
                    d2 = c == 0 ? dc * dc : d2 + dc * dc;
                }
                const F depth = S::select(hit, S::load(s.t.data() + p) * S::sqrt(d2), inf);
                S::streamFirst(out.depth + o, depth, count);
            }
            if (out.triangleIds) S::streamFirst(out.triangleIds + o, ids, count);
            if (!frame.shadows) continue;  // a visibility frame: no query or shading reads more

            // Lanes without a hit read another lane's triangle and are never used. Two groups,
            // both always selected, then a gather: measured best here (simd/lane_groups.inl).
            const LaneGroups<N, 2, true> tris(ids, hit);
            auto setupField = [&](int k) { return tris.field(setup, kSetupFloats, k); };
            auto vertexField = [&](int k) { return tris.field(positions, 9, k); };

            F e[4];
            for (int i = 0; i < 4; ++i)
                e[i] = (setupField(kC0 + i) + py * setupField(kCy + i)) + px * setupField(kCx + i);
            // The point from the vertex of the largest weight, v_k + (b_i (v_i - v_k) + b_j
            // (v_j - v_k)), with every weight from its own edge function. It lies on the plane
            // for any weights, so their errors only move it within the plane, by those of the
            // two small weights times their edges. The form b0 v0 + b1 v1 + b2 v2 with
            // b0 = 1 - b1 - b2 moved a point 1.7e-6 within a 14.8-long triangle near its small
            // vertex (an ulp of 1 in b1, times the edge), across an occluder's shadow edge that
            // the exact point misses (tests/fuzz_corpus/grid_trace/huge_receiver_point_in_plane);
            // b0 from its own edge function in that form broke translation invariance instead
            // (the weights then miss a sum of 1, moving the point by that times the vertices).
            const F inv = 1.0f / e[3];
            const F b0 = e[0] * inv, b1 = e[1] * inv, b2 = e[2] * inv;
            const M base1 = S::gt(b1, b0) & S::ge(b1, b2);
            const M base2 = S::andNotOf(base1, S::gt(b2, b0));
            const M base0 = S::andNotOf(base1 | base2, S::firstLanes(N));
            // The two other vertices: a is v1 when the base is v0, else v0; b is v1 when the
            // base is v2, else v2.
            const F wa = S::select(base0, b1, b0), wb = S::select(base2, b1, b2);
            const F awa = S::abs(wa), awb = S::abs(wb);
            F error = S::splat(0.0f);
            float* pointOut[3] = {s.pointX.data(), s.pointY.data(), s.pointZ.data()};
            float* normalOut[3] = {s.normalX.data(), s.normalY.data(), s.normalZ.data()};
            for (int c = 0; c < 3; ++c) {
                const F v0 = vertexField(c), v1 = vertexField(3 + c), v2 = vertexField(6 + c);
                const F vk = S::select(base1, v1, S::select(base2, v2, v0));
                const F da = S::select(base0, v1, v0) - vk, db = S::select(base2, v1, v2) - vk;
                S::store(pointOut[c] + p, vk + (wa * da + wb * db));
                const F n = setupField(kNormal + c);
                S::store(normalOut[c] + p, n);
                // Off the plane only rounding moves it (PBRT 3.9's model): the differences,
                // products and their sum, gamma(3) of |b_a| |d_a| + |b_b| |d_b|, and the last
                // sum, gamma(1) of |v_k| plus that sum; bounded with one gamma more of each.
                const F bound =
                    gamma(2) * S::abs(vk) + gamma(5) * (awa * S::abs(da) + awb * S::abs(db));
                error = c == 0 ? S::abs(n) * bound : error + S::abs(n) * bound;
            }
            S::store(s.bary1.data() + p, b1);
            S::store(s.bary2.data() + p, b2);
            S::store(s.pointError.data() + p, error);
        }
    }
    S::streamFence();
}
