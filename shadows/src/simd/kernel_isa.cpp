#include "simd/kernel_isa.h"

namespace gnomon::detail {

KernelIsa detectKernelIsa() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f")) return KernelIsa::kAvx512;
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return KernelIsa::kAvx2;
    return KernelIsa::kSse2;
#else
    return KernelIsa::kScalar;
#endif
}

const char* kernelIsaName(KernelIsa isa) {
    switch (isa) {
        case KernelIsa::kScalar:
            return "scalar";
        case KernelIsa::kSse2:
            return "sse2";
        case KernelIsa::kAvx2:
            return "avx2";
        case KernelIsa::kAvx512:
            return "avx512";
    }
    return "unknown";
}

}  // namespace gnomon::detail
