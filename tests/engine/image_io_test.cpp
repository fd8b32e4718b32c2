// Writes each format, reads the file back with an independent reader (stb_image for PNG, a
// hand parser for PFM/PGM) and compares against hand-made buffers.

#include "gnomon/engine/image_io.h"

#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <stb/stb_image.h>

namespace gnomon::engine {
namespace {

namespace fs = std::filesystem;

class ImageIoTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("gnomon_image_io_" + std::to_string(::getpid()) + "_" + info->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    static std::vector<std::uint8_t> readAll(const fs::path& path) {
        std::ifstream in(path, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

    fs::path dir_;
};

TEST_F(ImageIoTest, PngRoundTripKeepsEveryChannelAndRowOrder) {
    // 3 x 2 pixels, every byte distinct so a row flip or channel swap cannot go unnoticed.
    const std::uint32_t w = 3, h = 2;
    std::vector<std::uint8_t> rgba(w * h * 4);
    for (std::size_t i = 0; i < rgba.size(); ++i)
        rgba[i] = static_cast<std::uint8_t>(10 * i + 3);
    const fs::path file = dir_ / "image.png";
    ASSERT_EQ(writePng(file, rgba.data(), w, h), "");

    int rw = 0, rh = 0, channels = 0;
    stbi_uc* pixels = stbi_load(file.c_str(), &rw, &rh, &channels, 4);
    ASSERT_NE(pixels, nullptr) << stbi_failure_reason();
    EXPECT_EQ(rw, 3);
    EXPECT_EQ(rh, 2);
    EXPECT_EQ(channels, 4);  // stored as RGBA, not converted to RGB or grey
    const std::vector<std::uint8_t> back(pixels, pixels + rgba.size());
    stbi_image_free(pixels);
    EXPECT_EQ(back, rgba);
}

TEST_F(ImageIoTest, PfmIsLittleEndianWithRowsBottomToTop) {
    const float inf = std::numeric_limits<float>::infinity();
    // Row 0 (top) = {1, 2, inf}; row 1 (bottom) = {-0.5, 0.25, 1000}.
    const std::vector<float> values = {1.0f, 2.0f, inf, -0.5f, 0.25f, 1000.0f};
    const fs::path file = dir_ / "depth.pfm";
    ASSERT_EQ(writePfm(file, values.data(), 3, 2), "");

    const std::vector<std::uint8_t> bytes = readAll(file);
    const std::string header = "Pf\n3 2\n-1.0\n";
    ASSERT_EQ(bytes.size(), header.size() + 6 * 4);
    EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + header.size()), header);

    // IEEE-754 bit patterns written out by hand, least significant byte first:
    // -0.5 = 0xBF000000, 0.25 = 0x3E800000, 1000 = 0x447A0000, 1 = 0x3F800000,
    // 2 = 0x40000000, +inf = 0x7F800000. The bottom row comes first in the file.
    const std::vector<std::uint8_t> expected = {
        0x00, 0x00, 0x00, 0xBF, 0x00, 0x00, 0x80, 0x3E, 0x00, 0x00, 0x7A, 0x44,  // bottom row
        0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0x40, 0x00, 0x00, 0x80, 0x7F,  // top row
    };
    EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + header.size(), bytes.end()), expected);
}

TEST_F(ImageIoTest, PgmIsBinaryWithMaxval255AndRowsTopToBottom) {
    const std::vector<std::uint8_t> values = {0, 128, 255, 7, 1, 2, 3, 4};  // 4 x 2
    const fs::path file = dir_ / "mask.pgm";
    ASSERT_EQ(writePgm(file, values.data(), 4, 2), "");

    const std::vector<std::uint8_t> bytes = readAll(file);
    const std::string header = "P5\n4 2\n255\n";
    ASSERT_EQ(bytes.size(), header.size() + values.size());
    EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + header.size()), header);
    EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + header.size(), bytes.end()), values);
}

TEST_F(ImageIoTest, UnwritablePathGivesOneLineNamingTheFile) {
    const std::uint8_t pixel[4] = {1, 2, 3, 4};
    const float depth = 1.0f;
    const fs::path file = dir_ / "missing-directory" / "out";
    for (const std::string& error :
         {writePng(file, pixel, 1, 1), writePfm(file, &depth, 1, 1), writePgm(file, pixel, 1, 1)}) {
        EXPECT_NE(error.find(file.string()), std::string::npos) << error;
        EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    }
    EXPECT_FALSE(fs::exists(file));
}

TEST_F(ImageIoTest, EmptyOrMissingPixelsAreRejectedWithoutWriting) {
    const std::uint8_t pixel[4] = {1, 2, 3, 4};
    const fs::path file = dir_ / "bad.png";
    EXPECT_NE(writePng(file, pixel, 0, 1), "");
    EXPECT_NE(writePng(file, nullptr, 1, 1), "");
    EXPECT_NE(writePfm(file, nullptr, 2, 2), "");
    EXPECT_NE(writePgm(file, pixel, 1, 0), "");
    EXPECT_FALSE(fs::exists(file));
}

}  // namespace
}  // namespace gnomon::engine
