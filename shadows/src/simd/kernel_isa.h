#pragma once
// Instruction sets a kernel is compiled for, chosen once at run time from CPUID. Each kernel
// source is compiled once per ISA (shadows/CMakeLists.txt) into a namespace named after it,
// so code built with -mavx2 never leaks into the baseline build, and a small table maps the
// ISA to the entry points.

#include <cstdint>

namespace gnomon::detail {

enum class KernelIsa : std::uint8_t {
    kScalar,  ///< one lane: the reference
    kSse2,    ///< 4 lanes, every x86-64
    kAvx2,    ///< 8 lanes (AVX2 + FMA machines; FMA contraction stays off)
    kAvx512,  ///< 16 lanes (AVX-512F)
};

/// The widest ISA this CPU runs.
KernelIsa detectKernelIsa();
/// Name for reports ("scalar", "sse2", "avx2", "avx512").
const char* kernelIsaName(KernelIsa isa);

}  // namespace gnomon::detail
