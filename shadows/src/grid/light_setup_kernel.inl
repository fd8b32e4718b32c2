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
    struct V3 {
        F x, y, z;
    };
    auto sub = [](const V3& a, const V3& b) { return V3{a.x - b.x, a.y - b.y, a.z - b.z}; };
    auto cross = [](const V3& a, const V3& b) {  // glm::cross, operation for operation
        return V3{a.y * b.z - b.y * a.z, a.z * b.x - b.z * a.x, a.x * b.y - b.x * a.y};
    };
    auto dot = [](const V3& a, const V3& b) { return (a.x * b.x + a.y * b.y) + a.z * b.z; };
    auto length = [&](const V3& a) { return S::sqrt(dot(a, a)); };
    auto scaled = [](const V3& a, F k) { return V3{a.x * k, a.y * k, a.z * k}; };
    auto plus = [](const V3& a, const V3& b) { return V3{a.x + b.x, a.y + b.y, a.z + b.z}; };
    auto neg = [](const V3& a) { return V3{-a.x, -a.y, -a.z}; };
    auto pick = [](I m, const V3& a, const V3& b) {
        return V3{m ? a.x : b.x, m ? a.y : b.y, m ? a.z : b.z};
    };
    // edgeNormal: base x (other - base) from the lexicographically smaller end.
    auto edgeNormal = [&](const V3& p, const V3& q) {
        const I pFirst =
            I(p.x != q.x) ? I(p.x < q.x) : (I(p.y != q.y) ? I(p.y < q.y) : I(p.z < q.z));
        return pick(pFirst, cross(p, sub(q, p)), neg(cross(q, sub(p, q))));
    };
    const V3 a{rel[0][0], rel[0][1], rel[0][2]}, b{rel[1][0], rel[1][1], rel[1][2]},
        c{rel[2][0], rel[2][1], rel[2][2]};

    // edgeSetup's edge normals, signed by its det (computed by the caller, the same way).
    const V3 n[3] = {edgeNormal(b, c), edgeNormal(c, a), edgeNormal(a, b)};
    const F sign = det > 0.0f ? S::splat(1.0f) : S::splat(-1.0f);

    // roundedPlane(v0, v1, v2).
    D w0[3], e1[3], e2[3];
    for (int k = 0; k < 3; ++k) {
        w0[k] = S::toDouble(v[0][k]);
        e1[k] = S::toDouble(v[1][k]) - w0[k];
        e2[k] = S::toDouble(v[2][k]) - w0[k];
    }
    const D dn[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                     e1[0] * e2[1] - e1[1] * e2[0]};
    F normal[3];
    D f1[3], f2[3];
    for (int k = 0; k < 3; ++k) {
        normal[k] = S::toFloat(dn[k]);
        f1[k] = S::abs(e1[k]);
        f2[k] = S::abs(e2[k]);
    }
    const D m[3] = {f1[1] * f2[2] + f1[2] * f2[1], f1[2] * f2[0] + f1[0] * f2[2],
                    f1[0] * f2[1] + f1[1] * f2[0]};
    D tilt = S::toDouble(S::splat(0.0f));
    for (int k = 0; k < 3; ++k) {
        const D error =
            (0x1p-23 * S::abs(S::toDouble(normal[k])) + kDoubleRounding * m[k]) + 0x1p-149;
        tilt += (f1[k] + f2[k]) * error;
    }
    tilt *= 1.0 + kDoubleRounding;

    // The plane's det and its bound, with a relative to the light in double.
    D ad[3], nd[3];
    for (int k = 0; k < 3; ++k) {
        ad[k] = w0[k] - double(job.light[k]);
        nd[k] = S::toDouble(normal[k]);
    }
    const D planeDot = (ad[0] * nd[0] + ad[1] * nd[1]) + ad[2] * nd[2];
    const D magnitude = (S::abs(ad[0] * nd[0]) + S::abs(ad[1] * nd[1])) + S::abs(ad[2] * nd[2]);
    // floatAtLeast: rounded to nearest, then one ulp up where that fell below (x >= 0 here).
    const D bound =
        ((S::abs(planeDot) + kDoubleRounding * magnitude) + tilt) * (1.0 + kDoubleRounding);
    F planeDet = S::toFloat(bound);
    if constexpr (N == 1) {
        if (double(planeDet) < bound) planeDet = std::nextafter(planeDet, INFINITY);
    } else {
        planeDet = S::mask(S::toDouble(planeDet) < bound) ? F(I(planeDet) + 1) : planeDet;
    }
    // A plane beyond float: the triangle is left out.
    const I finitePlane = S::finite(planeDet);
    const I flip = S::mask(planeDot < 0.0);

    // The closest point of the triangle to the light (Ericson, Real-Time Collision Detection
    // 5.1.5): its seven Voronoi regions tested in Ericson's order, as selects from the last
    // to the first, then one length.
    const V3 ab = sub(b, a), ac = sub(c, a);
    const F d1 = dot(ab, neg(a)), d2 = dot(ac, neg(a));
    const F d3 = dot(ab, neg(b)), d4 = dot(ac, neg(b));
    const F d5 = dot(ab, neg(c)), d6 = dot(ac, neg(c));
    const F vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
    const F denom = 1.0f / ((va + vb) + vc);
    V3 closest = plus(plus(a, scaled(ab, vb * denom)), scaled(ac, vc * denom));
    closest = pick(I(va <= 0.0f) & I((d4 - d3) >= 0.0f) & I((d5 - d6) >= 0.0f),
                   plus(b, scaled(sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6)))), closest);
    closest = pick(I(vb <= 0.0f) & I(d2 >= 0.0f) & I(d6 <= 0.0f),
                   plus(a, scaled(ac, d2 / (d2 - d6))), closest);
    closest = pick(I(d6 >= 0.0f) & I(d5 <= d6), c, closest);
    closest = pick(I(vc <= 0.0f) & I(d1 >= 0.0f) & I(d3 <= 0.0f),
                   plus(a, scaled(ab, d1 / (d1 - d3))), closest);
    closest = pick(I(d3 >= 0.0f) & I(d4 <= d3), b, closest);
    closest = pick(I(d1 <= 0.0f) & I(d2 <= 0.0f), a, closest);
    const F distance = length(closest);
    // Shrunk by a bound on its own rounding (relative to the coordinates' size, since the
    // closest point is computed from them), so the stored value stays a lower bound.
    const F shrunk = distance - 1e-5f * (distance + scale);
    const F minDistance = shrunk > 0.0f ? shrunk : S::splat(0.0f);  // fmax(0, shrunk)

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
            out.normal[k] = negate ? -S::lane(normal[k], i) : S::lane(normal[k], i);
        out.det = S::lane(planeDet, i);
        out.minDistance = S::lane(minDistance, i);
        job.minDistance[t] = out.minDistance;
    }
}
