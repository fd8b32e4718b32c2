#pragma once
// PNG encoding for the embedded textures, with stored (uncompressed) deflate blocks: the bytes
// depend on the pixels alone, never on a compression library's version, so the committed asset
// stays reproducible.

#include <cstdint>
#include <vector>

namespace gnomon::courtyard {

/// An 8-bit RGBA PNG of `rgba` (width * height * 4 bytes, row 0 at the top).
std::vector<std::uint8_t> encodePng(const std::vector<std::uint8_t>& rgba, std::uint32_t width,
                                    std::uint32_t height);

}  // namespace gnomon::courtyard
