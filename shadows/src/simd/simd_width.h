#pragma once
// The SIMD width abstraction the kernels are written against: N lanes of float, int32 and
// uint32 as GCC/Clang vector extensions. Arithmetic, comparisons (giving all-ones lane masks)
// and `mask ? a : b` selects are the compiler's own, so one kernel source compiles to SSE2,
// AVX2 or AVX-512 code depending only on the flags of the translation unit that instantiates
// it (simd/kernel_isa.h), and N = 1 is the scalar reference every wider path is tested
// against. Measured against Google Highway with dynamic dispatch (docs/simd.md,
// bench/simd_width_bench.cpp): kept, because it was faster at the width the CPU
// picks (on AVX-512: eye kernel ~22%, any-hit kernel 8-15% faster), bit-identical to the
// scalar path on every ISA, and adds no dependency to a module that promises GLM only.

#include <cstdint>
#include <cstring>

namespace gnomon::detail {

// Lane types per width. Spelled out per N: GCC ignores vector_size with a dependent argument
// inside a template. One lane is the plain scalar types, where comparisons give 0/1 instead
// of 0/-1 masks; the kernels only combine masks with & and use them in ?:, so both behave
// alike.
template <int N>
struct SimdTypes;
template <>
struct SimdTypes<1> {
    using F = float;
    using I = std::int32_t;
    using U = std::uint32_t;
};
#define GNOMON_SIMD_TYPES(n)                                           \
    template <>                                                        \
    struct SimdTypes<n> {                                              \
        typedef float F __attribute__((vector_size(4 * (n))));         \
        typedef std::int32_t I __attribute__((vector_size(4 * (n))));  \
        typedef std::uint32_t U __attribute__((vector_size(4 * (n)))); \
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

    static F splat(float v) { return F{} + v; }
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
};

}  // namespace gnomon::detail
