// Included inside an ISA namespace by grid/grid_kernels_isa.cpp; no includes of its own.
// The eye grid's triangle setup (paper 5.1), N triangles at a time: usability, edge normals and
// plane (geometry/triangle_setup.h), back-face culling of closed meshes, the camera-space
// vertices, the pixel rectangle (grid/eye_pixel_rect.h) and the edge functions in pixel
// coordinates. Each lane runs the scalar operations in their order, so every width writes the
// same setups; the one-lane instance is the scalar build. Triangles that cross the near plane
// take the scalar eyePixelRect for their rectangle (the one step that needs clipping).
// The receiver box (grid/receiver_bounds.h) is gathered here too, while the camera-space
// vertices are in registers: the listed triangles inside the frustum of pixel centres add
// their corners, the others their part inside it (the scalar clipToFrustum). It was a pass
// of its own over every triangle, 0.6 ms of a 1-thread courtyard frame.

template <int N>
EyeSetupCounts eyeSetupRows(const EyeSetupJob& job, std::size_t begin, std::size_t end,
                            Box& receivers) {
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    const TriangleInput& in = *job.input;
    const EyeView& view = job.view;
    const I lane = S::laneIndex();
    const I gatherIndex = lane * 9;
    const int w = int(view.width), h = int(view.height);

    auto select = [](I m, F a, F b) { return m ? a : b; };
    using V3 = LaneVec3<N>;  // simd/lane_vec3.inl
    // clampPixel(floor(v), limit) without a floor: floor(v) > 0 iff v >= 1, floor(v) >= limit
    // iff v >= limit, and in between truncation is the floor (NaN fails both tests: 0).
    auto clampFloor = [&](F v, int limit) {
        const I positive = v >= 1.0f, over = v >= float(limit);
        const I inRange = S::andNot(over, positive);
        const I t = S::toInt(inRange ? v : S::splat(0.0f));
        return over ? S::splat(std::int32_t(limit)) : (inRange ? t : lane & 0);
    };
    auto maxI = [](I a, I b) { return a < b ? b : a; };
    auto minI = [](I a, I b) { return b < a ? b : a; };

    // The frustum of pixel centres lies inside the image-plane rectangle.
    const float tanX = view.halfWidth * view.pixelSize, tanY = view.halfHeight * view.pixelSize;
    F boxMin[3] = {S::splat(INFINITY), S::splat(INFINITY), S::splat(INFINITY)};
    F boxMax[3] = {S::splat(-INFINITY), S::splat(-INFINITY), S::splat(-INFINITY)};
    F listedScale = S::splat(0.0f);

    EyeSetupCounts counts;
    for (std::size_t first = begin; first < end; first += N) {
        const int count = end - first < std::size_t(N) ? int(end - first) : N;
        // The outputs of the triangles kSetupWriteAhead on (grid/prefetch_for_write.h).
        if (first + kSetupWriteAhead < end) {
            const std::size_t t = first + kSetupWriteAhead, k = std::min<std::size_t>(N, end - t);
            prefetchForWrite(job.setup + t, k * sizeof(EyeTriangle));
            prefetchForWrite(job.refCount + t, k * sizeof(std::uint32_t));
            prefetchForWrite(job.tileSpans + t, k * sizeof(TileSpan));
            prefetchForWrite(job.depthBound + t, k * sizeof(float));
        }
        const I valid = lane < count;
        // Lanes past the end read the group's first triangle again and are never stored.
        const I index = valid ? gatherIndex : lane & 0;
        const float* base = reinterpret_cast<const float*>(in.positions + 3 * first);
        V3 v[3];
        for (int j = 0; j < 3; ++j)
            v[j] = {S::gather(base + 3 * j, index), S::gather(base + 3 * j + 1, index),
                    S::gather(base + 3 * j + 2, index)};

        // isUnusableTriangle: a non-finite coordinate or a zero (or non-finite) area.
        I usable = valid;
        for (int j = 0; j < 3; ++j)
            usable &= S::finite(v[j].x) & S::finite(v[j].y) & S::finite(v[j].z);
        const V3 area = cross(v[1] - v[0], v[2] - v[0]);
        usable &= (I(area.x != 0.0f) | (area.y != 0.0f) | (area.z != 0.0f)) & S::finite(area.x) &
                  S::finite(area.y) & S::finite(area.z);
        counts.skipped += S::count(S::andNot(usable, valid));

        const V3 eye{S::splat(view.eye.x), S::splat(view.eye.y), S::splat(view.eye.z)};
        const V3 a = v[0] - eye, b = v[1] - eye, c = v[2] - eye;
        const V3 normal = cross(b - a, c - a);
        const F det = dot(a, normal);
        // det < 0: counter-clockwise as seen from the eye, i.e. front-facing.
        I keep = usable & (det != 0.0f) & S::finite(det);
        const I backFacing = det > 0.0f;
        if (in.flags) {
            std::int32_t closed[N];
            for (int i = 0; i < N; ++i)
                closed[i] = (in.flags[first + std::size_t(i < count ? i : 0)] & kTriangleClosed)
                                ? (N == 1 ? 1 : -1)
                                : 0;
            I closedMask;
            std::memcpy(&closedMask, closed, sizeof closedMask);
            keep = S::andNot(closedMask & backFacing, keep);  // back-face culling
        }
        std::int32_t keepLane[N];
        std::memcpy(keepLane, &keep, sizeof keep);
        if (!S::any(keep)) {
            for (int i = 0; i < count; ++i)
                job.refCount[first + std::size_t(i)] = 0;
            continue;
        }

        // Camera-space vertices (right, up, forward) and their largest coordinate.
        V3 cam[3];
        const V3* rel[3] = {&a, &b, &c};
        F scale = S::splat(0.0f);
        for (int j = 0; j < 3; ++j) {
            cam[j] = {dot(*rel[j], view.right), dot(*rel[j], view.up), dot(*rel[j], view.forward)};
            scale = S::maxNum(
                scale, S::maxNum(S::abs(cam[j].x), S::maxNum(S::abs(cam[j].y), S::abs(cam[j].z))));
        }
        const F near = kEyeRelativeNear * scale;
        const I in0 = cam[0].z >= near, in1 = cam[1].z >= near, in2 = cam[2].z >= near;
        const I all = keep & in0 & in1 & in2;
        const I partial = S::andNot(all, keep & (in0 | in1 | in2));
        // Projected bounds of the unclipped triangle (eyePixelRect's loop for three vertices).
        const float inv = 1.0f / view.pixelSize;
        F minX = S::splat(INFINITY), minY = minX, maxX = S::splat(-INFINITY), maxY = maxX;
        for (int j = 0; j < 3; ++j) {
            const F px = view.halfWidth + cam[j].x / cam[j].z * inv;
            const F py = view.halfHeight - cam[j].y / cam[j].z * inv;
            minX = S::minNum(minX, px);
            maxX = S::maxNum(maxX, px);
            minY = S::minNum(minY, py);
            maxY = S::maxNum(maxY, py);
        }
        const I offScreen = I(maxX < 0.0f) | (maxY < 0.0f) | (minX > float(w)) | (minY > float(h));
        const I x0 = maxI(lane & 0, clampFloor(minX - 0.5f, w) - kEyePixelMargin);
        const I y0 = maxI(lane & 0, clampFloor(minY - 0.5f, h) - kEyePixelMargin);
        const I x1 =
            minI(S::splat(std::int32_t(w - 1)), clampFloor(maxX - 0.5f, w) + kEyePixelMargin);
        const I y1 =
            minI(S::splat(std::int32_t(h - 1)), clampFloor(maxY - 0.5f, h) + kEyePixelMargin);
        const I seen = S::andNot(offScreen, all) & (x0 <= x1) & (y0 <= y1);

        // Edge functions in pixel coordinates, pre-multiplied by the sign of det:
        // e_i(px, py) = E_i . direction(px, py) = c0 + px cx + py cy.
        const F sign = select(backFacing, S::splat(1.0f), S::splat(-1.0f));
        V3 e[4] = {edgeNormal(b, c), edgeNormal(c, a), edgeNormal(a, b), normal};
        F c0[4], cx[4], cy[4];
        for (int k = 0; k < 4; ++k) {
            const V3 s{sign * e[k].x, sign * e[k].y, sign * e[k].z};
            cx[k] = view.pixelSize * dot(s, view.right);
            cy[k] = -view.pixelSize * dot(s, view.up);
            c0[k] = dot(s, view.forward) - view.halfWidth * cx[k] - view.halfHeight * cy[k];
        }
        // The unit normal turned towards the eye: glm::normalize is v * (1 / sqrt(v . v)).
        const V3 facing{select(backFacing, -normal.x, normal.x),
                        select(backFacing, -normal.y, normal.y),
                        select(backFacing, -normal.z, normal.z)};
        const F invLength = 1.0f / S::sqrt(dot(facing, facing));
        const F absDet = S::abs(det);

        float lc0[4][N], lcx[4][N], lcy[4][N], ldet[N], ln[3][N], lcam[3][3][N];
        std::int32_t lx0[N], ly0[N], lx1[N], ly1[N], lseen[N], lpartial[N];
        float lscale[N];
        std::memcpy(lc0, c0, sizeof lc0);
        std::memcpy(lcx, cx, sizeof lcx);
        std::memcpy(lcy, cy, sizeof lcy);
        std::memcpy(ldet, &absDet, sizeof ldet);
        const F nx = facing.x * invLength, ny = facing.y * invLength, nz = facing.z * invLength;
        std::memcpy(ln[0], &nx, sizeof ln[0]);
        std::memcpy(ln[1], &ny, sizeof ln[1]);
        std::memcpy(ln[2], &nz, sizeof ln[2]);
        std::memcpy(lx0, &x0, sizeof lx0);
        std::memcpy(ly0, &y0, sizeof ly0);
        std::memcpy(lx1, &x1, sizeof lx1);
        std::memcpy(ly1, &y1, sizeof ly1);
        std::memcpy(lseen, &seen, sizeof lseen);
        std::memcpy(lpartial, &partial, sizeof lpartial);
        const bool anyPartial = S::any(partial);
        if (anyPartial) {
            for (int j = 0; j < 3; ++j) {
                std::memcpy(lcam[j][0], &cam[j].x, sizeof lcam[j][0]);
                std::memcpy(lcam[j][1], &cam[j].y, sizeof lcam[j][1]);
                std::memcpy(lcam[j][2], &cam[j].z, sizeof lcam[j][2]);
            }
            std::memcpy(lscale, &scale, sizeof lscale);
        }
        const std::uint32_t tile = job.tileSize;
        for (int i = 0; i < count; ++i) {
            const std::size_t t = first + std::size_t(i);
            job.refCount[t] = 0;
            if (!keepLane[i]) continue;
            PixelRect r{lx0[i], ly0[i], lx1[i], ly1[i]};
            if (anyPartial && lpartial[i]) {
                const glm::vec3 p[3] = {{lcam[0][0][i], lcam[0][1][i], lcam[0][2][i]},
                                        {lcam[1][0][i], lcam[1][1][i], lcam[1][2][i]},
                                        {lcam[2][0][i], lcam[2][1][i], lcam[2][2][i]}};
                if (!eyePixelRect(p, lscale[i], view, r)) continue;
            } else if (!lseen[i]) {
                continue;
            }
            EyeTriangle& et = job.setup[t];
            for (int k = 0; k < 4; ++k) {
                et.c0[k] = lc0[k][i];
                et.cx[k] = lcx[k][i];
                et.cy[k] = lcy[k][i];
            }
            et.det = ldet[i];
            et.normal = {ln[0][i], ln[1][i], ln[2][i]};
            et.x0 = r.x0, et.y0 = r.y0, et.x1 = r.x1, et.y1 = r.y1;
            const TileSpan span{std::uint32_t(r.x0) / tile, std::uint32_t(r.y0) / tile,
                                std::uint32_t(r.x1) / tile, std::uint32_t(r.y1) / tile};
            job.tileSpans[t] = span;
            job.depthBound[t] = eyeDepthBound(et, r.x0, r.y0, r.x1, r.y1);
            counts.rectPixels += std::uint64_t(r.x1 - r.x0 + 1) * std::uint64_t(r.y1 - r.y0 + 1);
            job.refCount[t] = (span.x1 - span.x0 + 1u) * (span.y1 - span.y0 + 1u);
        }

        // Receivers: ReceiverBounds' test of the listed lanes, whose hits are beyond
        // kEyeRelativeNear of their own size (the eye grid bins nothing nearer).
        std::int32_t listedLane[N] = {};
        for (int i = 0; i < count; ++i)
            listedLane[i] = job.refCount[first + std::size_t(i)] != 0 ? (N == 1 ? 1 : -1) : 0;
        I listed;
        std::memcpy(&listed, listedLane, sizeof listed);
        if (!S::any(listed)) continue;
        listedScale = listed ? S::max(listedScale, scale) : listedScale;
        I inside = listed;
        for (int j = 0; j < 3; ++j)
            inside &= I(S::abs(cam[j].x) <= tanX * cam[j].z) &
                      I(S::abs(cam[j].y) <= tanY * cam[j].z) & I(cam[j].z >= near);
        // No plane cuts these (clipToFrustum would return them unchanged): their corners, as
        // given, bound them. Most listed triangles of a frame are such.
        for (int j = 0; j < 3; ++j) {
            const F p[3] = {v[j].x, v[j].y, v[j].z};
            for (int c = 0; c < 3; ++c) {
                boxMin[c] = inside ? S::min(boxMin[c], p[c]) : boxMin[c];
                boxMax[c] = inside ? S::max(boxMax[c], p[c]) : boxMax[c];
            }
        }
        if (const std::uint32_t cut = S::bits(S::andNot(inside, listed))) {
            float cx3[3][3][N], scaleLane[N];
            for (int j = 0; j < 3; ++j) {
                std::memcpy(cx3[j][0], &cam[j].x, sizeof cx3[j][0]);
                std::memcpy(cx3[j][1], &cam[j].y, sizeof cx3[j][1]);
                std::memcpy(cx3[j][2], &cam[j].z, sizeof cx3[j][2]);
            }
            std::memcpy(scaleLane, &scale, sizeof scaleLane);
            for (std::uint32_t m = cut; m != 0; m &= m - 1) {
                const int i = __builtin_ctz(m);
                const glm::vec3 q[3] = {{cx3[0][0][i], cx3[0][1][i], cx3[0][2][i]},
                                        {cx3[1][0][i], cx3[1][1][i], cx3[1][2][i]},
                                        {cx3[2][0][i], cx3[2][1][i], cx3[2][2][i]}};
                const FrustumPolygon poly =
                    clipToFrustum(q, tanX, tanY, kEyeRelativeNear * scaleLane[i]);
                for (std::uint32_t k = 0; k < poly.count; ++k) {
                    const glm::vec3& c = poly.v[k];
                    receivers.extend(view.eye + c.x * view.right + c.y * view.up +
                                     c.z * view.forward);
                }
            }
        }
    }
    for (int i = 0; i < N; ++i) {
        counts.listedScale = std::max(counts.listedScale, S::lane(listedScale, i));
        const glm::vec3 lo(S::lane(boxMin[0], i), S::lane(boxMin[1], i), S::lane(boxMin[2], i));
        const glm::vec3 hi(S::lane(boxMax[0], i), S::lane(boxMax[1], i), S::lane(boxMax[2], i));
        if (!(lo.x <= hi.x)) continue;  // the lane added nothing
        receivers.extend(lo);
        receivers.extend(hi);
    }
    return counts;
}
