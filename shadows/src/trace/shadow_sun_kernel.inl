// Included inside an ISA namespace by trace/tile_kernels_isa.cpp; no includes of its own.
// Hard shadows of one directional light for a tile (issue 4, grid/directional_grid.h), in the
// two steps of the point-light kernel (trace/shadow_local_kernel.inl): N pixels at a time,
// facing test, the ray's start moved off the surface towards the light (geometry/hit_offset.h),
// its light-plane cell, and lit at once when it lies upstream of every triangle of the cell;
// then any-hit tests of the rest, N rays of one cell at a time (trace/shadow_batch.inl). The
// expressions are DirectionalGrid's (projectU/V, locate, occluded), operation for operation.

template <int N, class Slot>
void testSunBatch(const DirectionalGrid& grid, const TriangleInput& in, Slot& b, std::uint8_t* lit,
                  const QueryRecorder& rec) {
    using S = Simd<N>;
    using F = typename S::F;
    using U = typename S::U;
    const F x = batchLanes<N>(b.ray[0]), y = batchLanes<N>(b.ray[1]), z = batchLanes<N>(b.ray[2]);
    const F pu = batchLanes<N>(b.ray[3]), pv = batchLanes<N>(b.ray[4]);
    // The start moved along the normal too (the start rule of geometry/hit_offset.h), for the
    // upstream test only.
    const F xs = batchLanes<N>(b.ray[5]), ys = batchLanes<N>(b.ray[6]),
            zs = batchLanes<N>(b.ray[7]);
    const U exclude = batchLanes<N>(b.exclude);
    using M = typename S::M;  // lane masks in mask registers where the ISA has them
    const M active = S::firstLanes(int(b.count));
    M blocked{};
    // The batch's deepest ray start, as the early-lit test computes depth: a start no deeper
    // than a triangle's bound is not blocked by it (the early-lit test's bound). In a
    // distance-ordered grid the cell lists its triangles by ascending listDepth, at most the
    // depth bound of every later entry (grid/distance_order.h), so the first entry whose
    // listDepth is at least every start's depth ends the list; in id order each such entry is
    // skipped by its own bound before its setup is read, as in the point-light batches
    // (trace/shadow_local_kernel.inl). The courtyard under a sun along (-0.4, -1, -0.3), 2
    // threads: shadow -0.48 ms of 7.0; along (0.3, -1, 0.2): -0.14 of 3.9.
    const bool ordered = grid.distanceOrdered();
    float deepest = -INFINITY;
    const glm::vec3 w = grid.direction();
    for (std::uint32_t i = 0; i < b.count; ++i) {
        const float depth = (w.x * b.ray[0][i] + w.y * b.ray[1][i]) + w.z * b.ray[2][i];
        deepest = depth > deepest ? depth : deepest;
    }
    const std::span<const std::uint32_t> ids = grid.cellTriangles(b.cell);
    // The second start equals the first where the light is over ~7 degrees above the surface
    // (no move along the normal, hit_offset.h), and then its upstream test is the first's,
    // bit for bit: a batch without a moved lane skips it (it was +1.0 ms of a 1-thread
    // courtyard frame's 13.8 under a sun 66 degrees high).
    const bool moved = S::anyOf(active & (S::ne(xs, x) | S::ne(ys, y) | S::ne(zs, z)));
    const float* minDepth = grid.triangleMinDepths();
    auto walk = [&](auto movedStarts) {
        for (std::size_t k = 0; k < ids.size(); ++k) {
            const std::uint32_t id = ids[k];
            if (!ordered && deepest <= minDepth[id]) continue;
            if (k + 4 < ids.size()) __builtin_prefetch(&grid.triangle(ids[k + 4]));
            const SunTriangle& t = grid.triangle(id);
            if (ordered && deepest <= t.listDepth) break;
            const F e0 = t.du[0] * (pv - t.bv[0]) - t.dv[0] * (pu - t.bu[0]);
            const F e1 = t.du[1] * (pv - t.bv[1]) - t.dv[1] * (pu - t.bu[1]);
            const F e2 = t.du[2] * (pv - t.bv[2]) - t.dv[2] * (pu - t.bu[2]);
            // Upstream of the ray's start, normal . (p - v0) > slack, and of the start moved
            // along the normal too.
            const F up =
                (t.normal.x * (x - t.v0.x) + t.normal.y * (y - t.v0.y)) + t.normal.z * (z - t.v0.z);
            const F zero = S::splat(0.0f), slack = S::splat(t.slack);
            M hit = active & S::ne(exclude, S::splat(id)) & S::ge(e0, zero) & S::ge(e1, zero) &
                    S::ge(e2, zero) & S::gt(up, slack);
            if constexpr (decltype(movedStarts)::value) {
                const F upMoved = (t.normal.x * (xs - t.v0.x) + t.normal.y * (ys - t.v0.y)) +
                                  t.normal.z * (zs - t.v0.z);
                hit = hit & S::gt(upMoved, slack);
            }
            if (!S::anyOf(hit)) continue;
            if (hasAlpha(in, id)) hit = alphaBlockedLanes<N>(in, id, e0, e1, e2, hit, blocked);
            blocked = blocked | hit;
            if (S::sameLanes(blocked, active)) break;  // every ray of the batch is blocked
        }
    };
    if (moved)
        walk(std::true_type{});
    else
        walk(std::false_type{});
    finishBatch(b, S::bitsOf(blocked), lit, rec, ids.size());
}

template <int N>
void traceSunRows(const TileFrame& frame, const TileRect& rect, TileScratch& s, std::size_t l,
                  const DirectionalGrid& grid) {
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    using U = typename S::U;
    using M = typename S::M;
    constexpr std::uint32_t kLit = 255, kShadowed = 0, kBackground = 128;

    const TriangleInput& in = *frame.triangles;
    const glm::vec3 w = grid.direction(), gu = grid.axisU(), gv = grid.axisV();
    const float testScale = grid.testScale();
    const float minU = grid.minU(), minV = grid.minV(), scaleU = grid.scaleU(),
                scaleV = grid.scaleV();
    const std::uint32_t res = grid.resolution();
    const float resF = float(res);
    const float* cellMin = grid.cellMinima();

    const std::uint32_t stride = s.stride;
    const std::size_t tilePixels = std::size_t(stride) * frame.eyeGrid->tileSize();
    const int width = int(rect.x1 - rect.x0), h = int(rect.y1 - rect.y0);
    std::uint8_t* lit = s.lit.data() + l * tilePixels;
    const I lane = S::laneIndex();
    ShadowBatches<N, 8> batches;
    const QueryRecorder rec(frame, rect, stride, l);  // debug outputs (trace/shadow_query_kind.h)
    auto test = [&](auto& b) { testSunBatch<N>(grid, in, b, lit, rec); };
    // DirectionalGrid's cellCoord: (x - lo) * scale, clamped to [0, res - 1].
    auto cellCoord = [&](F x, float lo, float scale) {
        F c = (x - lo) * scale;
        c = S::max(S::splat(0.0f), c);  // also NaN
        c = c >= resF ? resF - 1.0f : c;
        return S::toInt(c);
    };

    std::uint64_t queries = 0, backFacing = 0, earlyLit = 0, traced = 0;
    for (int y = 0; y < h; ++y) {
        for (int lx = 0; lx < width; lx += N) {
            const std::uint32_t p = std::uint32_t(y) * stride + std::uint32_t(lx);
            const U ids = S::load(s.tri.data() + p);
            const int count = width - lx < N ? width - lx : N;
            const M surface = S::firstLanes(count) & S::ne(ids, S::splat(kNoTriangle));
            U value = S::splat(kBackground);
            if (!S::anyOf(surface)) {
                S::store(lit + p, value);
                if (rec.active())
                    for (int i = 0; i < count; ++i)
                        rec.kind(p + std::uint32_t(i), ShadowQueryKind::kBackground);
                continue;
            }
            const F px = S::load(s.pointX.data() + p), py = S::load(s.pointY.data() + p),
                    pz = S::load(s.pointZ.data() + p);
            const F nx = S::load(s.normalX.data() + p), ny = S::load(s.normalY.data() + p),
                    nz = S::load(s.normalZ.data() + p);
            const M open = surface & S::lt((nx * w.x + ny * w.y) + nz * w.z, S::splat(0.0f));
            queries += S::countOf(surface);
            backFacing += S::countOf(S::andNotOf(open, surface));
            value = S::select(surface, S::splat(kShadowed), value);
            M trace{}, early{};
            I cell = lane & 0;
            F x = S::splat(0.0f), yy = x, z = x, pu = x, pv = x, xs = x, ys = x, zs = x;
            if (S::anyOf(open)) {
                // hitOffset(pointError, maxAbs(point), testScale) with the query's share of the
                // test rounding only (kQueryRounding), then the start of geometry/hit_offset.h
                // towards -w.
                const F pointScale = S::max(S::abs(px), S::max(S::abs(py), S::abs(pz)));
                const F d =
                    (S::load(s.pointError.data() + p) + (4.0f * kUnitRoundoff) * pointScale) +
                    kQueryRounding * testScale;
                const float tx = -w.x, ty = -w.y, tz = -w.z;
                const F cosine = (nx * tx + ny * ty) + nz * tz;
                const F along = S::min(d / cosine, kMaxAlongRay * d);
                const F normal = S::max(S::splat(0.0f), d - along * cosine);
                // The ray is the line through the point, starting at the point moved along it
                // (x, yy, z); an occluder must also lie upstream of hit_offset.h's full start, that
                // moved along the normal too (xs, ys, zs), which keeps the triangles in the
                // point's plane out as before. Moving the ray itself along the normal shifted it
                // sideways by up to d, which for a sun is relative to the receivers' extent:
                // 1.1e-5 at a sun 0.17-0.58 degrees above the surface, across occluder edges the
                // exact ray passes 5.8e-6 and 1.1e-5 from (grid_trace/sun_grazing_*). The
                // upstream test from the moved start alone mixed two lines (a grazing neighbour
                // crossed behind the point shadowed it: the blob's hard-shadow comparison); the
                // moved start's clearance as a slack on the first test alone skipped an occluder
                // near-parallel to the light ("layers", adaptive_resolution_test).
                x = px + along * tx;
                yy = py + along * ty;
                z = pz + along * tz;
                xs = x + normal * nx;
                ys = yy + normal * ny;
                zs = z + normal * nz;
                pu = (gu.x * x + gu.y * yy) + gu.z * z;
                pv = (gv.x * x + gv.y * yy) + gv.z * z;
                cell =
                    cellCoord(pv, minV, scaleV) * std::int32_t(res) + cellCoord(pu, minU, scaleU);
                cell = S::select(open, cell, lane & 0);
                early = open & S::le((w.x * x + w.y * yy) + w.z * z, S::gather(cellMin, cell));
                trace = S::andNotOf(early, open);
                earlyLit += S::countOf(early);
                traced += S::countOf(trace);
                value = S::select(early, S::splat(kLit), value);
            }
            // Stored before the traced lanes join their batches (which may run at once).
            S::store(lit + p, value);
            if (rec.active())
                recordDecided<N>(
                    rec, p, count, S::vectorOf(surface), S::vectorOf(S::andNotOf(open, surface)),
                    S::vectorOf(early), S::vectorOf(trace),
                    [&](int i) { return grid.cellTriangles(S::lane(U(cell), i)).size(); });
            if (S::anyOf(trace)) {
                const F ray[8] = {x, yy, z, pu, pv, xs, ys, zs};
                batches.addLanes(S::bitsOf(trace), U(cell), ray, ids, p, test);
            }
        }
    }
    batches.flush(test);

    s.shadowQueries += queries;
    s.shadowBackFacing += backFacing;
    s.shadowEarlyLit += earlyLit;
    s.shadowTraced += traced;
    storeMaskRows<N>(frame, rect, l, lit, stride);
}
