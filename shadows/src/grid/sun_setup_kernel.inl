// Included inside an ISA namespace by grid/grid_kernels_isa.cpp; no includes of its own.
// A directional light's setup step, N triangles at a time: usability, the rounded plane
// (geometry/plane_rounding.h), back-face culling of closed meshes, the projection onto the
// light plane, the depth bound, the cell rectangle and the any-hit setup of each inserted
// triangle. Every lane runs the same operations in the same order, so every width writes the
// same setups; the one-lane instance is the scalar build. It was a scalar loop, ~2.6 ms of a
// 1-thread courtyard frame under a sun (perf: the loop and its rounded plane, 6% of it).
// The constants' reasons are at their definitions in grid/grid_kernels.h.

template <int N>
void sunSetupRows(const SunSetupJob& job, std::size_t begin, std::size_t end) {
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    using U = typename S::U;
    using D = typename S::D;
    const TriangleInput& in = *job.input;
    const std::uint32_t res = job.resolution;
    const I lane = S::laneIndex();
    if (job.empty) {
        for (std::size_t t = begin; t < end; ++t)
            job.refCount[t] = 0;
        return;
    }

    // glm::dot's order: (x x' + y y') + z z'.
    auto dot = [](const glm::vec3& a, const F(&p)[3]) {
        return (a.x * p[0] + a.y * p[1]) + a.z * p[2];
    };
    // The range of three coordinates grown by kBoundsGrowth relative to `extent` and their
    // sizes (grid/light_face_rect.h): the kernel's edge tests accept points a few ulps outside
    // the triangle, and a cell boundary passing between such a point and the vertex must not
    // leave the cell out (tests/shadows/directional_grid_test.cpp, DirectionalGridRounding).
    auto grownRange = [](const F(&c)[3], float extent, F& lo, F& hi) {
        const F growth = kBoundsGrowth * (((extent + S::abs(c[0])) + S::abs(c[1])) + S::abs(c[2]));
        lo = S::minNum(c[0], S::minNum(c[1], c[2])) - growth;
        hi = S::maxNum(c[0], S::maxNum(c[1], c[2])) + growth;
    };
    // DirectionalGrid::locate's cell coordinate: 0 below (and for NaN), res - 1 above.
    auto cellCoord = [&](F x, float lo, float scale) {
        const F c = (x - lo) * scale;
        const I positive = c > 0.0f, over = c >= float(res);
        const I inRange = S::andNot(over, positive);
        const I cell = S::toInt(inRange ? c : S::splat(0.0f));
        return over ? S::splat(std::int32_t(res - 1)) : (inRange ? cell : lane & 0);
    };
    auto maxAbsV = [](const F(&p)[3]) {
        return S::maxNum(S::abs(p[0]), S::maxNum(S::abs(p[1]), S::abs(p[2])));
    };

    for (std::size_t first = begin; first < end; first += N) {
        const int count = end - first < std::size_t(N) ? int(end - first) : N;
        // The outputs of the triangles kSetupWriteAhead on (grid/prefetch_for_write.h).
        if (first + kSetupWriteAhead < end) {
            const std::size_t t = first + kSetupWriteAhead, k = std::min<std::size_t>(N, end - t);
            prefetchForWrite(job.setup + t, k * sizeof(SunTriangle));
            prefetchForWrite(job.rect + 4 * t, k * 4 * sizeof(std::uint32_t));
            prefetchForWrite(job.refCount + t, k * sizeof(std::uint32_t));
            prefetchForWrite(job.minDepth + t, k * sizeof(float));
        }
        F v[3][3];  // [vertex][component] (grid/triangle_lanes.inl)
        const I valid = gatherTriangleLanes<N>(in, first, count, v);
        // isUnusableTriangle: a non-finite coordinate or a zero (or non-finite) area.
        const I usable = usableTriangleLanes<N>(v, valid);
        std::uint32_t refs[N] = {};
        if (S::any(usable)) {
            const RoundedPlaneLanes<N> plane = roundedPlaneLanes<N>(v);
            const F nw = dot(job.w, plane.normal);
            // nw < 0: the light sees the front face. Closed meshes keep only back faces.
            I closedMask = lane & 0;
            if (in.flags) {
                std::int32_t closed[N];
                for (int i = 0; i < N; ++i) {
                    const std::size_t t = first + std::size_t(i < count ? i : 0);
                    closed[i] = (in.flags[t] & kTriangleClosed) && !hasAlpha(in, std::uint32_t(t))
                                    ? (N == 1 ? 1 : -1)
                                    : 0;
                }
                std::memcpy(&closedMask, closed, sizeof closedMask);
            }
            I keep = usable & (nw != 0.0f) & S::finite(nw);
            keep = S::andNot(closedMask & (nw < 0.0f), keep);

            F pu[3], pv[3];
            F depth = S::splat(INFINITY), scale = S::splat(0.0f);
            for (int k = 0; k < 3; ++k) {
                pu[k] = dot(job.u, v[k]);
                pv[k] = dot(job.v, v[k]);
                depth = S::minNum(depth, dot(job.w, v[k]));
                scale = S::maxNum(scale, maxAbsV(v[k]));
            }
            // Entirely downstream of every receiver: it can shadow nothing visible.
            keep = S::andNot(depth > job.maxDepth, keep);
            F loU, hiU, loV, hiV;
            grownRange(pu, job.maxU - job.minU, loU, hiU);
            grownRange(pv, job.maxV - job.minV, loV, hiV);
            keep = S::andNot(
                I(hiU < job.minU) | (hiV < job.minV) | (loU > job.maxU) | (loV > job.maxV), keep);
            const F area = (pu[1] - pu[0]) * (pv[2] - pv[0]) - (pv[1] - pv[0]) * (pu[2] - pu[0]);
            keep &= area != 0.0f;  // edge-on: only rays in its plane could touch it

            if (S::any(keep)) {
                // Edge k runs from vertex k + 1 to k + 2 (opposite vertex k), stored from its
                // lexicographically smaller end; inside is where cross(q - p, x - p) has the
                // sign of the area, which measuring from the swapped end flips.
                const I areaPositive = area > 0.0f;
                F bu[3], bv[3], du[3], dv[3];
                for (int k = 0; k < 3; ++k) {
                    const int p = (k + 1) % 3, q = (k + 2) % 3;
                    const I pBase = I(pu[p] != pu[q]) ? I(pu[p] < pu[q]) : I(pv[p] < pv[q]);
                    const F orient = I(areaPositive == pBase) ? S::splat(1.0f) : S::splat(-1.0f);
                    bu[k] = pBase ? pu[p] : pu[q];
                    bv[k] = pBase ? pv[p] : pv[q];
                    du[k] = orient * ((pBase ? pu[q] : pu[p]) - bu[k]);
                    dv[k] = orient * ((pBase ? pv[q] : pv[p]) - bv[k]);
                }
                // The kernel's up = fl(n . fl(P - v0)) errs by at most gamma(4) sum_i |n_i|
                // |P_i - v0_i| from the exact n . (P - v0), and |P_i - v0_i| <= |P_i - c_i| +
                // |v0_i - c_i| for the receivers' centre c: the first part is the query's share,
                // in the shading point's offset (kQueryRounding x the receivers' extent); the
                // second is this triangle's, taken per component so that it scales with the
                // actual products (an occluder in a plane of constant y adds only its |n_y|
                // |v0_y - c_y|, however wide it is). The float plane through v0 with normal n is
                // within plane.tilt of the exact one on the triangle (geometry/plane_rounding.h),
                // which is where a crossing near P lies; farther upstream the rest scales the
                // crossing's distance and keeps its sign unless the light is within rounding of
                // edge-on. The sum is evaluated in double and rounded up, so slack bounds
                // everything but the query's share.
                D share = S::abs(S::toDouble(plane.normal[0])) *
                          S::abs(S::toDouble(v[0][0]) - double(job.centre.x));
                share = share + S::abs(S::toDouble(plane.normal[1])) *
                                    S::abs(S::toDouble(v[0][1]) - double(job.centre.y));
                share = share + S::abs(S::toDouble(plane.normal[2])) *
                                    S::abs(S::toDouble(v[0][2]) - double(job.centre.z));
                const F slack =
                    floatAtLeastLanes<N>((double(gamma(4)) * share + plane.tilt) * (1.0 + 0x1p-20));
                const F minDepth = depth - kSunDepthRounding * scale;
                const I x0 = cellCoord(loU, job.minU, job.scaleU);
                const I y0 = cellCoord(loV, job.minV, job.scaleV);
                const I x1 = cellCoord(hiU, job.minU, job.scaleU);
                const I y1 = cellCoord(hiV, job.minV, job.scaleV);
                // The normal turned to face downstream, nw > 0: by negation, which is exact.
                const I downstream = nw > 0.0f;

                for (int i = 0; i < count; ++i) {
                    if (!S::lane(U(keep), i)) continue;
                    const std::size_t t = first + std::size_t(i);
                    SunTriangle& out = job.setup[t];
                    for (int k = 0; k < 3; ++k) {
                        out.bu[k] = S::lane(bu[k], i);
                        out.bv[k] = S::lane(bv[k], i);
                        out.du[k] = S::lane(du[k], i);
                        out.dv[k] = S::lane(dv[k], i);
                    }
                    const bool flip = !S::lane(U(downstream), i);
                    for (int k = 0; k < 3; ++k) {
                        const float n = S::lane(plane.normal[k], i);
                        out.normal[k] = flip ? -n : n;
                        out.v0[k] = S::lane(v[0][k], i);
                    }
                    out.slack = S::lane(slack, i);
                    job.minDepth[t] = S::lane(minDepth, i);
                    out.listDepth = distanceFloor(job.minDepth[t]);
                    std::uint32_t* r = job.rect + 4 * t;
                    r[0] = S::lane(U(x0), i);
                    r[1] = S::lane(U(y0), i);
                    r[2] = S::lane(U(x1), i);
                    r[3] = S::lane(U(y1), i);
                    const std::uint32_t width = r[2] - r[0] + 1, height = r[3] - r[1] + 1;
                    refs[i] = width * height;
                    if (width > 1 && height > 1 && width * height >= kSunNarrowedRowsArea)
                        r[3] |= kSunNarrowedRows;
                }
            }
        }
        for (int i = 0; i < count; ++i)
            job.refCount[first + std::size_t(i)] = refs[i];
    }
}
