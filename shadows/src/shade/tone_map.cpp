#include "shade/tone_map.h"

#include <cmath>

namespace gnomon::detail {

SrgbEncoder::SrgbEncoder() {
    for (int i = 0; i <= kSteps; ++i) {
        const double l = double(i) / kSteps;
        const double s = l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
        table_[std::size_t(i)] = std::uint8_t(std::lround(s * 255.0));
        wide_[std::size_t(i)] = table_[std::size_t(i)];
    }
}

}  // namespace gnomon::detail
