#pragma once
// Tone mapping from the previous frame's range (paper 5.1): each tile converts its float
// colours to 8 bits as soon as it is shaded, so the range must be known before the frame.

namespace gnomon::detail {

/// Linear intensity range mapped to [0, 1].
struct ToneRange {
    float min = 0.0f;
    float max = 1.0f;
    bool valid = false;  ///< false before the first frame
};

/// The 8-bit sRGB curve without a table, for the shade kernel's lanes: below its linear toe
/// x * 12.92, above it a cubic in u = x^(1/4) fitted to 255 (1.055 x^(1 / 2.4) - 0.055)
/// (tools/srgb_fit.py: within 0.075 of a level, so the rounded level is the exact curve's or
/// next to it, and it is monotone). It replaced a 4097-entry table whose three gathers per
/// pixel were a quarter of the shade kernel's time (perf, courtyard, 1 thread), then a
/// degree-5 polynomial in sqrt(x) (0.09 of a level; the cubic's four fewer operations per
/// channel for a second square root: shade -0.14 ms, courtyard 1920x1200, 1 thread).
namespace srgb {
inline constexpr float kToe = 0.0031308f;
inline constexpr float kToeSlope = 12.92f * 255.0f;
inline constexpr float kCurve[4] = {-18.51674414662886f, 66.5452069792269f, 240.58535005896258f,
                                    -33.65293782081578f};
}  // namespace srgb

/// The sRGB level of x in [0, 1] plus one half, so that truncation rounds it, given
/// u = sqrt(sqrt(x)). F is float or a SIMD lane type (simd/simd_width.h); every operation is
/// IEEE, so all widths agree.
template <class F>
F srgbLevelPlusHalf(F x, F u) {
    using srgb::kCurve;
    const F curve = ((kCurve[3] * u + kCurve[2]) * u + kCurve[1]) * u + kCurve[0];
    return (x <= srgb::kToe ? x * srgb::kToeSlope : curve) + 0.5f;
}

}  // namespace gnomon::detail
