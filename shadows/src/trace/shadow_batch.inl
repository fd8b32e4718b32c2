// Included inside an ISA namespace by trace/tile_kernels_isa.cpp; no includes of its own.
// The open batches of the shadow kernels (trace/shadow_local_kernel.inl,
// trace/shadow_sun_kernel.inl): rays that need an any-hit test wait here, keyed by their light
// cell, until N of them share a cell or their slot is needed; `test` then runs the cell's
// triangles against the whole batch. The rays of neighbouring pixels mostly share a cell (a
// 200^2 cube face cell spans ~9x9 pixels at 1920x1200), so one triangle setup is loaded for
// several rays. A ray carries kFloats floats (its query) plus its excluded triangle and pixel.

template <int N, int kFloats>
struct ShadowBatches {
    static constexpr int kSlots = N == 1 ? 1 : 8;
    struct Slot {
        std::uint32_t cell = 0, count = 0;
        float ray[kFloats][N];
        std::uint32_t exclude[N], pixel[N];
    };
    Slot slot[kSlots];
    int next = 0;  // round-robin victim when no slot holds the cell

    template <class Test>
    void add(std::uint32_t cell, const float (&ray)[kFloats], std::uint32_t exclude,
             std::uint32_t pixel, Test&& test) {
        Slot* b = nullptr;
        for (Slot& candidate : slot)
            if (candidate.count > 0 && candidate.cell == cell) b = &candidate;
        if (!b) {
            for (Slot& candidate : slot)
                if (candidate.count == 0) b = &candidate;
            if (!b) {
                b = &slot[next];
                next = (next + 1) % kSlots;
                test(*b);
            }
            b->cell = cell;
        }
        for (int k = 0; k < kFloats; ++k)
            b->ray[k][b->count] = ray[k];
        b->exclude[b->count] = exclude, b->pixel[b->count] = pixel;
        if (++b->count == std::uint32_t(N)) test(*b);
    }
    template <class Test>
    void flush(Test&& test) {
        for (Slot& b : slot)
            if (b.count > 0) test(b);
    }
};

/// Lane k of a batch's float array as a vector.
template <int N>
typename Simd<N>::F batchLanes(const float (&v)[N]) {
    typename Simd<N>::F r;
    std::memcpy(&r, v, sizeof r);
    return r;
}
template <int N>
typename Simd<N>::U batchLanes(const std::uint32_t (&v)[N]) {
    typename Simd<N>::U r;
    std::memcpy(&r, v, sizeof r);
    return r;
}

/// Writes a tested batch's answers (0 blocked, 255 lit) and empties it.
template <int N, class Slot>
void finishBatch(Slot& b, typename Simd<N>::I blocked, std::uint8_t* lit) {
    for (std::uint32_t i = 0; i < b.count; ++i)
        lit[b.pixel[i]] = Simd<N>::lane(typename Simd<N>::U(blocked), int(i)) ? 0 : 255;
    b.count = 0;
}
