#pragma once
// The SIMD width abstraction the kernels are written against: N lanes of float, int32 and
// uint32 as GCC/Clang vector extensions. Arithmetic, comparisons (giving all-ones lane masks)
// and `mask ? a : b` selects are the compiler's own, so one kernel source compiles to SSE2,
// AVX2 or AVX-512 code depending only on the flags of the translation unit that instantiates
// it (simd/kernel_isa.h), and N = 1 is the scalar reference every wider path is tested
// against. The hot loops test their lanes through M instead (Simd::lt, anyOf, select, ...):
// a mask register on AVX-512, the vector mask elsewhere. Measured against Google Highway with
// dynamic dispatch (docs/simd.md, bench/simd_width_bench.cpp): kept, because it was faster at
// the width the CPU picks (on AVX-512: eye kernel ~22%, any-hit kernel 8-15% faster),
// bit-identical to the scalar path on every ISA, and adds no dependency to a module that
// promises GLM only.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace gnomon::detail {

// Lane types per width. Spelled out per N: GCC ignores vector_size with a dependent argument
// inside a template. One lane is the plain scalar types, where comparisons give 0/1 instead
// of 0/-1 masks; the kernels only combine masks with & and use them in ?:, so both behave
// alike. D holds the same N lanes in double (twice the registers), for the few setup steps
// whose rounding bounds need it; L is its comparison mask.
template <int N>
struct SimdTypes;
template <>
struct SimdTypes<1> {
    using F = float;
    using I = std::int32_t;
    using U = std::uint32_t;
    using D = double;
    using L = std::int64_t;
};
#define GNOMON_SIMD_TYPES(n)                                           \
    template <>                                                        \
    struct SimdTypes<n> {                                              \
        typedef float F __attribute__((vector_size(4 * (n))));         \
        typedef std::int32_t I __attribute__((vector_size(4 * (n))));  \
        typedef std::uint32_t U __attribute__((vector_size(4 * (n)))); \
        typedef double D __attribute__((vector_size(8 * (n))));        \
        typedef std::int64_t L __attribute__((vector_size(8 * (n))));  \
    };
GNOMON_SIMD_TYPES(4)
GNOMON_SIMD_TYPES(8)
GNOMON_SIMD_TYPES(16)
#undef GNOMON_SIMD_TYPES

template <int N>
struct Simd {
    static constexpr int kLanes = N;
    using F = typename SimdTypes<N>::F;
    using I = typename SimdTypes<N>::I;
    using U = typename SimdTypes<N>::U;
    using D = typename SimdTypes<N>::D;
    using L = typename SimdTypes<N>::L;

    // v - 0 is v for every v (-0 included), so the compiler drops the subtraction and this is
    // one broadcast; F{} + v, as it was, cannot drop its addition (-0 + 0 is +0): every splat of
    // a run-time value paid a scalar zero and an add before the broadcast.
    static F splat(float v) { return v - F{}; }
    static I splat(std::int32_t v) { return I{} + v; }
    static U splat(std::uint32_t v) { return U{} + v; }

    /// 0, 1, ..., N - 1.
    static I laneIndex() {
        if constexpr (N == 1) {
            return 0;
        } else {
            I v;
            for (int i = 0; i < N; ++i)
                v[i] = i;
            return v;
        }
    }
    static F toFloat(I v) {
        if constexpr (N == 1) {
            return float(v);
        } else {
            return __builtin_convertvector(v, F);
        }
    }

    /// Exact widening to double, lane by lane.
    static D toDouble(F v) {
        if constexpr (N == 1) {
            return double(v);
        } else {
            return __builtin_convertvector(v, D);
        }
    }
    /// Double to float rounded to nearest, as float(x) does.
    static F toFloat(D v) {
        if constexpr (N == 1) {
            return float(v);
        } else {
            return __builtin_convertvector(v, F);
        }
    }
    /// A double comparison's mask as a float-lane mask.
    static I mask(L m) {
        if constexpr (N == 1) {
            return std::int32_t(m != 0);
        } else {
            return __builtin_convertvector(m, I);
        }
    }
    /// |v| in double: clears the sign bit, as std::fabs does.
    static D abs(D v) {
        if constexpr (N == 1) {
            return std::fabs(v);
        } else {
            return D(L(v) & 0x7fffffffffffffff);
        }
    }

    // Unaligned loads and stores: tile rows start anywhere within a padded stride.
    static F load(const float* p) {
        F v;
        std::memcpy(&v, p, sizeof v);
        return v;
    }
    static U load(const std::uint32_t* p) {
        U v;
        std::memcpy(&v, p, sizeof v);
        return v;
    }
    static void store(float* p, F v) { std::memcpy(p, &v, sizeof v); }
    static void store(std::uint32_t* p, U v) { std::memcpy(p, &v, sizeof v); }
    static void store(std::uint8_t* p, U v) {  // the low byte of every lane
        for (int i = 0; i < N; ++i)
            p[i] = std::uint8_t(lane(v, i));
    }

    /// The first `count` lanes of v to p (count in [1, N]). A full vector is one store; the
    /// variable-length copy compiled to `rep movsq`, whose start-up cost showed in the resolve
    /// and shade kernels' profiles at every row.
    template <class V>
    static void storeFirst(void* p, V v, int count) {
        if (count == N) {
            std::memcpy(p, &v, sizeof v);
        } else {
            unsigned char lanes[sizeof v];
            std::memcpy(lanes, &v, sizeof v);
            std::memcpy(p, lanes, std::size_t(count) * (sizeof v / N));
        }
    }

    /// storeFirst for an image the frame writes once and does not read back: a whole vector at
    /// an address aligned to its size is stored non-temporally, so it neither reads the line
    /// from memory first nor evicts the kernels' data from the caches; anything else is
    /// storeFirst. Streamed stores reach other threads only after streamFence() on the thread
    /// that made them (an earlier try without the fence gave wrong colour images). The colour,
    /// depth and mask images streamed, gnomon-render 1920x1200, interleaved rounds: courtyard
    /// frame -2.1 ms at 1 thread (eye -0.4, shadow -1.5: the images' lines no longer evict the
    /// grids from the cache), -0.2 at 2; Sponza colour only -1.7 ms at 1 thread, 0 at 2. The
    /// machine's 1-thread speed switched between two modes ~2 ms apart that day, and later
    /// paired rounds gave all of the day's changes together about -0.75 ms at 1 thread, so
    /// the 1-thread figures here are likely high.
    template <class V>
    static void streamFirst(void* p, V v, int count) {
        static_assert(sizeof(V) == 4 * N, "32-bit lanes");
        const bool whole = count == N && (reinterpret_cast<std::uintptr_t>(p) & (4 * N - 1)) == 0;
#if defined(__AVX512F__)
        if constexpr (N == 16) {
            if (whole) return _mm512_stream_si512(static_cast<__m512i*>(p), __m512i(v));
        }
#endif
#if defined(__AVX__)
        if constexpr (N == 8) {
            if (whole) return _mm256_stream_si256(static_cast<__m256i*>(p), __m256i(v));
        }
#endif
#if defined(__SSE2__)
        if constexpr (N == 4) {
            if (whole) return _mm_stream_si128(static_cast<__m128i*>(p), __m128i(v));
        }
#endif
        (void)whole;
        storeFirst(p, v, count);
    }
    /// Orders this thread's streamed stores before its later stores (a task's completion).
    static void streamFence() {
#if defined(__SSE2__)
        _mm_sfence();
#endif
    }

    /// The lanes of v whose bit is set in `laneBits`, in lane order, to p, p + 1, ...: a
    /// compress and a masked store where the translation unit has them, else one store each.
    template <class T, class V>
    static void compressStore(T* p, V v, std::uint32_t laneBits) {
        static_assert(sizeof(T) == 4 && sizeof(V) == 4 * N, "32-bit lanes");
#if defined(__AVX512F__)
        if constexpr (N == 16) {
            const __mmask16 k = __mmask16(laneBits);
            const __mmask16 first = __mmask16((1u << __builtin_popcount(laneBits)) - 1u);
            const __m512i packed = _mm512_maskz_compress_epi32(k, __m512i(v));
            _mm512_mask_storeu_epi32(p, first, packed);
            return;
        }
#endif
        T lanes[N];
        std::memcpy(lanes, &v, sizeof v);
        for (std::uint32_t m = laneBits; m != 0; m &= m - 1)
            *p++ = lanes[__builtin_ctz(m)];
    }

    static std::uint32_t lane(U v, int i) {
        if constexpr (N == 1) {
            (void)i;
            return v;
        } else {
            return v[i];
        }
    }
    static float lane(F v, int i) {
        if constexpr (N == 1) {
            (void)i;
            return v;
        } else {
            return v[i];
        }
    }

    /// |v|: clears the sign bit, as std::fabs does.
    static F abs(F v) {
        if constexpr (N == 1) {
            return std::fabs(v);
        } else {
            return F(I(v) & 0x7fffffff);
        }
    }
    /// Correctly rounded square root in every lane, the same IEEE result as std::sqrt.
    static F sqrt(F v) {
        if constexpr (N == 1) {
            return std::sqrt(v);
        }
#if defined(__AVX512F__)
        else if constexpr (N == 16) {
            // The zero-masked forms: GCC 12's unmasked ones read an undefined register and
            // trip -Wmaybe-uninitialized.
            return F(_mm512_maskz_sqrt_ps(__mmask16(0xffff), __m512(v)));
        }
#endif
#if defined(__AVX__)
        else if constexpr (N == 8) {
            return F(_mm256_sqrt_ps(__m256(v)));
        }
#endif
#if defined(__SSE2__)
        else if constexpr (N == 4) {
            return F(_mm_sqrt_ps(__m128(v)));
        }
#endif
        else {
            F r;
            for (int i = 0; i < N; ++i)
                r[i] = std::sqrt(v[i]);
            return r;
        }
    }
    /// Lane i = base[index[i]] (indices in elements, below 2^31): the gather instruction where
    /// the translation unit has one, else one load per lane.
    static F gather(const float* base, I index) {
        if constexpr (N == 1) {
            return base[index];
        }
#if defined(__AVX512F__)
        else if constexpr (N == 16) {
            return F(_mm512_mask_i32gather_ps(_mm512_setzero_ps(), __mmask16(0xffff),
                                              __m512i(index), base, 4));
        }
#endif
#if defined(__AVX2__)
        else if constexpr (N == 8) {
            return F(_mm256_i32gather_ps(base, __m256i(index), 4));
        }
#endif
        else {
            F r;
            for (int i = 0; i < N; ++i)
                r[i] = base[index[i]];
            return r;
        }
    }
    /// gather() for a table of int32.
    static I gatherInt(const std::int32_t* base, I index) {
        if constexpr (N == 1) {
            return base[index];
        }
#if defined(__AVX512F__)
        else if constexpr (N == 16) {
            return I(_mm512_mask_i32gather_epi32(_mm512_setzero_si512(), __mmask16(0xffff),
                                                 __m512i(index), base, 4));
        }
#endif
#if defined(__AVX2__)
        else if constexpr (N == 8) {
            return I(_mm256_i32gather_epi32(base, __m256i(index), 4));
        }
#endif
        else {
            I r;
            for (int i = 0; i < N; ++i)
                r[i] = base[index[i]];
            return r;
        }
    }
    /// Lane i = base[index[i]] for a byte table of at least 4 bytes (every index inside it).
    /// The gather instruction reads 32 bits per lane, so each lane reads the four bytes ending
    /// at its byte (the first four below index 3) and shifts it down: nothing outside the
    /// table is read. It replaced a load and an insert per lane in the alpha test
    /// (trace/alpha_lanes.inl): courtyard 1920x1200, 1 thread, 15 interleaved rounds, eye
    /// -0.24 ms and shadow -0.08 ms.
    static I gatherBytes(const std::uint8_t* base, I index) {
        if constexpr (N == 1) {
            return base[index];
        }
#if defined(__AVX512F__)
        else if constexpr (N == 16) {
            const I start = index > 3 ? index - 3 : index & 0;
            return byteOfWord(
                I(_mm512_mask_i32gather_epi32(_mm512_setzero_si512(), __mmask16(0xffff),
                                              __m512i(start), base, 1)),
                index - start);
        }
#endif
#if defined(__AVX2__)
        else if constexpr (N == 8) {
            const I start = index > 3 ? index - 3 : index & 0;
            return byteOfWord(
                I(_mm256_i32gather_epi32(reinterpret_cast<const int*>(base), __m256i(start), 1)),
                index - start);
        }
#endif
        else {
            I r;
            for (int i = 0; i < N; ++i)
                r[i] = base[index[i]];
            return r;
        }
    }
    /// Byte `offset` (0 to 3) of each lane's little-endian word.
    static I byteOfWord(I word, I offset) {
        return I(U(word) >> U(offset * 8)) & 0xff;
    }
    // std::min and std::max lane by lane (b < a ? b : a and a < b ? b : a): a NaN in b is
    // ignored; for operands that are not NaN they agree with std::fmin and std::fmax. They are
    // exactly the x86 instructions with the operands swapped (minps(x, y) is x < y ? x : y,
    // maxps(x, y) is x > y ? x : y), spelled out because GCC compiles some of these selects to a
    // compare and a blend (the shade kernel's clamps: two instructions for one).
    static F min(F a, F b) {
#if defined(__AVX512F__)
        if constexpr (N == 16)
            return F(_mm512_maskz_min_ps(__mmask16(0xffff), __m512(b), __m512(a)));
#endif
#if defined(__AVX__)
        if constexpr (N == 8) return F(_mm256_min_ps(__m256(b), __m256(a)));
#endif
#if defined(__SSE2__)
        if constexpr (N == 4) return F(_mm_min_ps(__m128(b), __m128(a)));
#endif
        return b < a ? b : a;
    }
    static F max(F a, F b) {
#if defined(__AVX512F__)
        if constexpr (N == 16)
            return F(_mm512_maskz_max_ps(__mmask16(0xffff), __m512(b), __m512(a)));
#endif
#if defined(__AVX__)
        if constexpr (N == 8) return F(_mm256_max_ps(__m256(b), __m256(a)));
#endif
#if defined(__SSE2__)
        if constexpr (N == 4) return F(_mm_max_ps(__m128(b), __m128(a)));
#endif
        return a < b ? b : a;
    }
    // geometry/min_num.h's minNum and maxNum (std::fmin and std::fmax: a NaN operand is
    // ignored, a tie returns the first operand) lane by lane. Masks start from I operands:
    // with one lane a comparison is a bool.
    static F minNum(F x, F y) {
        return (I(x <= y) | (y != y)) ? x : y;
    }
    static F maxNum(F x, F y) {
        return (I(x >= y) | (y != y)) ? x : y;
    }
    /// Lanes that are neither infinite nor NaN (isFinite of geometry/triangle_setup.h).
    static I finite(F x) {
        return I(abs(x) <= 3.40282347e38f);
    }
    /// Truncation towards zero, for lanes within the int32 range.
    static I toInt(F v) {
        if constexpr (N == 1) {
            return std::int32_t(v);
        } else {
            return __builtin_convertvector(v, I);
        }
    }
    /// (not a) and b, for comparison masks (one lane: 0/1 values, where ~ would not do).
    static I andNot(I a, I b) {
        if constexpr (N == 1) {
            return std::int32_t(a == 0) & b;
        } else {
            return ~a & b;
        }
    }
    /// Bit i set when lane i of a comparison mask is set (its sign bit, as movemask reads it).
    static std::uint32_t bits(I mask) {
        if constexpr (N == 1) {
            return mask != 0;
        }
#if defined(__AVX512F__)
        else if constexpr (N == 16) {
            return signBits16(mask);
        }
#endif
#if defined(__AVX__)
        else if constexpr (N == 8) {
            return std::uint32_t(_mm256_movemask_ps(__m256(mask)));
        }
#endif
#if defined(__SSE2__)
        else if constexpr (N == 4) {
            return std::uint32_t(_mm_movemask_ps(__m128(mask)));
        }
#endif
        else {
            std::uint32_t r = 0;
            for (int i = 0; i < N; ++i)
                r |= std::uint32_t(mask[i] < 0) << i;
            return r;
        }
    }
    /// The number of set lanes of a comparison mask.
    static std::uint32_t count(I mask) {
        return std::uint32_t(__builtin_popcount(bits(mask)));
    }
    /// True when every lane of a comparison mask is set.
    static bool all(I mask) {
        return bits(mask) == (N == 32 ? ~0u : (1u << N) - 1u);
    }
    /// True when some lane of a comparison mask is set.
    static bool any(I mask) {
        return bits(mask) != 0;
    }

    // Lane masks for the any-hit loops, M. A vector comparison above gives an I, which on
    // AVX-512 is a mask register turned into a vector (-1 or 0 per lane) and, for any() or all(),
    // compared back into a mask: GCC 12 does not fold the pair, so every test of a comparison
    // cost three instructions where kortest alone does. With AVX-512 M is the mask register
    // itself (__mmask16), elsewhere it is I; the functions below make, combine (& and |) and
    // test M with the same lanes as the I forms. The shadow batch tests on M (a batch's
    // per-triangle test is then masked compares and one kortest), gnomon-render 1920x1200, 9
    // paired rounds: shadow at 2 threads -0.07 ms on the courtyard, -0.25 ms on Sponza; at 1
    // thread -0.22 ms on the courtyard.
#if defined(__AVX512F__)
    static constexpr bool kMaskRegister = N == 16;
    using M = std::conditional_t<kMaskRegister, __mmask16, I>;
#else
    static constexpr bool kMaskRegister = false;
    using M = I;
#endif
    // Comparisons of two F, I or U into M: ordered for floats (false on NaN) except ne, as the
    // operators are.
    template <class V>
    static M lt(V a, V b) {
        return compare<Compare::kLt>(a, b);
    }
    template <class V>
    static M le(V a, V b) {
        return compare<Compare::kLe>(a, b);
    }
    template <class V>
    static M gt(V a, V b) {
        return compare<Compare::kGt>(a, b);
    }
    template <class V>
    static M ge(V a, V b) {
        return compare<Compare::kGe>(a, b);
    }
    template <class V>
    static M eq(V a, V b) {
        return compare<Compare::kEq>(a, b);
    }
    template <class V>
    static M ne(V a, V b) {
        return compare<Compare::kNe>(a, b);
    }
    /// Lanes 0 to count - 1 (count in [0, N]).
    static M firstLanes(int count) {
        if constexpr (kMaskRegister) {
            return M((1u << count) - 1u);
        } else {
            return laneIndex() < count;
        }
    }
    /// The lanes whose bit is set in `laneBits`.
    static M fromBits(std::uint32_t laneBits) {
        if constexpr (kMaskRegister) {
            return M(laneBits);
        } else {
            return I((I{} + std::int32_t(laneBits)) & (I{} + 1) << laneIndex()) != 0;
        }
    }
    static bool anyOf(M m) {
        if constexpr (kMaskRegister) {
            return m != 0;
        } else {
            return any(m);
        }
    }
    /// Bit i set for lane i, and the number of lanes set.
    static std::uint32_t bitsOf(M m) {
        if constexpr (kMaskRegister) {
            return m;
        } else {
            return bits(m);
        }
    }
    static std::uint32_t countOf(M m) {
        return std::uint32_t(__builtin_popcount(bitsOf(m)));
    }
    /// (not a) and b.
    static M andNotOf(M a, M b) {
        if constexpr (kMaskRegister) {
            return M(~a & b);
        } else {
            return andNot(a, b);
        }
    }
    /// m ? a : b lane by lane, for F, I or U.
    template <class V>
    static V select(M m, V a, V b) {
#if defined(__AVX512F__)
        if constexpr (kMaskRegister) {
            if constexpr (std::is_same_v<V, F>)
                return F(_mm512_mask_blend_ps(m, __m512(b), __m512(a)));
            else
                return V(_mm512_mask_blend_epi32(m, __m512i(b), __m512i(a)));
        } else
#endif
        {
            return m ? a : b;
        }
    }
    /// True when a and b hold the same lanes.
    static bool sameLanes(M a, M b) {
        if constexpr (kMaskRegister) {
            return a == b;
        } else {
            return all(I(a == b));
        }
    }
    /// M as an I (for code written against I), and back.
    static I vectorOf(M m) {
#if defined(__AVX512F__)
        if constexpr (kMaskRegister) {
            return I(_mm512_maskz_mov_epi32(m, _mm512_set1_epi32(-1)));
        } else
#endif
        {
            return m;
        }
    }
    static M maskOf(I v) {
        if constexpr (kMaskRegister) {
            return M(bits(v));
        } else {
            return v;
        }
    }

private:
    enum class Compare { kLt, kLe, kGt, kGe, kEq, kNe };
    // One comparison of F, I or U lanes: a compare into a mask register, or the operator's
    // vector mask. The int32 compare serves U's eq and ne (equality of the bits).
    template <Compare C, class V>
    static M compare(V a, V b) {
        static_assert(std::is_same_v<V, F> || std::is_same_v<V, I> || std::is_same_v<V, U>,
                      "lanes of F, I or U");
        static_assert(!std::is_same_v<V, U> || C == Compare::kEq || C == Compare::kNe,
                      "U lanes compare for equality only (the mask compare is signed)");
#if defined(__AVX512F__)
        if constexpr (kMaskRegister) {
            if constexpr (std::is_same_v<V, F>) {
                constexpr int kPredicate = C == Compare::kLt   ? _CMP_LT_OQ
                                           : C == Compare::kLe ? _CMP_LE_OQ
                                           : C == Compare::kGt ? _CMP_GT_OQ
                                           : C == Compare::kGe ? _CMP_GE_OQ
                                           : C == Compare::kEq ? _CMP_EQ_OQ
                                                               : _CMP_NEQ_UQ;
                return _mm512_cmp_ps_mask(__m512(a), __m512(b), kPredicate);
            } else {
                constexpr int kPredicate = C == Compare::kLt   ? _MM_CMPINT_LT
                                           : C == Compare::kLe ? _MM_CMPINT_LE
                                           : C == Compare::kGt ? _MM_CMPINT_GT
                                           : C == Compare::kGe ? _MM_CMPINT_GE
                                           : C == Compare::kEq ? _MM_CMPINT_EQ
                                                               : _MM_CMPINT_NE;
                return _mm512_cmp_epi32_mask(__m512i(a), __m512i(b), kPredicate);
            }
        } else
#endif
        {
            if constexpr (C == Compare::kLt) return I(a < b);
            if constexpr (C == Compare::kLe) return I(a <= b);
            if constexpr (C == Compare::kGt) return I(a > b);
            if constexpr (C == Compare::kGe) return I(a >= b);
            if constexpr (C == Compare::kEq) return I(a == b);
            if constexpr (C == Compare::kNe) return I(a != b);
        }
    }
#if defined(__AVX512F__)
    // AVX-512F has no movepi32_mask (AVX-512DQ has): a signed compare with zero reads the sign.
    static std::uint32_t signBits16(I mask) {
        return std::uint32_t(_mm512_cmplt_epi32_mask(__m512i(mask), _mm512_setzero_si512()));
    }
#endif
};

}  // namespace gnomon::detail
