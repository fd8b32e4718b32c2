#pragma once
// Prefetching a setup step's output lines for writing. Every grid array is rewritten each
// frame, and at 2 threads the tile pass before has left many of their lines in the other
// core's cache (any tile reads any triangle's setup). A store to such a line waits until the
// other copy is invalidated, and the hardware prefetchers fetch lines shared, so the store
// still waits; PREFETCHW asks for the line exclusive, ahead of the stores.
//
// Measured (gnomon-render, courtyard 1920x1200, 2 threads, timed inside the build): the light
// grid's setup took 1.13 ms when run a second time in the same frame, 1.61 when first (the
// lines cold or in the other core), 2.41 after a pass in which the other core read them; with
// the prefetch 1.26 / 1.65 for the last two. The cost depends on where the machine places the
// two threads: in runs where the other core's copies were cheap to take, the prefetch changed
// nothing (build +0.05 ms, within the noise). Interleaved A/B of the frame in the expensive
// case, build ms: courtyard 4.32 -> 3.68, Sponza 7.47 -> 6.58, the courtyard under a sun 4.6
// -> 3.9; at 1 thread within the noise (6.80 -> 6.71).
//
// Inline assembly because __builtin_prefetch(p, 1) emits PREFETCHW only in code compiled with
// -mprfchw, and this must build for baseline x86-64. Processors without the PRFCHW feature
// decode its opcode (0F 0D) as a hint that does nothing.

#include <cstddef>

namespace gnomon::detail {

/// One line's prefetch for writing.
inline void prefetchLineForWrite(const char* p) noexcept {
#if defined(__x86_64__) || defined(__i386__)
    __asm__ volatile("prefetchw %0" : : "m"(*p));
#else
    __builtin_prefetch(p, 1);
#endif
}

/// Prefetches for writing every cache line of [p, p + bytes), bytes > 0: steps of a line from
/// p reach every line but perhaps the last, which the last byte's prefetch covers (no address
/// outside the range is formed).
inline void prefetchForWrite(const void* p, std::size_t bytes) noexcept {
    constexpr std::size_t kLine = 64;
    const char* c = static_cast<const char*>(p);
    for (std::size_t o = 0; o < bytes; o += kLine)
        prefetchLineForWrite(c + o);
    prefetchLineForWrite(c + bytes - 1);
}

}  // namespace gnomon::detail
