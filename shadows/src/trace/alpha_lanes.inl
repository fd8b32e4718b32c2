// Included inside an ISA namespace by trace/tile_kernels_isa.cpp; no includes of its own.
// The alpha test of geometry/alpha_sample.h for N rays against one alpha-masked triangle, with
// the same result as alphaSolidAt lane by lane. It was a scalar call per lane, with two double
// floors each, and that was the eye pass's hot spot on the courtyard's leaf cards (the
// alpha-tested raster took 14% of a 1-thread frame against 3% for every opaque triangle).
//
// Why the float path gives alphaSolidAt's texel: for a power-of-two size, x = u * size is exact
// in float (a change of exponent), and for |x| < 2^23 so are trunc(x), the floor made from it
// and floor(x) mod size as the low bits of its two's complement. wrapTexel computes the same
// integers exactly in double. Other sizes, and coordinates beyond 2^23 texels, take the scalar
// test.

// What the test of one triangle reads, gathered once per triangle: the eye raster tests the
// same triangle for every vector of its rectangle, and reloading the mask, the uvs and the
// power-of-two check per vector (through pointers its stores might alias) was measurable.
struct AlphaTriangle {
    const AlphaMask* mask;
    const glm::vec2* uv;
    bool powerOfTwo;

    AlphaTriangle(const TriangleInput& in, std::uint32_t id)
        : mask(&in.alphaMasks[in.alphaMask[id]]), uv(in.uvs + 3 * std::size_t(id)) {
        const std::uint32_t width = mask->width, height = mask->height;
        powerOfTwo = width != 0 && height != 0 && (width & (width - 1)) == 0 &&
                     (height & (height - 1)) == 0 && width <= (1u << 15) && height <= (1u << 15) &&
                     width * height >= 4;  // the four bytes Simd::gatherBytes reads
    }
};

template <int N>
__attribute__((always_inline)) inline typename Simd<N>::M alphaSolidLanes(
    const TriangleInput& in, std::uint32_t id, const AlphaTriangle& tri, typename Simd<N>::F w0,
    typename Simd<N>::F w1, typename Simd<N>::F w2, typename Simd<N>::M test) {
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    using M = typename S::M;
    const AlphaMask& mask = *tri.mask;
    const glm::vec2 uv[3] = {tri.uv[0], tri.uv[1], tri.uv[2]};

    // alphaSolidAt's operations in its order: s = (w0 + w1) + w2, then the weighted sum of the
    // uvs times 1 / s. (Three divisions, w_i / s, were 0.3 ms of the courtyard's 13 ms of eye
    // rays at 1 thread, and 0.15 of its shadow rays.)
    const F s = (w0 + w1) + w2;
    const F inv = 1.0f / s;
    const F u = ((w0 * uv[0].x + w1 * uv[1].x) + w2 * uv[2].x) * inv;
    const F v = ((w0 * uv[0].y + w1 * uv[1].y) + w2 * uv[2].y) * inv;
    // Solid without a lookup: s == 0, or a non-finite coordinate (NaN s included); finite is
    // Simd::finite's |x| <= FLT_MAX.
    const F largest = S::splat(3.40282347e38f);
    const M lookup =
        test & S::ne(s, S::splat(0.0f)) & S::le(S::abs(u), largest) & S::le(S::abs(v), largest);
    M solid = S::andNotOf(lookup, test);
    if (!S::anyOf(lookup)) return solid;

    const std::uint32_t width = mask.width, height = mask.height;
    M fast{};
    if (tri.powerOfTwo) {
        const F x = u * float(width), y = v * float(height);
        const F limit = S::splat(8388608.0f);  // 2^23
        fast = lookup & S::lt(S::abs(x), limit) & S::lt(S::abs(y), limit);
        // floor from truncation (of 0 off the fast path: only in-range values are converted):
        // one less where truncation went up, i.e. for negative non-integers.
        auto floorInt = [&](F f) {
            const F inRange = S::select(fast, f, S::splat(0.0f));
            const I t = S::toInt(inRange);
            return S::select(S::lt(inRange, S::toFloat(t)), t - 1, t);
        };
        const I col = floorInt(x) & std::int32_t(width - 1);
        const I row = floorInt(y) & std::int32_t(height - 1);
        const I texel = row * std::int32_t(width) + col;
        // Every lane's byte is read (lanes off the fast path read texel 0), with no branch on
        // the mask's random alpha: branching per lane cost half the time.
        const I byte = S::gatherBytes(mask.alpha, texel);
        solid = solid | (fast & S::ge(S::toFloat(byte), S::splat(mask.cutoff * 255.0f)));
        if (S::sameLanes(fast, lookup)) return solid;
    }
    // The rest (other sizes, far coordinates) exactly as the scalar test does it.
    std::uint32_t result = S::bitsOf(solid);
    float e0[N], e1[N], e2[N];
    std::memcpy(e0, &w0, sizeof w0);
    std::memcpy(e1, &w1, sizeof w1);
    std::memcpy(e2, &w2, sizeof w2);
    for (std::uint32_t m = S::bitsOf(S::andNotOf(fast, lookup)); m != 0; m &= m - 1) {
        const int i = __builtin_ctz(m);
        if (alphaSolidAt(in, id, e0[i], e1[i], e2[i])) result |= 1u << i;
    }
    return S::fromBits(result);
}

/// The same for a triangle tested once (a shadow batch): its setup made here. Not inlined:
/// inside the any-hit loop the test's code slowed the loop around it (3%, 1 thread).
template <int N>
__attribute__((noinline)) typename Simd<N>::M alphaSolidLanes(
    const TriangleInput& in, std::uint32_t id, typename Simd<N>::F w0, typename Simd<N>::F w1,
    typename Simd<N>::F w2, typename Simd<N>::M test) {
    return alphaSolidLanes<N>(in, id, AlphaTriangle(in, id), w0, w1, w2, test);
}

/// The lanes of a shadow batch's `hit` that a triangle newly blocks: those not `blocked`
/// already, where its mask is solid. Rays already blocked need no lookup, and a triangle that
/// hits only those no call (16% of the courtyard's 68k calls a frame).
template <int N>
__attribute__((always_inline)) inline typename Simd<N>::M alphaBlockedLanes(
    const TriangleInput& in, std::uint32_t id, typename Simd<N>::F w0, typename Simd<N>::F w1,
    typename Simd<N>::F w2, typename Simd<N>::M hit, typename Simd<N>::M blocked) {
    const typename Simd<N>::M open = Simd<N>::andNotOf(blocked, hit);
    return Simd<N>::anyOf(open) ? alphaSolidLanes<N>(in, id, w0, w1, w2, open) : open;
}
