// Included inside an ISA namespace by trace/tile_kernels_isa.cpp; no includes of its own.
// The open batches of the shadow kernels (trace/shadow_local_kernel.inl,
// trace/shadow_sun_kernel.inl): rays that need an any-hit test wait here, keyed by their light
// cell, until N of them share a cell or their slot is needed; `test` then runs the cell's
// triangles against the whole batch. The rays of neighbouring pixels mostly share a cell (a
// 200^2 cube face cell spans ~9x9 pixels at 1920x1200), so one triangle setup is loaded for
// several rays. A ray carries kFloats floats (its query) plus its excluded triangle and pixel.

template <int N, int kFloats>
struct ShadowBatches {
    // Open cells: measured on the courtyard at 1920x1200 (one point light, 358k traced rays),
    // 8 slots tested 65.6k batches and 1.86M triangle-list entries per frame, 16 slots 45.1k
    // and 1.17M, 32 slots 36.2k and 0.82M. The slot search is N keys per compare.
    static constexpr int kSlots = N == 1 ? 1 : 32;
    static constexpr std::uint32_t kEmpty = ~0u;  // no cell index reaches it
    struct Slot {
        std::uint32_t cell = kEmpty, count = 0;
        float ray[kFloats][N];
        std::uint32_t exclude[N], pixel[N];
    };
    std::uint32_t keys[kSlots];  // keys[i] == slot[i].cell, kEmpty while it holds no ray
    Slot slot[kSlots];
    int next = 0;  // round-robin victim when no slot holds the cell

    ShadowBatches() {
        for (std::uint32_t& k : keys)
            k = kEmpty;
    }

    int find(std::uint32_t key) const {
        using S = Simd<N>;
        for (int c = 0; c < kSlots; c += N)
            if (const std::uint32_t hit = S::bitsOf(S::eq(S::load(keys + c), S::splat(key))))
                return c + __builtin_ctz(hit);
        return -1;
    }

    // The slot holding `cell`'s open batch, opened (in an empty slot, else by testing the
    // round-robin victim) when there is none.
    template <class Test>
    int open(std::uint32_t cell, Test&& test) {
        int i = find(cell);
        if (i < 0) {
            i = find(kEmpty);
            if (i < 0) {
                i = next;
                next = (next + 1) % kSlots;
                test(slot[i]);
            }
            slot[i].cell = keys[i] = cell;
        }
        return i;
    }

    /// The traced lanes (bit i of `laneBits` for lane i) of N consecutive pixels from `pixel` join
    /// their cells' batches: all lanes of one cell at once, one slot search and one compressed
    /// store per array (a light cell spans several pixels, so one cell per vector is the common
    /// case; the search and the copies per lane were ~5% of a frame). Lanes join in lane order
    /// within their cell; the answers do not depend on the order (each is a boolean OR).
    template <class Test>
    void addLanes(std::uint32_t laneBits, typename Simd<N>::U cells,
                  const typename Simd<N>::F (&rays)[kFloats], typename Simd<N>::U excluded,
                  std::uint32_t pixel, Test&& test) {
        using S = Simd<N>;
        const typename S::U pixels = typename S::U(S::laneIndex()) + pixel;
        std::uint32_t cell[N];
        std::memcpy(cell, &cells, sizeof cell);
        for (std::uint32_t m = laneBits; m != 0;) {
            const std::uint32_t c = cell[__builtin_ctz(m)];
            std::uint32_t run = m & S::bitsOf(S::eq(cells, S::splat(c)));
            m &= ~run;
            while (run != 0) {
                const int open = this->open(c, test);
                Slot& b = slot[open];
                // As many lanes as the batch has room for, lowest first.
                std::uint32_t take = run;
                const std::uint32_t room = std::uint32_t(N) - b.count;
                if (std::uint32_t(__builtin_popcount(run)) > room) {
                    take = 0;
                    for (std::uint32_t r = run, k = 0; k < room; ++k, r &= r - 1)
                        take |= r & (0u - r);
                }
                for (int k = 0; k < kFloats; ++k)
                    S::compressStore(b.ray[k] + b.count, rays[k], take);
                S::compressStore(b.exclude + b.count, excluded, take);
                S::compressStore(b.pixel + b.count, pixels, take);
                b.count += std::uint32_t(__builtin_popcount(take));
                run &= ~take;
                if (b.count == std::uint32_t(N)) {
                    test(b);
                    keys[open] = kEmpty;
                }
            }
        }
    }
    template <class Test>
    void flush(Test&& test) {
        for (int i = 0; i < kSlots; ++i)
            if (slot[i].count > 0) test(slot[i]);
    }
};

/// The triangle that last blocked a whole batch, per light cell (direct-mapped by the cell's
/// low bits), for the point and spot kernel's batch tests (trace/shadow_local_kernel.inl). A cell
/// spans ~9x9 pixels at 1920x1200, so in shadow its rays fill several batches in turn, and the
/// occluder that blocked one usually blocks the next: tested first, it ends them at once instead of
/// after the list's earlier entries. Only a triangle of the batch's own cell's list is remembered
/// for it, so the test is one the list walk makes anyway (an OR: the order does not change
/// the answer). Sponza, one point light: 999k triangle tests a frame -> 917k (35k batches
/// tried it first, 20k ended there), shadow -0.53 ms at 2 threads; the courtyard's blocked
/// batches rarely follow one of the same cell (469 of 4.4k), unchanged. The same in the sun
/// kernel: no gain on Sponza or the courtyard under a sun (shadow +0.1 ms, within the noise).
struct BlockerMemo {
    static constexpr std::uint32_t kSlots = 64;
    static constexpr std::uint32_t kNone = ~0u;  // no cell index reaches it
    std::uint32_t cell[kSlots], triangle[kSlots];
    BlockerMemo() {
        for (std::uint32_t& c : cell)
            c = kNone;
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

/// Writes a tested batch's answers (bit i of `blockedBits` set: ray i blocked, 0; else lit,
/// 255), and their query kinds when the debug outputs are on (`cellTriangles`: the length of the
/// cell's list), and empties it.
template <class Slot>
void finishBatch(Slot& b, std::uint32_t blockedBits, std::uint8_t* lit, const QueryRecorder& rec,
                 std::size_t cellTriangles) {
    for (std::uint32_t i = 0; i < b.count; ++i) {
        const bool occluded = (blockedBits >> i) & 1u;
        lit[b.pixel[i]] = occluded ? 0 : 255;
        if (rec.active()) rec.traced(b.pixel[i], occluded, cellTriangles);
    }
    b.count = 0;
}

/// The query kinds of N pixels decided without a ray (the traced lanes are recorded by their
/// batch): background, faces away (facing test failed), outside (range, cone or no direction),
/// or early lit in a cell with `cellTriangles(i)` triangles.
template <int N, class CellTriangles>
void recordDecided(const QueryRecorder& rec, std::uint32_t p, int count,
                   typename Simd<N>::I surface, typename Simd<N>::I facesAway,
                   typename Simd<N>::I early, typename Simd<N>::I traced,
                   CellTriangles&& cellTriangles) {
    using S = Simd<N>;
    using U = typename S::U;
    for (int i = 0; i < count; ++i) {
        const std::uint32_t q = p + std::uint32_t(i);
        if (!S::lane(U(surface), i))
            rec.kind(q, ShadowQueryKind::kBackground);
        else if (S::lane(U(early), i))
            rec.cell(q, ShadowQueryKind::kEarlyLit, cellTriangles(i));
        else if (!S::lane(U(traced), i))
            rec.decided(q, S::lane(U(facesAway), i) != 0);
    }
}

/// Copies a tile's shadow mask rows (`lit`, rows `stride` apart) of light `l` into the frame's
/// mask image, when it has one. The image is written once and not read back in the frame, so
/// whole aligned vectors are streamed (Simd::streamFirst), then fenced.
template <int N>
void storeMaskRows(const TileFrame& frame, const TileRect& rect, std::size_t l,
                   const std::uint8_t* lit, std::uint32_t stride) {
    using S = Simd<N>;
    using U = typename S::U;
    std::uint8_t* mask = frame.output->masks;
    if (!mask) return;
    const std::size_t width = frame.view->width;
    const std::size_t w = rect.x1 - rect.x0;
    std::uint8_t* image = mask + l * width * frame.view->height;
    for (std::uint32_t y = 0; y < rect.y1 - rect.y0; ++y) {
        std::uint8_t* dst = image + (rect.y0 + y) * width + rect.x0;
        const std::uint8_t* src = lit + std::size_t(y) * stride;
        std::size_t x = 0;
        for (; x + sizeof(U) <= w; x += sizeof(U)) {
            U v;
            std::memcpy(&v, src + x, sizeof v);
            S::streamFirst(dst + x, v, N);
        }
        std::memcpy(dst + x, src + x, w - x);
    }
    S::streamFence();
}
