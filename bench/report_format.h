#pragma once
// Number formatting shared by the Markdown report and the SVG charts.

#include <cmath>
#include <cstdio>
#include <string>

namespace gnomon::bench {

/// Fixed-point with `digits` decimals; an em dash for NaN or infinity.
inline std::string fixed(double v, int digits) {
    if (!std::isfinite(v)) return "\xE2\x80\x94";
    char text[48];
    std::snprintf(text, sizeof text, "%.*f", digits, v);
    return text;
}

/// Three significant figures at most, no exponent for the magnitudes a frame report holds.
inline std::string sig3(double v) {
    if (!std::isfinite(v)) return "\xE2\x80\x94";
    const double a = std::fabs(v);
    return fixed(v, a >= 100.0 ? 0 : a >= 10.0 ? 1 : a >= 1.0 ? 2 : 3);
}

/// 31796 -> "31,796".
inline std::string thousands(unsigned long long n) {
    std::string digits = std::to_string(n), out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return out;
}

}  // namespace gnomon::bench
