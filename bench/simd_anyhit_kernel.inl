// Included inside an ISA namespace (as trace/eye_raster_kernel.inl is); needs simd/simd_width.h
// and grid/light_grid.h (LightTriangle) before it, no includes of its own.
//
// The shadow any-hit kernel for a packet of 16 rays that share one light-grid cell (paper 5.2):
// q . edge[i] >= 0 for i = 0..2 and q . normal > det, run on the lanes against each listed
// triangle's setup broadcast to all of them. The bench's own copy of the test the module runs on
// its per-cell ray batches (shadows/src/trace/shadow_local_kernel.inl, testLocalBatch, which adds
// the alpha lookups), kept stand-alone so that it can be measured against the same kernel in
// Highway by bench/simd_width_bench.cpp (docs/simd.md).
//
// Each dot product is glm::dot's (q.x * e.x + q.y * e.y) + q.z * e.z with contraction off, so
// every width gives the scalar code's bits, lane for lane. Lanes are walked N at a time, each
// group down the list until all of its lanes are occluded (for N = 16: the whole packet).

/// Bit i of the result is set when ray i is blocked. qx, qy, qz: 16 light-relative ray
/// vectors, SoA, each from the light to its (offset) shading point, so only t in (0, 1) counts;
/// exclude: per ray the triangle it starts on (never tested against it), or any id not listed.
/// ids: `count` triangle ids into `setup` (the cell's list, LightGrid::cellTriangles).
template <int N>
std::uint32_t occludedLanes16(const float* qx, const float* qy, const float* qz,
                              const std::uint32_t* exclude, const LightTriangle* setup,
                              const std::uint32_t* ids, std::uint32_t count) {
    static_assert(16 % N == 0, "the packet is 16 rays");
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    using U = typename S::U;
    std::uint32_t blocked = 0;
    for (int base = 0; base < 16; base += N) {
        const F x = S::load(qx + base), y = S::load(qy + base), z = S::load(qz + base);
        const U own = S::load(exclude + base);
        I occluded = S::splat(std::int32_t(0));
        for (std::uint32_t k = 0; k < count; ++k) {
            const std::uint32_t id = ids[k];
            const LightTriangle& t = setup[id];
            const F e0 = (x * t.edge[0].x + y * t.edge[0].y) + z * t.edge[0].z;
            const F e1 = (x * t.edge[1].x + y * t.edge[1].y) + z * t.edge[1].z;
            const F e2 = (x * t.edge[2].x + y * t.edge[2].y) + z * t.edge[2].z;
            const F plane = (x * t.normal.x + y * t.normal.y) + z * t.normal.z;
            // t = det / (q . normal) < 1, without the division, as in testLocalBatch
            // (trace/shadow_local_kernel.inl).
            occluded |= (e0 >= 0.0f) & (e1 >= 0.0f) & (e2 >= 0.0f) & (t.det < plane) & (own != id);
            if (Simd<N>::bits(occluded) == (1u << N) - 1) break;
        }
        blocked |= Simd<N>::bits(occluded) << base;
    }
    return blocked;
}
