#include "gnomon/engine/image_io.h"

#include <bit>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <span>
#include <vector>

#include <spng.h>

namespace gnomon::engine {
namespace {

using Bytes = std::vector<std::uint8_t>;

std::string describe(const std::filesystem::path& path, const std::string& reason) {
    return path.string() + ": " + reason;
}

// Every format here needs a non-empty image and sizes that stay inside int (stb's API) and
// size_t arithmetic; checked once so each writer can index freely.
std::string checkImage(const std::filesystem::path& path, const void* pixels, std::uint32_t width,
                       std::uint32_t height, std::uint32_t bytesPerPixel) {
    if (width == 0 || height == 0) {
        return describe(
            path, "empty image (" + std::to_string(width) + "x" + std::to_string(height) + ")");
    }
    if (width > INT_MAX / bytesPerPixel || height > INT_MAX / width) {
        return describe(
            path, "image too large (" + std::to_string(width) + "x" + std::to_string(height) + ")");
    }
    if (pixels == nullptr) return describe(path, "no pixel data");
    return {};
}

// Writes the whole file or reports why not; a failure at close (e.g. disk full on flush)
// counts as a failure too.
std::string writeFile(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
    errno = 0;
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (file == nullptr) {
        return describe(
            path, std::string("cannot open for writing: ") + std::strerror(errno ? errno : EIO));
    }
    const std::size_t written = std::fwrite(bytes.data(), 1, bytes.size(), file);
    const int writeErrno = errno;
    const bool closed = std::fclose(file) == 0;
    if (written != bytes.size()) {
        return describe(
            path, std::string("write failed: ") + std::strerror(writeErrno ? writeErrno : EIO));
    }
    if (!closed) {
        return describe(path, std::string("write failed: ") + std::strerror(errno ? errno : EIO));
    }
    return {};
}

void appendText(Bytes& bytes, const std::string& text) {
    bytes.insert(bytes.end(), text.begin(), text.end());
}

std::string netpbmHeader(const char* magic, std::uint32_t width, std::uint32_t height,
                         const char* scaleOrMaxval) {
    return std::string(magic) + "\n" + std::to_string(width) + " " + std::to_string(height) + "\n" +
           scaleOrMaxval + "\n";
}

}  // namespace

// PNG through libspng: zlib level 3, every row unfiltered. stb_image_write (its level 8, the
// best of five filters per row) took 84 ms for a 1280x720 walkthrough frame, longer than
// rendering it; libspng with these settings takes 13 ms and writes a 16% smaller file (293
// against 350 kB). Of levels 1, 2, 3 and 6 with each filter, unfiltered rows compressed best at
// every level (the renders' flat runs) and were fastest; level 6 halves the speed for 26% less.
std::string writePng(const std::filesystem::path& path, const std::uint8_t* rgba,
                     std::uint32_t width, std::uint32_t height) {
    if (std::string error = checkImage(path, rgba, width, height, 4); !error.empty()) return error;
    struct Context {
        spng_ctx* ctx = spng_ctx_new(SPNG_CTX_ENCODER);
        ~Context() { spng_ctx_free(ctx); }
    } encoder;
    if (encoder.ctx == nullptr) return describe(path, "PNG encoding failed: out of memory");
    spng_ihdr header{};
    header.width = width;
    header.height = height;
    header.bit_depth = 8;
    header.color_type = SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
    spng_ctx* ctx = encoder.ctx;
    int status = spng_set_option(ctx, SPNG_ENCODE_TO_BUFFER, 1);
    if (status == 0) status = spng_set_option(ctx, SPNG_IMG_COMPRESSION_LEVEL, 3);
    if (status == 0) status = spng_set_option(ctx, SPNG_FILTER_CHOICE, SPNG_FILTER_CHOICE_NONE);
    if (status == 0) status = spng_set_ihdr(ctx, &header);
    if (status == 0) {
        status = spng_encode_image(ctx, rgba, std::size_t{width} * height * 4, SPNG_FMT_PNG,
                                   SPNG_ENCODE_FINALIZE);
    }
    if (status != 0) {
        return describe(path, std::string("PNG encoding failed: ") + spng_strerror(status));
    }
    std::size_t size = 0;
    void* encoded = spng_get_png_buffer(ctx, &size, &status);
    if (encoded == nullptr) {
        return describe(path, std::string("PNG encoding failed: ") + spng_strerror(status));
    }
    // Encoding into memory first keeps file errors (with errno) separate from encoder errors.
    // The buffer is the caller's, from libspng's malloc.
    const std::unique_ptr<void, decltype(&std::free)> owned(encoded, &std::free);
    return writeFile(path, {static_cast<const std::uint8_t*>(encoded), size});
}

std::string writePfm(const std::filesystem::path& path, const float* values, std::uint32_t width,
                     std::uint32_t height) {
    if (std::string error = checkImage(path, values, width, height, 4); !error.empty()) {
        return error;
    }
    // A negative scale declares little-endian samples; rows go bottom to top (PFM convention).
    const std::string header = netpbmHeader("Pf", width, height, "-1.0");
    Bytes bytes;
    bytes.reserve(header.size() + std::size_t{width} * height * 4);
    appendText(bytes, header);
    for (std::uint32_t row = height; row-- > 0;) {
        const float* line = values + std::size_t{row} * width;
        for (std::uint32_t x = 0; x < width; ++x) {
            std::uint32_t bits = std::bit_cast<std::uint32_t>(line[x]);
            for (int b = 0; b < 4; ++b) {
                bytes.push_back(static_cast<std::uint8_t>(bits & 0xffu));
                bits >>= 8;
            }
        }
    }
    return writeFile(path, bytes);
}

std::string writePgm(const std::filesystem::path& path, const std::uint8_t* values,
                     std::uint32_t width, std::uint32_t height) {
    if (std::string error = checkImage(path, values, width, height, 1); !error.empty()) {
        return error;
    }
    const std::string header = netpbmHeader("P5", width, height, "255");
    Bytes bytes;
    bytes.reserve(header.size() + std::size_t{width} * height);
    appendText(bytes, header);
    bytes.insert(bytes.end(), values, values + std::size_t{width} * height);
    return writeFile(path, bytes);
}

}  // namespace gnomon::engine
