// Included inside an ISA namespace by grid/grid_kernels_isa.cpp; no includes of its own.
// The first steps the light and sun setups share, N triangles at a time: the vertices
// gathered, and isUnusableTriangle (geometry/triangle_setup.h) with its operations in its order
// in every lane, so every width rejects the same triangles.

/// The vertices of triangles [first, first + count) as [vertex][component] lanes; lanes past
/// `count` read the group's first triangle again (they must not be stored). Returns the lanes
/// below `count`.
template <int N>
typename Simd<N>::I gatherTriangleLanes(const TriangleInput& in, std::size_t first, int count,
                                        typename Simd<N>::F (&v)[3][3]) {
    using S = Simd<N>;
    using I = typename S::I;
    const I lane = S::laneIndex();
    const I valid = lane < count;
    const I index = valid ? lane * 9 : lane & 0;
    const float* base = reinterpret_cast<const float*>(in.positions + 3 * first);
    for (int j = 0; j < 3; ++j)
        for (int c = 0; c < 3; ++c)
            v[j][c] = S::gather(base + 3 * j + c, index);
    return valid;
}

/// The lanes of `valid` whose triangle is usable: finite coordinates and a non-zero, finite
/// (v1 - v0) x (v2 - v0).
template <int N>
typename Simd<N>::I usableTriangleLanes(const typename Simd<N>::F (&v)[3][3],
                                        typename Simd<N>::I valid) {
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    I usable = valid;
    for (int j = 0; j < 3; ++j)
        for (int c = 0; c < 3; ++c)
            usable &= S::finite(v[j][c]);
    F e1[3], e2[3];
    for (int c = 0; c < 3; ++c)
        e1[c] = v[1][c] - v[0][c], e2[c] = v[2][c] - v[0][c];
    const F nx = e1[1] * e2[2] - e2[1] * e1[2];
    const F ny = e1[2] * e2[0] - e2[2] * e1[0];
    const F nz = e1[0] * e2[1] - e2[0] * e1[1];
    return usable & (I(nx != 0.0f) | (ny != 0.0f) | (nz != 0.0f)) & S::finite(nx) & S::finite(ny) &
           S::finite(nz);
}
