#include "number_parse.h"

#include <charconv>
#include <cmath>
#include <vector>

namespace gnomon::demo {
namespace {

// Built by appending: GCC 12 warns falsely (-Wrestrict, PR105329) on "literal" + std::string.
std::string quotedThen(std::string_view text, std::string_view reason) {
    std::string message = "'";
    message.append(text).append("' ").append(reason);
    return message;
}

}  // namespace

std::string parseFloat(std::string_view text, float& out) {
    std::string_view digits = text;
    // from_chars takes no leading '+'; accept one so "+1" works like it does in a shell.
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    if (digits.empty()) return "empty number";
    float value = 0.0f;
    const char* end = digits.data() + digits.size();
    const auto [ptr, ec] = std::from_chars(digits.data(), end, value);
    if (ec == std::errc::result_out_of_range) return quotedThen(text, "is out of range");
    if (ec != std::errc() || ptr != end) return quotedThen(text, "is not a number");
    if (!std::isfinite(value)) return quotedThen(text, "is not a finite number");
    out = value;
    return {};
}

std::string parseNumbers(std::string_view text, std::size_t count, float* out) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        parts.push_back(
            text.substr(start, comma == std::string_view::npos ? comma : comma - start));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    if (parts.size() != count) {
        return "expected " + std::to_string(count) + " comma-separated number" +
               (count == 1 ? "" : "s") + ", got " + std::to_string(parts.size());
    }
    for (std::size_t i = 0; i < count; ++i) {
        if (std::string error = parseFloat(parts[i], out[i]); !error.empty()) return error;
    }
    return {};
}

std::string parseVec3(std::string_view text, glm::vec3& out) {
    float values[3] = {};
    if (std::string error = parseNumbers(text, 3, values); !error.empty()) return error;
    out = glm::vec3(values[0], values[1], values[2]);
    return {};
}

std::string parseUnsigned(std::string_view text, std::uint32_t minValue, std::uint32_t maxValue,
                          std::uint32_t& out) {
    const std::string range =
        "an integer in " + std::to_string(minValue) + ".." + std::to_string(maxValue);
    std::uint64_t value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end || value < minValue || value > maxValue) {
        return "expected " + range;
    }
    out = static_cast<std::uint32_t>(value);
    return {};
}

}  // namespace gnomon::demo
