// Runs the built gnomon-render binary: exit statuses, the one-line stderr rule, the --json
// line, and the output files against a hand-computed view of tests/demo/data/box_on_ground.obj.

#include <unistd.h>

#include <algorithm>
#include <cmath>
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
#include <nlohmann/json.hpp>

#include "gnomon/options.h"
#include "run_process.h"

namespace gnomon::demo::test {
namespace {

namespace fs = std::filesystem;

const fs::path kRenderer = GNOMON_RENDER_EXE;
const fs::path kScene = fs::path(GNOMON_TEST_DATA_DIR) / "box_on_ground.obj";

class GnomonRenderCli : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("gnomon_render_cli_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    ProcessResult run(const std::vector<std::string>& args) {
        return runProcess(kRenderer, args, dir_);
    }

    // A bad input: non-zero status (exactly `status` if given), exactly one stderr line, and
    // that line names `mention` (the flag, file or value at fault).
    void expectRejected(const std::vector<std::string>& args, const std::string& mention,
                        int status) {
        const ProcessResult r = run(args);
        std::string call;
        for (const auto& a : args)
            call += " " + a;
        EXPECT_EQ(r.signal, 0) << call;
        EXPECT_EQ(r.exitStatus, status) << call << "\nstderr: " << r.err;
        const auto lines = r.errLines();
        ASSERT_EQ(lines.size(), 1u) << call << "\nstderr: " << r.err;
        EXPECT_NE(lines[0].find(mention), std::string::npos) << call << "\nstderr: " << lines[0];
    }

    fs::path dir_;
};

struct Netpbm {
    std::string magic;
    int width = 0, height = 0;
    std::string scale;  // maxval for PGM, scale for PFM
    std::vector<std::uint8_t> data;
};

// Independent reader for the single-whitespace headers CONTRACT.md files use.
Netpbm readNetpbm(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    Netpbm image;
    in >> image.magic >> image.width >> image.height >> image.scale;
    in.get();  // the single whitespace byte before the samples
    image.data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return image;
}

// PFM samples as row-0-at-top floats (the file stores rows bottom to top).
std::vector<float> pfmTopDown(const Netpbm& image) {
    std::vector<float> values(std::size_t(image.width) * image.height);
    for (int fileRow = 0; fileRow < image.height; ++fileRow) {
        const int row = image.height - 1 - fileRow;
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* b = &image.data[(std::size_t(fileRow) * image.width + x) * 4];
            const std::uint32_t bits =
                b[0] | (b[1] << 8) | (b[2] << 16) | (std::uint32_t(b[3]) << 24);
            float v;
            std::memcpy(&v, &bits, 4);
            values[std::size_t(row) * image.width + x] = v;
        }
    }
    return values;
}

// The hand-computed view: eye 10 above the ground looking straight down, image right = +x,
// image up = -z, so pixel (x, y) sees the ray through
//   xs = ((x + 0.5) / (W / 2) - 1) * aspect * tan(fov / 2),  ys = (1 - (y + 0.5) / (H / 2)) *
//   tan(fov / 2)
// per unit of depth below the eye, and a plane at distance d along the view axis is hit at
// eye distance d * sqrt(1 + xs^2 + ys^2).
constexpr int kW = 128, kH = 96;
constexpr double kFov = 30.0;
const std::vector<std::string> kView = {
    "--scene",  kScene.string(), "--width", "128",    "--height", "96", "--eye",     "0,10,0",
    "--target", "0,0,0",         "--up",    "0,0,-1", "--fov",    "30", "--threads", "2"};

double tanHalf() {
    return std::tan(kFov * 0.5 * 3.14159265358979323846 / 180.0);
}
double planeHitDistance(int x, int y, double axisDistance) {
    const double xs = ((x + 0.5) / (kW / 2.0) - 1.0) * (double(kW) / kH) * tanHalf();
    const double ys = (1.0 - (y + 0.5) / (kH / 2.0)) * tanHalf();
    return axisDistance * std::sqrt(1.0 + xs * xs + ys * ys);
}
// World x seen by column x on the ground plane (row kH/2 - 1 and kH/2 straddle z = 0).
double groundX(int x) {
    return ((x + 0.5) / (kW / 2.0) - 1.0) * (double(kW) / kH) * tanHalf() * 10.0;
}

// Pixels chosen by hand: with a light at (0,5,0) the cube (|x|,|z| <= 0.5, y 1..2) shadows the
// ground for |x| < 0.5 * 5 / 3 = 0.833; from the eye the cube hides the ground for
// |x| < 0.5 * 10 / 8 = 0.625. Column 77 sees ground x = 0.754: visible and shadowed.
// Column 92 sees x = 1.563: lit (its light ray passes y = 2 at x = 0.94). The image centre
// sees the cube's top face (axis distance 8); the corner sees nothing (the ground ends at 2).
constexpr int kShadowX = 77, kLitX = 92, kRow = kH / 2, kCentreX = kW / 2;

TEST_F(GnomonRenderCli, HandComputedShadowDepthAndColour) {
    ASSERT_GT(groundX(kShadowX), 0.625);
    ASSERT_LT(groundX(kShadowX), 0.833);
    ASSERT_GT(groundX(kLitX), 1.2);
    std::vector<std::string> args = kView;
    args.insert(args.end(),
                {"--light", "point:0,5,0", "--out-color", (dir_ / "c.png").string(), "--out-depth",
                 (dir_ / "d.pfm").string(), "--out-mask", (dir_ / "m.pgm").string()});
    const ProcessResult r = run(args);
    ASSERT_EQ(r.exitStatus, 0) << r.err;

    const Netpbm mask = readNetpbm(dir_ / "m.pgm");
    ASSERT_EQ(mask.magic, "P5");
    ASSERT_EQ(mask.width, kW);
    ASSERT_EQ(mask.height, kH);
    EXPECT_EQ(mask.scale, "255");
    ASSERT_EQ(mask.data.size(), std::size_t(kW) * kH);
    auto maskAt = [&](int x, int y) { return int(mask.data[std::size_t(y) * kW + x]); };
    EXPECT_EQ(maskAt(kShadowX, kRow), 0);
    EXPECT_EQ(maskAt(kW - 1 - kShadowX, kRow), 0);  // mirror image across the cube
    EXPECT_EQ(maskAt(kLitX, kRow), 255);
    EXPECT_EQ(maskAt(kCentreX, kRow), 255);  // the cube's top faces the light
    EXPECT_EQ(maskAt(0, 0), 128);
    EXPECT_EQ(maskAt(kW - 1, kH - 1), 128);

    const Netpbm depthFile = readNetpbm(dir_ / "d.pfm");
    ASSERT_EQ(depthFile.magic, "Pf");
    ASSERT_EQ(depthFile.width, kW);
    ASSERT_EQ(depthFile.height, kH);
    EXPECT_LT(std::stod(depthFile.scale), 0.0);  // little-endian
    ASSERT_EQ(depthFile.data.size(), std::size_t(kW) * kH * 4);
    const std::vector<float> depth = pfmTopDown(depthFile);
    auto depthAt = [&](int x, int y) { return double(depth[std::size_t(y) * kW + x]); };
    EXPECT_NEAR(depthAt(kLitX, kRow), planeHitDistance(kLitX, kRow, 10.0), 1e-3);
    EXPECT_NEAR(depthAt(kShadowX, kRow), planeHitDistance(kShadowX, kRow, 10.0), 1e-3);
    EXPECT_NEAR(depthAt(kCentreX, kRow), planeHitDistance(kCentreX, kRow, 8.0), 1e-3);
    EXPECT_EQ(depthAt(0, 0), std::numeric_limits<double>::infinity());

    int w = 0, h = 0, n = 0;
    stbi_uc* png = stbi_load((dir_ / "c.png").c_str(), &w, &h, &n, 4);
    ASSERT_NE(png, nullptr);
    ASSERT_EQ(w, kW);
    ASSERT_EQ(h, kH);
    auto px = [&](int x, int y, int c) { return int(png[(std::size_t(y) * kW + x) * 4 + c]); };
    // Background is one uniform colour (its alpha is the module's business, not checked here).
    for (int c = 0; c < 4; ++c)
        EXPECT_EQ(px(0, 0, c), px(kW - 1, kH - 1, c));
    EXPECT_EQ(px(kLitX, kRow, 3), 255);
    EXPECT_EQ(px(kShadowX, kRow, 3), 255);
    const int lit = px(kLitX, kRow, 0) + px(kLitX, kRow, 1) + px(kLitX, kRow, 2);
    const int shadowed = px(kShadowX, kRow, 0) + px(kShadowX, kRow, 1) + px(kShadowX, kRow, 2);
    EXPECT_GT(lit, shadowed);
    stbi_image_free(png);
}

TEST_F(GnomonRenderCli, ShadowsOffLightsEverySurfaceFacingTheLight) {
    std::vector<std::string> args = kView;
    args.insert(args.end(), {"--light", "point:0,5,0", "--shadows", "off", "--out-mask",
                             (dir_ / "m.pgm").string()});
    const ProcessResult r = run(args);
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    const Netpbm mask = readNetpbm(dir_ / "m.pgm");
    ASSERT_EQ(mask.data.size(), std::size_t(kW) * kH);
    EXPECT_EQ(mask.data[std::size_t(kRow) * kW + kShadowX], 255);
    EXPECT_EQ(mask.data[0], 128);
}

TEST_F(GnomonRenderCli, SecondLightsMaskGoesToUnderscoreOneBesideTheFirst) {
    std::vector<std::string> args = kView;
    args.insert(args.end(), {"--light", "point:0,5,0", "--light", "spot:0,5,0:0,-1,0:90",
                             "--out-mask", (dir_ / "m.pgm").string()});
    const ProcessResult r = run(args);
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    ASSERT_TRUE(fs::exists(dir_ / "m.pgm"));
    ASSERT_TRUE(fs::exists(dir_ / "m_1.pgm"));
    EXPECT_FALSE(fs::exists(dir_ / "m_2.pgm"));
    for (const char* name : {"m.pgm", "m_1.pgm"}) {
        const Netpbm mask = readNetpbm(dir_ / name);
        ASSERT_EQ(mask.data.size(), std::size_t(kW) * kH) << name;
        // The spot (45 degree half angle) covers both test pixels, so both masks agree there.
        EXPECT_EQ(mask.data[std::size_t(kRow) * kW + kShadowX], 0) << name;
        EXPECT_EQ(mask.data[std::size_t(kRow) * kW + kLitX], 255) << name;
    }
}

TEST_F(GnomonRenderCli, JsonLastLineHasEveryRequiredKey) {
    const ProcessResult r = run({"--scene", kScene.string(), "--width", "64", "--height", "48",
                                 "--frames", "3", "--threads", "2", "--json"});
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    const auto lines = r.outLines();
    ASSERT_FALSE(lines.empty());
    const nlohmann::json j = nlohmann::json::parse(lines.back());
    ASSERT_TRUE(j.is_object());
    for (const char* key : {"scene",
                            "triangles",
                            "width",
                            "height",
                            "threads",
                            "frames",
                            "lights",
                            "shadows",
                            "build_ms",
                            "eye_ms",
                            "shadow_ms",
                            "shade_ms",
                            "frame_ms",
                            "eye_mrays_per_s",
                            "shadow_mrays_per_s",
                            "fps",
                            "flatten_ms",
                            "grid_bytes",
                            "shadow_rays_traced",
                            "shadow_early_lit",
                            "shadow_back_facing",
                            "skipped_triangles",
                            "tile_size",
                            "light_grid_resolution"}) {
        EXPECT_TRUE(j.contains(key)) << key;
    }
    EXPECT_EQ(j["triangles"], 14);  // 2 ground + 12 cube, counted in the .obj by hand
    EXPECT_EQ(j["width"], 64);
    EXPECT_EQ(j["height"], 48);
    EXPECT_EQ(j["threads"], 2);
    EXPECT_EQ(j["frames"], 3);
    EXPECT_EQ(j["lights"], 1);
    EXPECT_EQ(j["shadows"], "hard");
    EXPECT_EQ(j["eye_rays"], 64 * 48);
    EXPECT_EQ(j["skipped_triangles"], 0);
    // The default point light's cube, asked for at the default cells per face. Its 14 large
    // triangles, each over hundreds of cells, make frames after the first build it coarser, down
    // to half (Options::adaptLightResolution); they are far inside the reference budget, so the
    // budget halves nothing.
    ASSERT_EQ(j["light_resolutions"].size(), 1u);
    const std::uint32_t used = j["light_resolutions"][0].get<std::uint32_t>();
    EXPECT_LT(used, Options{}.cubeFaceResolution);
    EXPECT_GE(used, Options{}.cubeFaceResolution / 2);
    for (const char* key : {"build_ms", "eye_ms", "shadow_ms", "shade_ms", "frame_ms"}) {
        EXPECT_GE(j[key].get<double>(), 0.0) << key;
    }
    if (!j["fps"].is_null()) {
        EXPECT_NEAR(j["fps"].get<double>(), 1000.0 / j["frame_ms"].get<double>(), 1e-6);
    }
}

// --fixed-light-res builds exactly the asked resolution on every frame; without it the same
// scene's later frames build a coarser cube (the test above).
TEST_F(GnomonRenderCli, FixedLightResBuildsTheAskedResolutionEveryFrame) {
    for (const bool fixed : {true, false}) {
        std::vector<std::string> args = {
            "--scene", kScene.string(), "--width", "64",    "--height", "48", "--frames",
            "3",       "--light-res",   "130",     "--json"};
        if (fixed) args.push_back("--fixed-light-res");
        const ProcessResult r = run(args);
        ASSERT_EQ(r.exitStatus, 0) << r.err;
        const nlohmann::json j = nlohmann::json::parse(r.outLines().back());
        EXPECT_EQ(j["light_grid_resolution"], 130);
        ASSERT_EQ(j["light_resolutions"].size(), 1u);
        const std::uint32_t used = j["light_resolutions"][0].get<std::uint32_t>();
        if (fixed)
            EXPECT_EQ(used, 130u);
        else
            EXPECT_LT(used, 130u);
    }
}

// The resolution each light's grid actually used, against Options::maxGridReferences (2^25,
// the default): 64 copies of a 2000-unit triangle stacked under a 90-degree spot 1 above them
// (tests/robust/grid_budget_test.cpp's case) each cover the spot's whole footprint, so its grid
// holds 64 x res^2 references. Asked for 4096, it is halved while that exceeds 2^25: 4096
// (2^30), 2048 (2^28), 1024 (2^26), then 512 (2^24) fits. A point light beside it keeps its
// default (150): even all six faces full would be 64 x 6 x 150^2 = 8.6M references.
TEST_F(GnomonRenderCli, JsonGivesEachLightsGridResolutionAfterTheBudgetHalvedIt) {
    std::ofstream obj(dir_ / "stack.obj");
    for (int i = 0; i < 64; ++i) {
        const double y = -0.01 * i;
        obj << "v -1000 " << y << " 1000\nv 1000 " << y << " 1000\nv 0 " << y << " -1000\n";
    }
    for (int i = 0; i < 64; ++i)
        obj << "f " << 3 * i + 1 << ' ' << 3 * i + 2 << ' ' << 3 * i + 3 << '\n';
    obj.close();
    const ProcessResult r =
        run({"--scene", (dir_ / "stack.obj").string(), "--width", "64", "--height", "48", "--eye",
             "0.6,1.6,0.9", "--target", "0,0,0", "--light", "spot:0.05,1,0.02:0,-1,0:90", "--light",
             "point:0.05,1,0.02", "--spot-res", "4096", "--threads", "2", "--json"});
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    // The module says so once, as a note on stderr.
    EXPECT_NE(r.err.find("lights[0]: shadow grid resolution reduced from 4096 to 512"),
              std::string::npos)
        << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.outLines().back());
    EXPECT_EQ(j["spot_grid_resolution"], 4096);  // what was asked
    EXPECT_EQ(j["light_resolutions"], nlohmann::json::array({512u, Options{}.cubeFaceResolution}));
}

TEST_F(GnomonRenderCli, MalformedValuesExitOneWithOneLineNamingTheFlag) {
    const std::string scene = kScene.string();
    expectRejected({"--scene", scene, "--width", "abc"}, "--width", 1);
    expectRejected({"--scene", scene, "--width", "0"}, "--width", 1);
    expectRejected({"--scene", scene, "--height", "-3"}, "--height", 1);
    expectRejected({"--scene", scene, "--threads", "0"}, "--threads", 1);
    expectRejected({"--scene", scene, "--frames", "0"}, "--frames", 1);
    expectRejected({"--scene", scene, "--fov", "180"}, "--fov", 1);
    expectRejected({"--scene", scene, "--eye", "1,2"}, "--eye", 1);
    expectRejected({"--scene", scene, "--target", "1,x,2"}, "--target", 1);
    expectRejected({"--scene", scene, "--shadows", "medium"}, "--shadows", 1);
    expectRejected({"--scene", scene, "--light", "point:1,2"}, "--light point:1,2", 1);
    expectRejected({"--scene", scene, "--light", "spot:0,5,0:0,0,0:45"}, "--light", 1);
    expectRejected({"--scene", scene, "--light", "spot:0,5,0:0,-1,0:171"}, "--light", 1);
    expectRejected({"--scene", scene, "--light", "disk:0,5,0:0,-1,0:-1"}, "--light", 1);
    expectRejected({"--scene", scene, "--light", "point:0,5,0:1,1"}, "--light", 1);
    expectRejected({"--scene", scene, "--eye", "0,1,0", "--target", "0,1,0"}, "--eye", 1);
}

TEST_F(GnomonRenderCli, UnknownFlagOrLightFormIsRejected) {
    expectRejected({"--scene", kScene.string(), "--bogus"}, "--bogus", 1);
    expectRejected({"--scene", kScene.string(), "--light", "cone:0,1,0"}, "cone", 1);
    expectRejected({"--scene", kScene.string(), "--width"}, "--width", 1);
}

// Soft shadows of the hand-computed view, lit by the rect light x in [-0.5, 0.5], z in
// [-0.5, 0.5] at y = 5 instead of the point at its centre. A ray from light point (lx, 5, lz)
// to ground point (gx, 0, ~0) with gx > 0.5 passes the cube (top at y = 2, |x| <= 0.5) iff
// it is at x <= 0.5 where it crosses y = 2: 0.6 gx + 0.4 lx <= 0.5 (at y = 1 it is farther
// out, and its z stays within 0.2). So the visible fraction is the share of lx above
// 1.25 - 1.5 gx: clamp(1.5 gx - 0.75, 0, 1).
double rectVisible(int x) {
    return std::clamp(1.5 * groundX(x) - 0.75, 0.0, 1.0);
}

TEST_F(GnomonRenderCli, SoftShadowsOfARectLightMatchTheHandComputedFraction) {
    std::vector<std::string> args = kView;
    args.insert(args.end(),
                {"--light", "rect:0,5,0:1,0,0:0,0,1", "--shadows", "soft", "--samples", "256",
                 "--out-mask", (dir_ / "m.pgm").string(), "--json", "--soft-regular-grid"});
    const ProcessResult r = run(args);
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    const Netpbm mask = readNetpbm(dir_ / "m.pgm");
    ASSERT_EQ(mask.data.size(), std::size_t(kW) * kH);
    std::size_t checked = 0;
    for (int x = 80; x < kW; ++x) {             // ground beyond the cube's silhouette (x > 0.625)
        if (std::abs(groundX(x)) > 1.9) break;  // the ground ends at 2
        for (int y : {kRow - 1, kRow}) {
            // 256 stratified rays: a 16-stratum column is cut by the shadow's edge, so the
            // estimate is within a few percent; 255ths rounding on top.
            EXPECT_NEAR(mask.data[std::size_t(y) * kW + x] / 255.0, rectVisible(x), 0.03)
                << "column " << x << " ground x " << groundX(x);
            ++checked;
        }
    }
    EXPECT_GT(checked, 30u);
    EXPECT_GT(rectVisible(kShadowX), 0.2);  // the test pixel is in the penumbra
    EXPECT_NEAR(mask.data[std::size_t(kRow) * kW + kShadowX] / 255.0, rectVisible(kShadowX), 0.03);
    EXPECT_EQ(mask.data[0], 128);

    const nlohmann::json j = nlohmann::json::parse(r.outLines().back());
    EXPECT_EQ(j["shadows"], "soft");
    EXPECT_EQ(j["soft_samples"], 256);
    EXPECT_EQ(j["soft_lights"], 1);
    EXPECT_GT(j["soft_rays"].get<double>(), 0.0);
    EXPECT_GT(j["soft_cells_per_ray"].get<double>(), 0.0);
    EXPECT_GT(j["soft_regular_cells_per_ray"].get<double>(), 0.0);
    EXPECT_TRUE(j.contains("soft_mrays_per_s"));
}

TEST_F(GnomonRenderCli, AreaLightsCastTheHardShadowOfTheirCentreWithHardShadows) {
    std::vector<std::uint8_t> point;
    for (const char* light :
         {"point:0,5,0", "rect:0,5,0:1,0,0:0,0,1", "disk:0,5,0:0,-1,0:0.5", "sphere:0,5,0:0.5"}) {
        std::vector<std::string> args = kView;
        args.insert(args.end(), {"--light", light, "--out-mask", (dir_ / "m.pgm").string()});
        const ProcessResult r = run(args);
        ASSERT_EQ(r.exitStatus, 0) << light << ": " << r.err;
        const Netpbm mask = readNetpbm(dir_ / "m.pgm");
        if (point.empty())
            point = mask.data;
        else
            EXPECT_EQ(mask.data, point) << light;
    }
}

TEST_F(GnomonRenderCli, DiskAndSphereLightsCastPenumbraeWithSoftShadows) {
    for (const char* light : {"disk:0,5,0:0,-1,0:0.5", "sphere:0,5,0:0.5"}) {
        std::vector<std::string> args = kView;
        args.insert(args.end(),
                    {"--light", light, "--shadows", "soft", "--out-mask", (dir_ / "m.pgm").string(),
                     "--denoise", "--temporal", "--frames", "3"});
        const ProcessResult r = run(args);
        ASSERT_EQ(r.exitStatus, 0) << light << ": " << r.err;
        const Netpbm mask = readNetpbm(dir_ / "m.pgm");
        // Penumbra at the test pixel, full light far out, as for the rect light.
        const int v = mask.data[std::size_t(kRow) * kW + kShadowX];
        EXPECT_GT(v, 10) << light;
        EXPECT_LT(v, 245) << light;
        EXPECT_EQ(mask.data[std::size_t(kRow) * kW + kLitX], 255) << light;
    }
}

TEST_F(GnomonRenderCli, UnwritableOutputIsRejectedBeforeRendering) {
    const std::string missing = (dir_ / "no-such-dir" / "c.png").string();
    expectRejected({"--scene", kScene.string(), "--out-color", missing}, missing, 1);
    const std::string mask = (dir_ / "no-such-dir" / "m.pgm").string();
    expectRejected({"--scene", kScene.string(), "--out-mask", mask}, mask, 1);
    // A directory where the file should go.
    expectRejected({"--scene", kScene.string(), "--out-depth", dir_.string()}, dir_.string(), 1);
}

TEST_F(GnomonRenderCli, MissingOrMalformedSceneNamesTheFile) {
    const std::string missing = (dir_ / "missing.glb").string();
    expectRejected({"--scene", missing}, "missing.glb", 1);
    const fs::path broken = dir_ / "broken.gltf";
    std::ofstream(broken) << "{ this is not json";
    expectRejected({"--scene", broken.string()}, "broken.gltf", 1);
}

TEST_F(GnomonRenderCli, HelpExitsZeroAndListsTheFlags) {
    const ProcessResult r = run({"--help"});
    EXPECT_EQ(r.exitStatus, 0);
    for (const char* flag : {"--scene", "--light", "--shadows", "--out-mask", "--json"}) {
        EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
    }
}

}  // namespace
}  // namespace gnomon::demo::test
