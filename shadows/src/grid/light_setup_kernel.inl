// Included inside an ISA namespace by grid/grid_kernels_isa.cpp; no includes of its own.
// The any-hit setup of a light grid's inserted triangles, N at a time, run by the rect step
// (grid/light_rect_kernel.inl) on the lanes it has just binned, while their vertices are in
// registers: edge normals (edgeSetup), the rounded plane with its bound (geometry/
// plane_rounding.h, in double lanes), and the distance bound of paper 5.2. Every lane runs
// the scalar operations in their order, so every width writes the same setups; the one-lane
// instance is the scalar build. It was a scalar loop of its own, ~200 cycles a triangle and
// the light grid's largest step (perf, courtyard, one thread).
//
// Why the plane is built this way: the note on LightTriangle::det in grid/light_grid.h.

template <int N>
void lightSetupLanes(const LightRectJob& job, std::size_t first, int count,
                     typename Simd<N>::I inserted, const typename Simd<N>::F (&v)[3][3],
                     const typename Simd<N>::F (&rel)[3][3], typename Simd<N>::F det,
                     typename Simd<N>::F scale, std::uint32_t* refs) {
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    using U = typename S::U;
    using D = typename S::D;
    using V3 = LaneVec3<N>;
    const V3 a{rel[0][0], rel[0][1], rel[0][2]}, b{rel[1][0], rel[1][1], rel[1][2]},
        c{rel[2][0], rel[2][1], rel[2][2]};

    // edgeSetup's edge normals, signed by its det (computed by the caller, the same way).
    const V3 n[3] = {edgeNormal(b, c), edgeNormal(c, a), edgeNormal(a, b)};
    const F sign = det > 0.0f ? S::splat(1.0f) : S::splat(-1.0f);

    // The plane's det and its bound, with a relative to the light in double.
    const RoundedPlaneLanes<N> plane = roundedPlaneLanes<N>(v);
    D ad[3], nd[3];
    for (int k = 0; k < 3; ++k) {
        ad[k] = S::toDouble(v[0][k]) - double(job.light[k]);
        nd[k] = S::toDouble(plane.normal[k]);
    }
    const D planeDot = (ad[0] * nd[0] + ad[1] * nd[1]) + ad[2] * nd[2];
    const D magnitude = (S::abs(ad[0] * nd[0]) + S::abs(ad[1] * nd[1])) + S::abs(ad[2] * nd[2]);
    const F planeDet = floatAtLeastLanes<N>(
        ((S::abs(planeDot) + kDoubleRounding * magnitude) + plane.tilt) * (1.0 + kDoubleRounding));
    // A plane beyond float: the triangle is left out.
    const I finitePlane = S::finite(planeDet);
    const I flip = S::mask(planeDot < 0.0);

    // The closest point of the triangle to the light (Ericson, Real-Time Collision Detection
    // 5.1.5): its seven Voronoi regions tested in Ericson's order, as selects from the last
    // to the first, then one length.
    const V3 ab = b - a, ac = c - a;
    const F d1 = dot(ab, -a), d2 = dot(ac, -a);
    const F d3 = dot(ab, -b), d4 = dot(ac, -b);
    const F d5 = dot(ab, -c), d6 = dot(ac, -c);
    const F vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
    const F denom = 1.0f / ((va + vb) + vc);
    V3 closest = (a + ab * (vb * denom)) + ac * (vc * denom);
    closest = select<N>(I(va <= 0.0f) & I((d4 - d3) >= 0.0f) & I((d5 - d6) >= 0.0f),
                        b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))), closest);
    closest = select<N>(I(vb <= 0.0f) & I(d2 >= 0.0f) & I(d6 <= 0.0f), a + ac * (d2 / (d2 - d6)),
                        closest);
    closest = select<N>(I(d6 >= 0.0f) & I(d5 <= d6), c, closest);
    closest = select<N>(I(vc <= 0.0f) & I(d1 >= 0.0f) & I(d3 <= 0.0f), a + ab * (d1 / (d1 - d3)),
                        closest);
    closest = select<N>(I(d3 >= 0.0f) & I(d4 <= d3), b, closest);
    closest = select<N>(I(d1 <= 0.0f) & I(d2 <= 0.0f), a, closest);
    const F distance = S::sqrt(dot(closest, closest));  // glm::length
    // Shrunk by a bound on its own rounding (relative to the coordinates' size, since the
    // closest point is computed from them), so the stored value stays a lower bound.
    const F shrunk = distance - 1e-5f * (distance + scale);
    const F minDistance = S::max(S::splat(0.0f), shrunk);  // fmax(0, shrunk)

    const I store = inserted & finitePlane;
    for (int i = 0; i < count; ++i) {
        if (!S::lane(U(inserted), i)) continue;
        const std::size_t t = first + std::size_t(i);
        if (!S::lane(U(store), i)) {
            refs[i] = 0;
            continue;
        }
        LightTriangle& out = job.setup[t];
        for (int k = 0; k < 3; ++k) {
            out.edge[k] = glm::vec3(S::lane(sign * n[k].x, i), S::lane(sign * n[k].y, i),
                                    S::lane(sign * n[k].z, i));
        }
        const bool negate = S::lane(U(flip), i) != 0;
        for (int k = 0; k < 3; ++k)
            out.normal[k] = negate ? -S::lane(plane.normal[k], i) : S::lane(plane.normal[k], i);
        out.det = S::lane(planeDet, i);
        job.minDistance[t] = S::lane(minDistance, i);
        out.listDistance = distanceFloor(job.minDistance[t]);
    }
}
