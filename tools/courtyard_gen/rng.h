#pragma once
// Deterministic pseudo-random numbers: the same values on every platform and standard library
// (std:: distributions are implementation-defined, so they are not used).

#include <cstdint>

namespace gnomon::courtyard {

/// SplitMix64 finaliser: a well-mixed 64-bit hash of `x`.
inline std::uint64_t mix64(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

/// Uniform in [0, 1) from the top 53 bits of a hash.
inline double unitFromHash(std::uint64_t h) {
    return double(h >> 11) * 0x1.0p-53;
}

class Rng {
public:
    explicit Rng(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() { return mix64(state_++); }
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * unitFromHash(next()); }

private:
    std::uint64_t state_;
};

}  // namespace gnomon::courtyard
