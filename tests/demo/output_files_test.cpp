#include "output_files.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace gnomon::demo {
namespace {

namespace fs = std::filesystem;

TEST(OutputFiles, MaskNamesInsertTheLightIndexBeforeTheExtension) {
    EXPECT_EQ(maskPath("out/masks.pgm", 0), fs::path("out/masks.pgm"));
    EXPECT_EQ(maskPath("out/masks.pgm", 1), fs::path("out/masks_1.pgm"));
    EXPECT_EQ(maskPath("out/masks.pgm", 12), fs::path("out/masks_12.pgm"));
    EXPECT_EQ(maskPath("m.pgm", 2), fs::path("m_2.pgm"));
    EXPECT_EQ(maskPath("dir.v2/mask", 1), fs::path("dir.v2/mask_1"));
    EXPECT_EQ(maskPath("a.b.pgm", 3), fs::path("a.b_3.pgm"));
}

TEST(OutputFiles, RequestsListColourDepthThenOneMaskPerLight) {
    const auto requests = outputRequests("c.png", "d.pfm", "m.pgm", 3);
    ASSERT_EQ(requests.size(), 5u);
    EXPECT_EQ(requests[0].kind, OutputKind::kColor);
    EXPECT_EQ(requests[1].kind, OutputKind::kDepth);
    EXPECT_EQ(requests[4].path, fs::path("m_2.pgm"));
    EXPECT_EQ(requests[4].light, 2u);
    EXPECT_TRUE(outputRequests("", "", "", 2).empty());
}

class WritableTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("gnomon_output_files_" + std::to_string(::getpid()) + "_" + info->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(WritableTest, NewFileInAnExistingDirectoryIsWritableAndNotCreated) {
    EXPECT_EQ(checkWritable(dir_ / "new.png"), "");
    EXPECT_FALSE(fs::exists(dir_ / "new.png"));
    std::ofstream(dir_ / "old.png") << "x";
    EXPECT_EQ(checkWritable(dir_ / "old.png"), "");
}

TEST_F(WritableTest, MissingDirectoryOrDirectoryTargetIsReportedWithTheFile) {
    const fs::path missing = dir_ / "nope" / "a.png";
    const std::string why = checkWritable(missing);
    EXPECT_EQ(why.rfind(missing.string(), 0), 0u) << why;
    EXPECT_NE(why.find("does not exist"), std::string::npos) << why;
    EXPECT_NE(checkWritable(dir_).find("is a directory"), std::string::npos);
    std::ofstream(dir_ / "file") << "x";
    EXPECT_NE(checkWritable(dir_ / "file" / "a.png").find("not a directory"), std::string::npos);
}

TEST_F(WritableTest, CheckOutputsNamesTheFlagAndCatchesDuplicates) {
    const std::string missing = (dir_ / "nope" / "m.pgm").string();
    const std::string a = checkOutputs(outputRequests("", "", missing, 1));
    EXPECT_EQ(a.rfind("--out-mask " + missing, 0), 0u) << a;
    const std::string same = (dir_ / "x.out").string();
    const std::string b = checkOutputs(outputRequests(same, same, "", 1));
    EXPECT_NE(b.find("--out-depth"), std::string::npos) << b;
    EXPECT_NE(b.find("same file as --out-color"), std::string::npos) << b;
    EXPECT_EQ(checkOutputs(outputRequests(dir_ / "c.png", dir_ / "d.pfm", dir_ / "m.pgm", 2)), "");
}

TEST_F(WritableTest, WriteOutputsPutsEachLightsMaskInItsFile) {
    // 2 x 1 image, two lights: light 0 = {10, 20}, light 1 = {30, 40}.
    std::uint8_t masks[4] = {10, 20, 30, 40};
    gnomon::FrameOutput frame;
    frame.masks = masks;
    ASSERT_EQ(writeOutputs(outputRequests("", "", dir_ / "m.pgm", 2), frame, 2, 1), "");
    std::ifstream in(dir_ / "m_1.pgm", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(bytes, std::string("P5\n2 1\n255\n") + char(30) + char(40));
}

}  // namespace
}  // namespace gnomon::demo
