// Included inside an ISA namespace by trace/tile_kernels_isa.cpp; no includes of its own.
// Hard shadows of one point or spot light for a tile (paper 5.2), in two steps.
//
// 1. N pixels of a row at a time: a surface facing away from the light, or out of its range or
//    cone, is shadowed without a ray; otherwise the ray starts at the hit moved off its plane
//    along the ray (geometry/hit_offset.h), is located in the light grid (the cube face by the
//    largest component, selected not computed, as LightGrid::locate does), and is lit at once
//    when it ends nearer the light than any triangle of its cell can block it (the cell's bound,
//    or for a ray from the cell's nearest triangle the bound of the others: it is not tested
//    against its own).
// 2. The remaining rays are any-hit tested against their cell's triangles N rays at a time,
//    gathered by cell in open batches (trace/shadow_batch.inl); a batch stops at the first
//    triangle after which all its rays are blocked.
// The spot cone is decided on the unmoved point: the moved ray's cell is clamped to the face,
// which covers the cone, so a point just inside the cone edge is not shadowed by its offset.
// Any order of the rays and triangles gives the same answers: each is a boolean OR.

template <int N, class Slot>
void testLocalBatch(const LightGrid& grid, const TriangleInput& in, Slot& b, std::uint8_t* lit,
                    const QueryRecorder& rec, BlockerMemo& memo) {
    using S = Simd<N>;
    using F = typename S::F;
    using U = typename S::U;
    const F qx = batchLanes<N>(b.ray[0]), qy = batchLanes<N>(b.ray[1]),
            qz = batchLanes<N>(b.ray[2]);
    const U exclude = batchLanes<N>(b.exclude);
    using M = typename S::M;  // lane masks in mask registers where the ISA has them
    const M active = S::firstLanes(int(b.count));
    M blocked{};
    // The batch's longest ray, squared as the early-lit test squares it: a triangle at
    // distance d does not block a ray with |q|^2 < d^2 (the early-lit test's bound). In a
    // distance-ordered grid the cell lists its triangles by ascending listDistance, which is at
    // most the distance of each later entry (grid/distance_order.h), so the first entry past
    // every ray ends the list. In id order each entry beyond every ray is skipped by its own
    // bound, read from the per-triangle array (in L2) before its setup (scattered, mostly from
    // L3): on the courtyard 36% of the 491k entries a frame walks lie beyond the batch's rays.
    // Shadow pass at 2 threads (frames interleaved in one process): courtyard -0.12 ms of 6.5,
    // the walkthrough's four lights at 1280x720 -0.71 of 13.3 (its sun's skip included), the
    // 69k bunny -0.57 of 5.2. Reading the bound ahead to prefetch only near setups: +0.1 ms.
    const bool ordered = grid.distanceOrdered();
    float reach2 = 0.0f;
    for (std::uint32_t i = 0; i < b.count; ++i) {
        const float x = b.ray[0][i], y = b.ray[1][i], z = b.ray[2][i];
        const float len2 = (x * x + y * y) + z * z;
        reach2 = len2 > reach2 ? len2 : reach2;
    }
    // Blocks the batch's rays that triangle `id` blocks; true once all are blocked.
    auto test = [&](std::uint32_t id, const LightTriangle& t) {
        // glm::dot's order: (x x' + y y') + z z'.
        const F e0 = (qx * t.edge[0].x + qy * t.edge[0].y) + qz * t.edge[0].z;
        const F e1 = (qx * t.edge[1].x + qy * t.edge[1].y) + qz * t.edge[1].z;
        const F e2 = (qx * t.edge[2].x + qy * t.edge[2].y) + qz * t.edge[2].z;
        const F plane = (qx * t.normal.x + qy * t.normal.y) + qz * t.normal.z;
        // t = det / (q . normal) < 1, without the division.
        const F zero = S::splat(0.0f);
        M hit = active & S::ne(exclude, S::splat(id)) & S::ge(e0, zero) & S::ge(e1, zero) &
                S::ge(e2, zero) & S::lt(S::splat(t.det), plane);
        if (!S::anyOf(hit)) return false;
        if (hasAlpha(in, id)) hit = alphaBlockedLanes<N>(in, id, e0, e1, e2, hit, blocked);
        blocked = blocked | hit;
        return S::sameLanes(blocked, active);  // every ray of the batch is blocked
    };
    const std::span<const std::uint32_t> ids = grid.cellTrianglesAt(b.cell);
    const std::uint32_t m = b.cell % BlockerMemo::kSlots;
    bool done = false;
    if (memo.cell[m] == b.cell) {
        const std::uint32_t id = memo.triangle[m];
        done = test(id, grid.triangle(id));
    }
    const float* minDistance = grid.triangleMinDistances();
    for (std::size_t k = 0; k < ids.size() && !done; ++k) {
        const std::uint32_t id = ids[k];
        if (!ordered && reach2 < minDistance[id] * minDistance[id]) continue;
        // Setups are indexed by triangle id, so a cell's are scattered over the array: fetch
        // a few ahead (measured on the courtyard: the loads of the setups were the hot spot).
        if (k + 4 < ids.size()) __builtin_prefetch(&grid.triangle(ids[k + 4]));
        const LightTriangle& t = grid.triangle(id);
        if (ordered && reach2 < t.listDistance * t.listDistance) break;
        if (test(id, t)) {
            memo.cell[m] = b.cell;
            memo.triangle[m] = id;
            done = true;
        }
    }
    finishBatch(b, S::bitsOf(blocked), lit, rec, ids.size());
}

template <int N, bool kKeepsNearest>
void traceLocalRows(const TileFrame& frame, const TileRect& rect, TileScratch& s, std::size_t l,
                    const LightGrid& grid) {
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    using U = typename S::U;
    using M = typename S::M;
    constexpr std::uint32_t kLit = 255, kShadowed = 0, kBackground = 128;

    const Light& light = frame.lights[l];
    const TriangleInput& in = *frame.triangles;
    const float range2 = light.range > 0.0f ? light.range * light.range : INFINITY;
    const bool cube = grid.faceCount() == 6, spot = light.type == LightType::kSpot;
    const SpotCone& cone = grid.cone();
    const glm::vec3 lp = grid.position();
    const float extent = grid.extent();
    const std::uint32_t res = grid.resolution(), cellsPerFace = grid.cellsPerFace();
    const float resF = float(res);
    const LightFace& face0 = grid.face(0);
    const float* cellMin = grid.cellMinima();
    // The bound of the cell's other triangles, for rays from a point of its nearest one: only
    // some grids keep a nearest triangle (LightGrid::boundCells), and only rays the first bound
    // leaves to trace gather it.
    const std::uint32_t* cellNearest = grid.cellNearestTriangles();
    const float* cellOtherMin = grid.cellOtherMinima();

    const std::uint32_t stride = s.stride;
    const std::size_t tilePixels = std::size_t(stride) * frame.eyeGrid->tileSize();
    const int w = int(rect.x1 - rect.x0), h = int(rect.y1 - rect.y0);
    std::uint8_t* lit = s.lit.data() + l * tilePixels;
    const I lane = S::laneIndex();
    ShadowBatches<N, 3> batches;
    const QueryRecorder rec(frame, rect, stride, l);  // debug outputs (trace/shadow_query_kind.h)
    BlockerMemo memo;
    auto test = [&](auto& b) { testLocalBatch<N>(grid, in, b, lit, rec, memo); };

    // A cell coordinate as LightGrid's cellCoord: (x / extent + 1) / 2 * res, clamped. A cube
    // face's extent is 1, and x / 1 is x: no division there.
    const bool unitExtent = extent == 1.0f;
    auto cellCoord = [&](F x) {
        F c = (((unitExtent ? x : x / extent) + 1.0f) * 0.5f) * resF;
        c = S::max(S::splat(0.0f), c);  // also NaN
        c = c >= resF ? resF - 1.0f : c;
        return S::toInt(c);
    };
    std::uint64_t queries = 0, backFacing = 0, earlyLit = 0, traced = 0;
    for (int y = 0; y < h; ++y) {
        for (int lx = 0; lx < w; lx += N) {
            const std::uint32_t p = std::uint32_t(y) * stride + std::uint32_t(lx);
            const U ids = S::load(s.tri.data() + p);
            const int count = w - lx < N ? w - lx : N;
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
            const F qx0 = px - lp.x, qy0 = py - lp.y, qz0 = pz - lp.z;  // light to surface
            const F facing = (nx * qx0 + ny * qy0) + nz * qz0;
            const F len2 = (qx0 * qx0 + qy0 * qy0) + qz0 * qz0;
            const F zero = S::splat(0.0f);
            M open = surface & S::lt(facing, zero) & S::le(len2, S::splat(range2));
            if (spot) {
                const F d = (cone.axis.x * qx0 + cone.axis.y * qy0) + cone.axis.z * qz0;
                open = open & S::gt(d, zero) & S::ge(d, cone.cosHalfAngle * S::sqrt(len2));
            }
            queries += S::countOf(surface);
            backFacing += S::countOf(surface & S::ge(facing, zero));
            value = S::select(surface, S::splat(kShadowed), value);
            M trace{}, early{};
            I cell = lane & 0;
            F qx = zero, qy = qx, qz = qx;
            if (S::anyOf(open)) {
                // hitOffset(pointError, maxAbs(point), maxAbs(q0)) with the query's share of the
                // test rounding only (kQueryRounding), then the start of geometry/hit_offset.h.
                const F pointScale = S::max(S::abs(px), S::max(S::abs(py), S::abs(pz)));
                const F testScale = S::max(S::abs(qx0), S::max(S::abs(qy0), S::abs(qz0)));
                const F d =
                    (S::load(s.pointError.data() + p) + (4.0f * kUnitRoundoff) * pointScale) +
                    kQueryRounding * testScale;
                const F len = S::sqrt(len2);
                const F tx = -qx0 / len, ty = -qy0 / len, tz = -qz0 / len;
                const F cosine = (nx * tx + ny * ty) + nz * tz;
                // Along the ray at most kMaxAlongRay offsets and kStartSkip of the segment
                // (geometry/hit_offset.h), the rest along the normal.
                const F along = S::min(S::min(d / cosine, kMaxAlongRay * d), kStartSkip * len);
                const F normal = S::max(S::splat(0.0f), d - along * cosine);
                qx = ((px + along * tx) + normal * nx) - lp.x;
                qy = ((py + along * ty) + normal * ny) - lp.y;
                qz = ((pz + along * tz) + normal * nz) - lp.z;
                // The face and the face coordinates (u, v, depth).
                I faceIndex = lane & 0;
                F u, v, depth;
                if (cube) {
                    const F ax = S::abs(qx), ay = S::abs(qy), az = S::abs(qz);
                    const I kx = (ax >= ay) & (ax >= az);
                    const I ky = S::andNot(kx, ay >= az);
                    const F qk = kx ? qx : (ky ? qy : qz);
                    u = kx ? qy : (ky ? qz : qx);
                    v = kx ? qz : (ky ? qx : qy);
                    const I negative = qk < 0.0f;
                    depth = negative ? -qk : qk;
                    faceIndex = (kx ? lane & 0 : (ky ? (lane & 0) + 2 : (lane & 0) + 4)) +
                                (negative ? (lane & 0) + 1 : lane & 0);
                    open = open & S::ne(qk, zero);  // q == 0: no direction (LightGrid::locate)
                } else {
                    u = (face0.u.x * qx + face0.u.y * qy) + face0.u.z * qz;
                    v = (face0.v.x * qx + face0.v.y * qy) + face0.v.z * qz;
                    depth = (face0.w.x * qx + face0.w.y * qy) + face0.w.z * qz;
                    open = open & S::gt(depth, zero);
                }
                cell = faceIndex * std::int32_t(cellsPerFace) +
                       cellCoord(v / depth) * std::int32_t(res) + cellCoord(u / depth);
                cell = S::select(open, cell, lane & 0);
                const F m = S::gather(cellMin, cell);
                const F reach = (qx * qx + qy * qy) + qz * qz;
                early = open & S::lt(reach, m * m);
                if (kKeepsNearest && !S::sameLanes(early, open)) {
                    const U nearest =
                        U(S::gatherInt(reinterpret_cast<const std::int32_t*>(cellNearest), cell));
                    const F others = S::gather(cellOtherMin, cell);
                    early = early | (open & S::eq(nearest, ids) & S::lt(reach, others * others));
                }
                trace = S::andNotOf(early, open);
                earlyLit += S::countOf(early);
                traced += S::countOf(trace);
                value = S::select(early, S::splat(kLit), value);
            }
            // Stored before the traced lanes join their batches: a batch may be tested (and
            // write its lanes) right away.
            S::store(lit + p, value);
            if (rec.active())
                recordDecided<N>(rec, p, count, S::vectorOf(surface), I(facing >= 0.0f),
                                 S::vectorOf(early), S::vectorOf(trace), [&](int i) {
                                     return grid.cellTrianglesAt(S::lane(U(cell), i)).size();
                                 });
            if (S::anyOf(trace)) {
                const F ray[3] = {qx, qy, qz};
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
