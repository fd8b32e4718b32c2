// gnomon-render under bad and extreme input, beyond tests/demo: every malformed value of every
// flag, outputs that fail before and after rendering, scenes that are empty or hold only
// triangles the module skips, a view straight along the default up (replaced) or along an
// explicit --up (an error), and the peak_grid_bytes key. Bad input: non-zero exit status,
// exactly one stderr line naming the flag, file or value, no signal.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gltf_test_writer.h"
#include "run_process.h"

namespace gnomon::demo::test {
namespace {

namespace fs = std::filesystem;

const fs::path kRenderer = GNOMON_RENDER_EXE;

// A ground quad at y = 0 and a closed unit cube above it, written per test.
constexpr const char* kBoxOnGround =
    "v -2 0 -2\nv 2 0 -2\nv 2 0 2\nv -2 0 2\n"
    "v -0.5 1 -0.5\nv 0.5 1 -0.5\nv 0.5 1 0.5\nv -0.5 1 0.5\n"
    "v -0.5 2 -0.5\nv 0.5 2 -0.5\nv 0.5 2 0.5\nv -0.5 2 0.5\n"
    "o ground\nf 1 4 3\nf 1 3 2\n"
    "o cube\nf 5 6 7\nf 5 7 8\nf 9 12 11\nf 9 11 10\nf 8 7 11\nf 8 11 12\n"
    "f 6 5 9\nf 6 9 10\nf 7 6 10\nf 7 10 11\nf 5 8 12\nf 5 12 9\n";

class RobustCli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = engine::testing::makeTestDir(
            "robust_cli", ::testing::UnitTest::GetInstance()->current_test_info()->name());
        scene_ = (dir_ / "box.obj").string();
        engine::testing::writeText(scene_, kBoxOnGround);
    }
    void TearDown() override { fs::remove_all(dir_); }

    ProcessResult run(std::vector<std::string> args) { return runProcess(kRenderer, args, dir_); }
    // Small, fast frames of the box scene plus `args` (which may set the size and threads).
    std::vector<std::string> small(const std::vector<std::string>& args) const {
        std::vector<std::string> all = {"--scene", scene_};
        for (const auto& [flag, value] : {std::pair{"--width", "48"}, std::pair{"--height", "32"},
                                          std::pair{"--threads", "2"}}) {
            if (std::find(args.begin(), args.end(), flag) == args.end())
                all.insert(all.end(), {flag, value});
        }
        all.insert(all.end(), args.begin(), args.end());
        return all;
    }

    void expectRejected(const std::vector<std::string>& args, const std::string& mention) {
        const ProcessResult r = run(args);
        std::string call;
        for (const auto& a : args)
            call += " '" + a + "'";
        EXPECT_EQ(r.signal, 0) << call;
        EXPECT_NE(r.exitStatus, 0) << call;
        EXPECT_GT(r.exitStatus, 0) << call << " (crashed?)\nstderr: " << r.err;
        const auto lines = r.errLines();
        ASSERT_EQ(lines.size(), 1u) << call << "\nstderr: " << r.err;
        EXPECT_NE(lines[0].find(mention), std::string::npos) << call << "\nstderr: " << lines[0];
    }

    nlohmann::json expectJsonRun(const std::vector<std::string>& args) {
        std::vector<std::string> all = args;
        all.push_back("--json");
        const ProcessResult r = run(all);
        EXPECT_EQ(r.signal, 0);
        EXPECT_EQ(r.exitStatus, 0) << r.err;
        const auto lines = r.outLines();
        if (lines.empty()) {
            ADD_FAILURE() << "no stdout; stderr: " << r.err;
            return {};
        }
        return nlohmann::json::parse(lines.back());
    }

    fs::path dir_;
    std::string scene_;
};

TEST_F(RobustCli, EveryMalformedValueIsOneLineNamingTheFlag) {
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"--width", "-5"}, "--width"},
        {{"--width", "1e3"}, "--width"},
        {{"--width", "99999999999999999999"}, "--width"},
        {{"--width", "16385"}, "--width"},
        {{"--height", " 12"}, "--height"},
        {{"--height", "0x10"}, "--height"},
        {{"--threads", "0"}, "--threads"},
        {{"--threads", "-1"}, "--threads"},
        {{"--threads", "1.5"}, "--threads"},
        {{"--threads", "1025"}, "--threads"},
        {{"--fov", "-10"}, "--fov"},
        {{"--fov", "0"}, "--fov"},
        {{"--fov", "nan"}, "--fov"},
        {{"--fov", "inf"}, "--fov"},
        {{"--fov", "1e40"}, "--fov"},
        {{"--fov", "sixty"}, "--fov"},
        {{"--eye", "nan,0,0"}, "--eye"},
        {{"--eye", "1e39,0,0"}, "--eye"},
        {{"--eye", "1,2,3,4"}, "--eye"},
        {{"--eye", ""}, "--eye"},
        {{"--target", "1,,2"}, "--target"},
        {{"--up", "0,0,0"}, "--up"},
        {{"--light", ""}, "--light"},
        {{"--light", "sun:0,-1,0"}, "unknown light form 'sun'"},
        {{"--light", "POINT:0,1,0"}, "unknown light form"},
        {{"--light", "point:"}, "--light"},
        {{"--light", "point:0,1,0:"}, "--light"},
        {{"--light", "point:1,2,3,4"}, "--light"},
        {{"--light", "point:0,5,0:-1,1,1"}, "--light"},
        {{"--light", "point:0,5,0:1,1,1:1,1,1"}, "--light"},
        {{"--light", "spot:0,5,0:0,-1,0:nan"}, "--light"},
        {{"--light", "spot:0,5,0:0,-1,0:0"}, "--light"},
        {{"--light", "spot:0,5,0:nan,-1,0:30"}, "--light"},
        {{"--light", "dir:0,0,0"}, "--light"},
        {{"--shadows", "HARD"}, "--shadows"},
        {{"--samples", "0"}, "--samples"},
        {{"--frames", "-1"}, "--frames"},
        {{"--frames", "2.5"}, "--frames"},
        {{"--tile-size", "3"}, "--tile-size"},
        {{"--tile-size", "513"}, "--tile-size"},
        {{"--light-res", "0"}, "--light-res"},
        {{"--light-res", "4097"}, "--light-res"},
        {{"--spot-res", "-1"}, "--spot-res"},
        {{"--closed", "maybe"}, "--closed"},
        {{"--out-color", ""}, "--out-color"},
        {{"--json", "yes"}, "yes"},
    };
    for (const auto& [args, mention] : cases) {
        std::vector<std::string> all = {"--scene", scene_};
        all.insert(all.end(), args.begin(), args.end());
        expectRejected(all, mention);
    }
    expectRejected({"--scene", ""}, "--scene");
}

TEST_F(RobustCli, OutputsThatCannotBeWrittenNameTheFile) {
    const fs::path plain = dir_ / "plain.txt";
    engine::testing::writeText(plain, "x");
    // Checked before rendering: a file used as a directory, a name the system refuses, the
    // same file twice (also through the _1 name of a second light's mask).
    expectRejected(small({"--out-color", (plain / "c.png").string()}), "plain.txt");
    const std::string longName = (dir_ / (std::string(300, 'n') + ".png")).string();
    expectRejected(small({"--out-color", longName}), "--out-color");
    const std::string same = (dir_ / "a.png").string();
    expectRejected(small({"--out-color", same, "--out-mask", same}), "same file");
    expectRejected(small({"--light", "point:0,5,0", "--light", "point:1,5,0", "--out-mask",
                          (dir_ / "m.pgm").string(), "--out-depth", (dir_ / "m_1.pgm").string()}),
                   "same file");
    if (::geteuid() != 0) {
        const fs::path locked = dir_ / "locked";
        fs::create_directories(locked);
        fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
        expectRejected(small({"--out-depth", (locked / "d.pfm").string()}), "not writable");
        fs::permissions(locked, fs::perms::owner_all);
    }
    // Only found when writing, after the frame: a device that is always full.
    if (fs::exists("/dev/full")) {
        expectRejected(small({"--out-color", "/dev/full"}), "/dev/full");
        expectRejected(small({"--out-mask", "/dev/full"}), "/dev/full");
    }
}

TEST_F(RobustCli, EmptyAndUnrenderableScenes) {
    // A glTF with no meshes: one line saying there is nothing to render.
    engine::testing::GltfBuilder empty;
    const fs::path none = dir_ / "none.gltf";
    engine::testing::writeText(none, empty.doc.dump());  // no buffers either
    expectRejected({"--scene", none.string()}, "no triangles");

    // Triangles that are all NaN or degenerate: a valid run, every pixel background, every
    // triangle counted as skipped.
    const fs::path bad = dir_ / "bad.obj";
    engine::testing::writeText(bad,
                               "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1e999 0 0\n"
                               "f 1 2 3\nf 1 1 4\nf 1 2 5\nf 4 4 4\n");
    const fs::path mask = dir_ / "bad.pgm";
    const nlohmann::json j =
        expectJsonRun({"--scene", bad.string(), "--width", "40", "--height", "30", "--eye",
                       "0.5,0.5,3", "--target", "0.5,0.3,0", "--out-mask", mask.string()});
    ASSERT_TRUE(j.is_object());
    EXPECT_EQ(j["triangles"], 4);
    EXPECT_EQ(j["skipped_triangles"], 4);
    EXPECT_EQ(j["eye_triangle_refs"], 0);
    std::ifstream in(mask, std::ios::binary);
    const std::string pgm((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GE(pgm.size(), 40u * 30u);
    for (std::size_t i = pgm.size() - 40 * 30; i < pgm.size(); ++i)
        ASSERT_EQ(static_cast<unsigned char>(pgm[i]), 128u) << i;
}

TEST_F(RobustCli, ViewAlongTheDefaultUpIsRenderedAndAlongAGivenUpIsAnError) {
    const std::vector<std::string> down = {"--eye", "0,10,0", "--target", "0,0,0"};
    // No --up: the default +Y is replaced by -Z (noted on stderr) and the frame is exactly
    // the one rendered with --up 0,0,-1.
    std::vector<std::string> a = small(down), b = small(down);
    a.insert(a.end(), {"--out-mask", (dir_ / "a.pgm").string()});
    b.insert(b.end(), {"--up", "0,0,-1", "--out-mask", (dir_ / "b.pgm").string()});
    const ProcessResult ra = run(a), rb = run(b);
    ASSERT_EQ(ra.exitStatus, 0) << ra.err;
    ASSERT_EQ(rb.exitStatus, 0) << rb.err;
    EXPECT_NE(ra.err.find("--up 0,0,-1"), std::string::npos) << ra.err;
    std::ifstream fa(dir_ / "a.pgm", std::ios::binary), fb(dir_ / "b.pgm", std::ios::binary);
    const std::string ma((std::istreambuf_iterator<char>(fa)), std::istreambuf_iterator<char>());
    const std::string mb((std::istreambuf_iterator<char>(fb)), std::istreambuf_iterator<char>());
    EXPECT_FALSE(ma.empty());
    EXPECT_EQ(ma, mb);
    // An explicit up along the view cannot be honoured: an error naming --up.
    std::vector<std::string> c = small(down);
    c.insert(c.end(), {"--up", "0,1,0"});
    expectRejected(c, "--up 0,1,0");
    std::vector<std::string> d = small(down);
    d.insert(d.end(), {"--up", "0,-2,0"});
    expectRejected(d, "parallel");
    // Too far apart to measure in float.
    expectRejected(small({"--eye", "3e38,0,0", "--target", "-3e38,0,0"}), "too far apart");
}

TEST_F(RobustCli, ExtremeButValidValuesRender) {
    const std::vector<std::vector<std::string>> cases = {
        {"--width", "1", "--height", "1"},
        {"--width", "4096", "--height", "1", "--tile-size", "4"},
        {"--fov", "179.9"},
        {"--fov", "0.01"},
        {"--light-res", "1", "--spot-res", "1", "--light", "spot:0,5,0:0,-1,0:170"},
        // 512, not 4096: the ground quad alone then covers ~16M cells of 6 x 4096^2, which
        // takes 4 GB and 40 s (docs/robustness.md: memory per reference).
        {"--light-res", "512", "--tile-size", "512"},
        {"--light", "point:0.5,2,0.5"},                 // at a corner of the cube
        {"--light", "point:0,0,0"},                     // in the ground plane
        {"--eye", "0,1.5,0", "--target", "1,1.5,0.3"},  // inside the closed cube
        {"--threads", "64"},
    };
    for (const auto& args : cases) {
        std::string call;
        for (const auto& a : args)
            call += " " + a;
        SCOPED_TRACE(call);
        const nlohmann::json j = expectJsonRun(small(args));
        ASSERT_TRUE(j.is_object());
        EXPECT_EQ(j["skipped_triangles"], 0);
    }
}

TEST_F(RobustCli, LargeImage8192Squared) {
    // ~3 s on 2 threads in Release; the module tests compare 4096^2 with the reference.
    const fs::path mask = dir_ / "big.pgm";
    const nlohmann::json j =
        expectJsonRun(small({"--width", "8192", "--height", "8192", "--eye", "3,4,5", "--target",
                             "0,0.5,0", "--out-mask", mask.string()}));
    ASSERT_TRUE(j.is_object());
    EXPECT_EQ(j["eye_rays"], 8192ull * 8192ull);
    EXPECT_EQ(fs::file_size(mask), std::string("P5\n8192 8192\n255\n").size() + 8192ull * 8192ull);
}

TEST_F(RobustCli, JsonReportsPeakGridBytes) {
    const nlohmann::json j = expectJsonRun(
        small({"--frames", "3", "--light", "point:0,5,0", "--light", "spot:1,4,1:-1,-4,-1:50"}));
    ASSERT_TRUE(j.is_object());
    ASSERT_TRUE(j.contains("peak_grid_bytes"));
    EXPECT_GT(j["peak_grid_bytes"].get<std::uint64_t>(), 0u);
    EXPECT_GE(j["peak_grid_bytes"].get<std::uint64_t>(), j["grid_bytes"].get<std::uint64_t>());
}

}  // namespace
}  // namespace gnomon::demo::test
