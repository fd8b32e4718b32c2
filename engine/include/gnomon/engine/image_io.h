#pragma once
// Image files of ../shared/CONTRACT.md: RGBA8 PNG, one-channel PFM, binary PGM.

#include <cstdint>
#include <filesystem>
#include <string>

namespace gnomon::engine {

/// Each returns an empty string on success, else one line naming the file and the reason.
/// Row 0 of every input buffer is the top of the image.
std::string writePng(const std::filesystem::path& path, const std::uint8_t* rgba,
                     std::uint32_t width, std::uint32_t height);
/// PFM "Pf", little-endian (negative scale), rows stored bottom to top as the format requires.
std::string writePfm(const std::filesystem::path& path, const float* values, std::uint32_t width,
                     std::uint32_t height);
/// PGM "P5", maxval 255.
std::string writePgm(const std::filesystem::path& path, const std::uint8_t* values,
                     std::uint32_t width, std::uint32_t height);

}  // namespace gnomon::engine
