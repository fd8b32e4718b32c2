#pragma once
// Counting heap allocations in a test binary: include this header in exactly one source file
// of the binary (it replaces the global operator new and delete). Counting is on between
// AllocationCount::begin() and end(), from every thread. Sanitizer runtimes own operator new,
// so sanitizer builds do not count (kCountsAllocations is false there; tests skip).

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
#define GNOMON_TEST_COUNT_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer) || __has_feature(address_sanitizer)
#define GNOMON_TEST_COUNT_ALLOCATIONS 0
#endif
#endif
#ifndef GNOMON_TEST_COUNT_ALLOCATIONS
#define GNOMON_TEST_COUNT_ALLOCATIONS 1
#endif

namespace gnomon::testing {

inline constexpr bool kCountsAllocations = GNOMON_TEST_COUNT_ALLOCATIONS != 0;

struct AllocationCount {
    static inline std::atomic<bool> counting{false};
    static inline std::atomic<std::size_t> count{0};
    static void begin() {
        count = 0;
        counting = true;
    }
    /// Allocations since begin().
    static std::size_t end() {
        counting = false;
        return count.load();
    }
};

}  // namespace gnomon::testing

#if GNOMON_TEST_COUNT_ALLOCATIONS
// Not inlined: GCC would otherwise pair malloc with delete across inlined callers and report
// -Wmismatched-new-delete.
[[gnu::noinline]] void* operator new(std::size_t size) {
    if (gnomon::testing::AllocationCount::counting.load(std::memory_order_relaxed))
        gnomon::testing::AllocationCount::count.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
[[gnu::noinline]] void* operator new[](std::size_t size) {
    return operator new(size);
}
[[gnu::noinline]] void operator delete(void* p) noexcept {
    std::free(p);
}
[[gnu::noinline]] void operator delete[](void* p) noexcept {
    std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
[[gnu::noinline]] void operator delete[](void* p, std::size_t) noexcept {
    std::free(p);
}
#endif
