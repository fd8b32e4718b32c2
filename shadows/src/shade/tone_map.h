#pragma once
// Tone mapping from the previous frame's range (paper 5.1): each tile converts its float
// colours to 8 bits as soon as it is shaded, so the range must be known before the frame.

#include <array>
#include <cstdint>

namespace gnomon::detail {

/// Linear intensity range mapped to [0, 1].
struct ToneRange {
    float min = 0.0f;
    float max = 1.0f;
    bool valid = false;  ///< false before the first frame
};

/// Linear [0, 1] to 8-bit sRGB through a table (4096 steps: finer than 8-bit sRGB needs near 0).
class SrgbEncoder {
public:
    static constexpr int kSteps = 4096;

    SrgbEncoder();
    std::uint8_t encode(float linear) const {
        const float c = linear * float(kSteps);
        const int i = c > 0.0f ? (c < float(kSteps) ? int(c + 0.5f) : kSteps) : 0;
        return table_[std::size_t(i)];
    }
    /// The same table as int32, which a SIMD kernel gathers (shade/shade_kernel.inl).
    const std::int32_t* wideTable() const { return wide_.data(); }

private:
    std::array<std::uint8_t, kSteps + 1> table_;
    std::array<std::int32_t, kSteps + 1> wide_;
};

}  // namespace gnomon::detail
