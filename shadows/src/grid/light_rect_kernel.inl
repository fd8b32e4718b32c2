// Included inside an ISA namespace by grid/grid_kernels_isa.cpp; no includes of its own.
// The transform, cull, clip and bin step of a light grid's build, N triangles at a time: each
// lane runs the scalar build's IEEE operations in its order (isUnusableTriangle, the plane of
// edgeSetup, maxAbs with maxNum, lightFaceRect), so every width gives the same rectangles. A
// triangle that crosses a face's near plane takes the scalar lightFaceRect for that face: it
// is the one case that needs clipping, and it is rare (triangles straddling a plane through
// the light). This step was the bulk of the light grid's setup: per triangle six faces of
// branchy projection code, ~180 cycles (perf, courtyard, one thread).

template <int N>
void lightRectRows(const LightRectJob& job, std::size_t begin, std::size_t end) {
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    using U = typename S::U;
    const TriangleInput& in = *job.input;
    const float extent = job.extent;
    const std::uint32_t res = job.resolution;
    const I lane = S::laneIndex();

    auto maxAbsV = [&](const F(&v)[3]) {
        return S::maxNum(S::abs(v[0]), S::maxNum(S::abs(v[1]), S::abs(v[2])));
    };
    // lightCellCoord; only in-range values are converted (a NaN or huge c becomes 0 first).
    auto cellCoord = [&](F x) {
        const F c = (x / extent + 1.0f) * 0.5f * float(res);
        const I positive = c > 0.0f, over = c >= float(res);
        const I inRange = S::andNot(over, positive);
        const I cell = S::toInt(inRange ? c : S::splat(0.0f));
        return over ? S::splat(std::int32_t(res - 1)) : (inRange ? cell : lane & 0);
    };

    for (std::size_t first = begin; first < end; first += N) {
        const int count = end - first < std::size_t(N) ? int(end - first) : N;
        // The outputs of the triangles kSetupWriteAhead on (grid/prefetch_for_write.h).
        if (first + kSetupWriteAhead < end) {
            const std::size_t t = first + kSetupWriteAhead, k = std::min<std::size_t>(N, end - t);
            prefetchForWrite(job.setup + t, k * sizeof(LightTriangle));
            prefetchForWrite(job.rects + t * LightGrid::kMaxFaces,
                             k * LightGrid::kMaxFaces * sizeof(FaceRect));
            prefetchForWrite(job.faceRows + t, k * sizeof(FaceRows));
            prefetchForWrite(job.minDistance + t, k * sizeof(float));
            prefetchForWrite(job.refCount + t, k * sizeof(std::uint32_t));
        }
        F v[3][3];  // [vertex][component] (grid/triangle_lanes.inl)
        const I valid = gatherTriangleLanes<N>(in, first, count, v);
        // isUnusableTriangle: a non-finite coordinate or a zero (or non-finite) area.
        const I usable = usableTriangleLanes<N>(v, valid);
        // Light-relative vertices and edgeSetup's plane: normal = (b - a) x (c - a), det = a . n.
        F rel[3][3];
        for (int j = 0; j < 3; ++j)
            for (int c = 0; c < 3; ++c)
                rel[j][c] = v[j][c] - job.light[c];
        F ab[3], ac[3];
        for (int c = 0; c < 3; ++c)
            ab[c] = rel[1][c] - rel[0][c], ac[c] = rel[2][c] - rel[0][c];
        const F n0 = ab[1] * ac[2] - ac[1] * ab[2];
        const F n1 = ab[2] * ac[0] - ac[2] * ab[0];
        const F n2 = ab[0] * ac[1] - ac[0] * ab[1];
        const F det = (rel[0][0] * n0 + rel[0][1] * n1) + rel[0][2] * n2;
        I keep = usable & (det != 0.0f) & S::finite(det);
        // det > 0: the light sees the back face. Closed meshes keep only those (paper 5.2).
        if (in.flags) {
            std::int32_t closed[N];
            for (int i = 0; i < N; ++i) {
                const std::size_t t = first + std::size_t(i < count ? i : 0);
                closed[i] = (in.flags[t] & kTriangleClosed) && !hasAlpha(in, std::uint32_t(t))
                                ? (N == 1 ? 1 : -1)
                                : 0;
            }
            I closedMask;
            std::memcpy(&closedMask, closed, sizeof closedMask);
            keep = S::andNot(closedMask & (det < 0.0f), keep);
        }
        // A triangle whose box misses the blockers' box blocks no ray the grid is asked about
        // (grid/receiver_bounds.h: blockerBounds). The bench's courtyard view leaves out 28% of
        // the triangles, the walkthrough's torches 11-52% along its path.
        for (int c = 0; c < 3; ++c) {
            const F lo = S::min(v[0][c], S::min(v[1][c], v[2][c]));
            const F hi = S::max(v[0][c], S::max(v[1][c], v[2][c]));
            keep &= I(lo <= job.blockersMax[c]) & I(hi >= job.blockersMin[c]);
        }

        std::uint32_t refs[N] = {};
        U refsV = S::splat(0u);
        std::uint32_t partialRefs[N] = {};
        // The faces each lane's rectangles touch (LightRectJob::faceMask).
        U faceBits = S::splat(0u);
        std::uint32_t partialBits[N] = {};
        std::int32_t keepLane[N];
        std::memcpy(keepLane, &keep, sizeof keep);
        if (S::any(keep)) {
            const F scale = S::maxNum(maxAbsV(rel[0]), S::maxNum(maxAbsV(rel[1]), maxAbsV(rel[2])));
            const F near = kLightRelativeNear * scale;
            float nearLane[N];
            std::memcpy(nearLane, &near, sizeof near);
            // The face with the largest rectangle of at least 2 x 2 cells among those the
            // triangle does not cross the near plane of, and its projected vertices: its rows
            // are narrowed to the triangle (grid/face_rows.h).
            I bestArea = lane & 0, bestFace = bestArea, bestX0 = bestArea, bestX1 = bestArea,
              bestY0 = bestArea, bestY1 = bestArea;
            F bestX[3], bestY[3];
            for (int j = 0; j < 3; ++j)
                bestX[j] = bestY[j] = S::splat(0.0f);

            // One face from the face coordinates (u, v, depth) of the three vertices.
            auto face = [&](std::uint32_t f, const F(&fc)[3][3]) __attribute__((always_inline)) {
                const I in0 = fc[0][2] >= near, in1 = fc[1][2] >= near, in2 = fc[2][2] >= near;
                const I all = keep & in0 & in1 & in2;
                const I partial = S::andNot(all, keep & (in0 | in1 | in2));
                I touched = all;
                I x0 = lane & 0, x1 = x0, y0 = x0, y1 = x0;
                if (S::any(all)) {
                    F minX = S::splat(INFINITY), minY = minX;
                    F maxX = S::splat(-INFINITY), maxY = maxX;
                    F px[3], py[3];
                    for (int j = 0; j < 3; ++j) {
                        const F x = fc[j][0] / fc[j][2], y = fc[j][1] / fc[j][2];
                        px[j] = x, py[j] = y;
                        minX = S::minNum(minX, x);
                        maxX = S::maxNum(maxX, x);
                        minY = S::minNum(minY, y);
                        maxY = S::maxNum(maxY, y);
                    }
                    minX = minX - kBoundsGrowth * (extent + S::abs(minX));
                    minY = minY - kBoundsGrowth * (extent + S::abs(minY));
                    maxX = maxX + kBoundsGrowth * (extent + S::abs(maxX));
                    maxY = maxY + kBoundsGrowth * (extent + S::abs(maxY));
                    const I outside =
                        I(maxX < -extent) | (maxY < -extent) | (minX > extent) | (minY > extent);
                    touched = S::andNot(outside, all);
                    x0 = cellCoord(minX), x1 = cellCoord(maxX);
                    y0 = cellCoord(minY), y1 = cellCoord(maxY);
                    const I area = (x1 - x0 + 1) * (y1 - y0 + 1);
                    const I better = touched & I(x1 > x0) & I(y1 > y0) & I(area > bestArea);
                    if (S::any(better)) {
                        bestArea = better ? area : bestArea;
                        bestFace = better ? S::splat(std::int32_t(f)) : bestFace;
                        bestX0 = better ? x0 : bestX0, bestX1 = better ? x1 : bestX1;
                        bestY0 = better ? y0 : bestY0, bestY1 = better ? y1 : bestY1;
                        for (int j = 0; j < 3; ++j) {
                            bestX[j] = better ? px[j] : bestX[j];
                            bestY[j] = better ? py[j] : bestY[j];
                        }
                    }
                }
                // Every lane's rectangle of this face, empty ({1, 1, 0, 0}) where it is not
                // touched, as x0 | y0 << 16 and x1 | y1 << 16 (FaceRect's layout), stored
                // without a branch per lane (a per-lane loop with three branches cost 8% of the
                // light grid's setup, courtyard, one thread).
                const U lo = touched ? U(x0) | U(y0) << 16 : S::splat(1u | 1u << 16);
                const U hi = touched ? U(x1) | U(y1) << 16 : S::splat(0u);
                refsV += touched ? U((x1 - x0 + 1) * (y1 - y0 + 1)) : S::splat(0u);
                faceBits |= touched ? S::splat(1u << f) : S::splat(0u);
                std::uint32_t loLane[N], hiLane[N];
                std::memcpy(loLane, &lo, sizeof lo);
                std::memcpy(hiLane, &hi, sizeof hi);
                FaceRect* out = job.rects + first * LightGrid::kMaxFaces + f;
                for (int i = 0; i < count; ++i) {
                    const std::uint64_t packed = loLane[i] | std::uint64_t(hiLane[i]) << 32;
                    std::memcpy(out + std::size_t(i) * LightGrid::kMaxFaces, &packed, 8);
                }
                // Lanes crossing the face's near plane: the scalar clip.
                for (std::uint32_t m = S::bits(partial); m != 0; m &= m - 1) {
                    const int i = __builtin_ctz(m);
                    float lanes[3][3];
                    for (int j = 0; j < 3; ++j)
                        for (int c = 0; c < 3; ++c)
                            lanes[j][c] = S::lane(fc[j][c], i);
                    const glm::vec3 p[3] = {{lanes[0][0], lanes[0][1], lanes[0][2]},
                                            {lanes[1][0], lanes[1][1], lanes[1][2]},
                                            {lanes[2][0], lanes[2][1], lanes[2][2]}};
                    FaceRect& r = out[std::size_t(i) * LightGrid::kMaxFaces];
                    if (!lightFaceRect(p, nearLane[i], extent, res, r)) continue;
                    partialBits[i] |= 1u << f;
                    partialRefs[i] += (r.x1 - r.x0 + 1u) * (r.y1 - r.y0 + 1u);
                }
            };

            if (job.cube) {
                // Face 2k + 1 looks down -axis k: face 2k's coordinates with the depth negated.
                auto axis = [&]<int K>(std::integral_constant<int, K>)
                    __attribute__((always_inline)) {
                    constexpr int A = (K + 1) % 3, C = (K + 2) % 3;
                    F fc[3][3];
                    for (int j = 0; j < 3; ++j) {
                        fc[j][0] = rel[j][A];
                        fc[j][1] = rel[j][C];
                        fc[j][2] = rel[j][K];
                    }
                    face(2 * K, fc);
                    for (int j = 0; j < 3; ++j)
                        fc[j][2] = -fc[j][2];
                    face(2 * K + 1, fc);
                };
                axis(std::integral_constant<int, 0>{});
                axis(std::integral_constant<int, 1>{});
                axis(std::integral_constant<int, 2>{});
            } else {
                const LightFace& lf = job.face;
                F fc[3][3];
                for (int j = 0; j < 3; ++j) {
                    fc[j][0] = (lf.u.x * rel[j][0] + lf.u.y * rel[j][1]) + lf.u.z * rel[j][2];
                    fc[j][1] = (lf.v.x * rel[j][0] + lf.v.y * rel[j][1]) + lf.v.z * rel[j][2];
                    fc[j][2] = (lf.w.x * rel[j][0] + lf.w.y * rel[j][1]) + lf.w.z * rel[j][2];
                }
                face(0, fc);
            }
            faceRowsLanes<N>(job, first, bestArea > 0, bestFace, bestX, bestY, bestX0, bestX1,
                             bestY0, bestY1);
            std::memcpy(refs, &refsV, sizeof refs);
            std::uint32_t bits[N];
            std::memcpy(bits, &faceBits, sizeof bits);
            for (int i = 0; i < count; ++i)
                job.faceMask[first + std::size_t(i)] = std::uint8_t(bits[i] | partialBits[i]);
            for (int i = 0; i < N; ++i)
                refs[i] = keepLane[i] ? refs[i] + partialRefs[i] : 0u;
            // The any-hit setup of the lanes that went into some cell
            // (grid/light_setup_kernel.inl).
            std::int32_t insertedLane[N];
            for (int i = 0; i < N; ++i)
                insertedLane[i] = keepLane[i] && refs[i] != 0 ? (N == 1 ? 1 : -1) : 0;
            I inserted;
            std::memcpy(&inserted, insertedLane, sizeof inserted);
            if (S::any(inserted))
                lightSetupLanes<N>(job, first, count, inserted, v, rel, det, scale, refs);
        }
        for (int i = 0; i < count; ++i)
            job.refCount[first + std::size_t(i)] = keepLane[i] ? refs[i] : 0u;
    }
}
