#pragma once
// Strict parsing of the numbers gnomon-render takes on its command line: no blanks, no
// trailing characters, finite values only, so a typo is reported instead of half-read.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

namespace gnomon::demo {

/// Parses exactly `count` comma-separated finite numbers into `out`. Returns "" on success,
/// else the reason (e.g. "expected 3 comma-separated numbers, got 2").
std::string parseNumbers(std::string_view text, std::size_t count, float* out);

/// "X,Y,Z" into `out`; same contract as parseNumbers.
std::string parseVec3(std::string_view text, glm::vec3& out);

/// One finite number.
std::string parseFloat(std::string_view text, float& out);

/// A decimal integer in [minValue, maxValue].
std::string parseUnsigned(std::string_view text, std::uint32_t minValue, std::uint32_t maxValue,
                          std::uint32_t& out);

}  // namespace gnomon::demo
