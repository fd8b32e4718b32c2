// The built courtyard binary, end to end: headless frames on disk, the panel only where it is
// drawn, the no-display message, one-line errors.

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <stb/stb_image.h>
#include <nlohmann/json.hpp>

#include "demo_panel.h"
#include "gnomon/options.h"
#include "run_modes.h"
#include "run_process.h"

extern char** environ;

namespace gnomon::walkthrough {
namespace {

namespace fs = std::filesystem;
using demo::test::ProcessResult;
using demo::test::runProcess;

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
};

Image readPng(const fs::path& path) {
    Image image;
    int channels = 0;
    stbi_uc* data = stbi_load(path.c_str(), &image.width, &image.height, &channels, 4);
    if (data != nullptr) {
        image.rgba.assign(data, data + std::size_t(image.width) * image.height * 4);
        stbi_image_free(data);
    }
    return image;
}

class CourtyardDemo : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::path(::testing::TempDir()) / (std::string("courtyard_") + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    ProcessResult run(const std::vector<std::string>& args) {
        return runProcess(GNOMON_COURTYARD_EXE, args, dir_);
    }

    fs::path dir_;
};

TEST_F(CourtyardDemo, HeadlessWritesNumberedFramesOfTheRequestedSize) {
    const fs::path out = dir_ / "frames";
    const ProcessResult r = run({"--headless", "--frames", "3", "--width", "160", "--height", "100",
                                 "--threads", "2", "--out", out.string(), "--json"});
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    std::vector<Image> frames;
    for (std::size_t i = 0; i < 3; ++i) {
        const Image image = readPng(framePath(out, i));
        ASSERT_EQ(image.width, 160) << framePath(out, i);
        ASSERT_EQ(image.height, 100);
        std::set<std::uint32_t> colours;
        for (std::size_t p = 0; p < image.rgba.size(); p += 4) {
            colours.insert(std::uint32_t(image.rgba[p]) << 16 | image.rgba[p + 1] << 8 |
                           image.rgba[p + 2]);
        }
        EXPECT_GT(colours.size(), 100u) << "frame " << i << " is nearly uniform";
        frames.push_back(image);
    }
    EXPECT_FALSE(fs::exists(framePath(out, 3)));
    EXPECT_NE(frames[0].rgba, frames[2].rgba);  // the camera walks on

    ASSERT_FALSE(r.outLines().empty());
    const nlohmann::json j = nlohmann::json::parse(r.outLines().back());
    EXPECT_EQ(j["frames"], 3);
    EXPECT_EQ(j["width"], 160);
    EXPECT_EQ(j["height"], 100);
    EXPECT_EQ(j["threads"], 2);
    EXPECT_EQ(j["lights"], 4);
    EXPECT_EQ(j["mode"], "headless");
    EXPECT_EQ(j["frames_written"], 3);
    EXPECT_EQ(j["animated_props"], 7);
    // One grid resolution per light, as gnomon-render reports them (it wrote [] before): far
    // below the reference budget, each is 0 without a grid, else its type's default option
    // (the sun: the last light), or for the torches' cubes and the lamp's spot within half to
    // twice it (Options::adaptLightResolution).
    ASSERT_TRUE(j["light_resolutions"].is_array());
    ASSERT_EQ(j["light_resolutions"].size(), 4u);
    const gnomon::Options defaults;
    const std::uint32_t asked[4] = {defaults.cubeFaceResolution, defaults.cubeFaceResolution,
                                    defaults.spotResolution, defaults.directionalResolution};
    std::size_t gridded = 0;
    for (std::size_t i = 0; i < 4; ++i) {
        const std::uint32_t res = j["light_resolutions"][i].get<std::uint32_t>();
        const bool adapts = i < 3;
        EXPECT_TRUE(res == 0 || res == asked[i] ||
                    (adapts && res >= asked[i] / 2 && res <= 2 * asked[i]))
            << j["light_resolutions"];
        gridded += res > 0;
    }
    EXPECT_GT(gridded, 0u) << "the walkthrough's shadowed lights have grids";
    for (const char* key : {"build_ms", "eye_ms", "shadow_ms", "shade_ms", "frame_ms", "upload_ms",
                            "ui_ms", "flatten_ms", "update_ms", "fps"}) {
        EXPECT_TRUE(j.contains(key)) << key;
    }
    // The human-readable medians come first.
    EXPECT_NE(r.out.find("median ms"), std::string::npos) << r.out;
}

TEST_F(CourtyardDemo, ThePanelChangesOnlyItsOwnPart) {
    // Same frames with and without the UI: tracing is deterministic, so every pixel right of
    // and below the panel is identical, and the panel's area is not.
    const std::uint32_t w = 480, h = 160;
    const auto render = [&](const char* ui, const fs::path& out) {
        return run({"--headless", "--frames", "2", "--width", std::to_string(w), "--height",
                    std::to_string(h), "--threads", "2", "--ui", ui, "--out", out.string()});
    };
    const ProcessResult on = render("on", dir_ / "on");
    ASSERT_EQ(on.exitStatus, 0) << on.err;
    const ProcessResult off = render("off", dir_ / "off");
    ASSERT_EQ(off.exitStatus, 0) << off.err;
    for (std::size_t frame = 0; frame < 2; ++frame) {
        const Image a = readPng(framePath(dir_ / "on", frame));
        const Image b = readPng(framePath(dir_ / "off", frame));
        ASSERT_EQ(a.rgba.size(), b.rgba.size());
        ASSERT_EQ(a.width, int(w));
        const int x0 = int(kPanelMargin), x1 = int(kPanelMargin + kPanelWidth);
        const int y0 = int(kPanelMargin), y1 = int(h - kPanelMargin);
        std::size_t inside = 0, outside = 0;
        for (int y = 0; y < int(h); ++y) {
            for (int x = 0; x < int(w); ++x) {
                const std::size_t i = (std::size_t(y) * w + x) * 4;
                const bool differs = a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] ||
                                     a.rgba[i + 2] != b.rgba[i + 2];
                const bool inPanel = x >= x0 && x < x1 && y >= y0 && y < y1;
                (inPanel ? inside : outside) += differs;
            }
        }
        EXPECT_EQ(outside, 0u) << "frame " << frame;
        EXPECT_GT(inside, std::size_t((x1 - x0) * (y1 - y0) / 2)) << "frame " << frame;
    }
}

TEST_F(CourtyardDemo, WithoutADisplayItSaysHowToRunHeadless) {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    const std::string savedDisplay = display ? display : "", savedWayland = wayland ? wayland : "";
    unsetenv("DISPLAY");
    unsetenv("WAYLAND_DISPLAY");
    const ProcessResult r = run({});
    if (display) setenv("DISPLAY", savedDisplay.c_str(), 1);
    if (wayland) setenv("WAYLAND_DISPLAY", savedWayland.c_str(), 1);
    EXPECT_EQ(r.exitStatus, 2);
    ASSERT_EQ(r.errLines().size(), 1u) << r.err;
    EXPECT_EQ(r.errLines()[0],
              "courtyard: no display found; run with --headless (e.g. courtyard --headless "
              "--frames 120 --out frames/)");
    EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(CourtyardDemo, BadInputIsOneLineNamingTheFlag) {
    const ProcessResult ui = run({"--headless", "--ui", "maybe"});
    EXPECT_EQ(ui.exitStatus, 1);
    ASSERT_EQ(ui.errLines().size(), 1u) << ui.err;
    EXPECT_NE(ui.errLines()[0].find("--ui maybe"), std::string::npos) << ui.err;

    const ProcessResult step = run({"--headless", "--time-step", "0"});
    EXPECT_EQ(step.exitStatus, 1);
    ASSERT_EQ(step.errLines().size(), 1u) << step.err;
    EXPECT_NE(step.errLines()[0].find("--time-step 0"), std::string::npos) << step.err;

    const ProcessResult scene = run({"--headless", "--scene", (dir_ / "missing.glb").string()});
    EXPECT_EQ(scene.exitStatus, 1);
    ASSERT_EQ(scene.errLines().size(), 1u) << scene.err;
    EXPECT_NE(scene.errLines()[0].find("missing.glb"), std::string::npos) << scene.err;

    // A file where the output directory should be.
    const fs::path blocker = dir_ / "blocker";
    { std::ofstream(blocker) << "x"; }
    const ProcessResult out =
        run({"--headless", "--frames", "1", "--out", (blocker / "frames").string()});
    EXPECT_EQ(out.exitStatus, 1);
    ASSERT_EQ(out.errLines().size(), 1u) << out.err;
    EXPECT_NE(out.errLines()[0].find("--out"), std::string::npos) << out.err;
}

// A private X server (Xvfb) for the window presenter, when Xvfb is installed: it picks a free
// display number and reports it through -displayfd once it accepts connections.
class Xvfb {
public:
    static fs::path find() {
        const char* path = std::getenv("PATH");
        std::string dirs = path ? path : "/usr/bin";
        std::size_t start = 0;
        while (start <= dirs.size()) {
            const std::size_t end = std::min(dirs.find(':', start), dirs.size());
            const fs::path candidate = fs::path(dirs.substr(start, end - start)) / "Xvfb";
            if (!candidate.empty() && access(candidate.c_str(), X_OK) == 0) return candidate;
            start = end + 1;
        }
        return {};
    }

    // Returns the DISPLAY value, or "" if the server did not start.
    std::string start(const fs::path& program, const fs::path& log) {
        int fds[2];
        if (pipe(fds) != 0) return {};
        const std::string fd = std::to_string(fds[1]);
        std::vector<std::string> storage = {program.string(), "-displayfd", fd,   "-screen", "0",
                                            "640x480x24",     "-nolisten",  "tcp"};
        std::vector<char*> argv;
        for (std::string& a : storage)
            argv.push_back(a.data());
        argv.push_back(nullptr);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addclose(&actions, fds[0]);
        posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                         0644);
        const int error =
            posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        close(fds[1]);
        if (error != 0) {
            pid_ = -1;
            close(fds[0]);
            return {};
        }
        std::string number;
        char c = 0;
        while (read(fds[0], &c, 1) == 1 && c != '\n')
            number += c;
        close(fds[0]);
        return number.empty() ? std::string() : ":" + number;
    }

    ~Xvfb() {
        if (pid_ > 0) {
            kill(pid_, SIGTERM);
            int status = 0;
            waitpid(pid_, &status, 0);
        }
    }

private:
    pid_t pid_ = -1;
};

TEST_F(CourtyardDemo, WindowUnderAVirtualXServer) {
    const fs::path program = Xvfb::find();
    if (program.empty()) GTEST_SKIP() << "Xvfb is not installed (Debian package xvfb)";
    Xvfb server;
    const std::string display = server.start(program, dir_ / "xvfb.log");
    ASSERT_FALSE(display.empty()) << "Xvfb did not start; see " << dir_ / "xvfb.log";
    const char* saved = std::getenv("DISPLAY");
    const std::string savedDisplay = saved ? saved : "";
    setenv("DISPLAY", display.c_str(), 1);
    // The window saves what it composed before each swap when given --out. Once with the
    // panel, once without.
    const std::vector<std::string> common = {"--frames", "2",   "--width",   "320",
                                             "--height", "200", "--threads", "2"};
    const auto withArgs = [&](std::vector<std::string> extra) {
        extra.insert(extra.begin(), common.begin(), common.end());
        return extra;
    };
    const ProcessResult panel = run(withArgs({"--out", (dir_ / "window").string()}));
    const ProcessResult plain =
        run(withArgs({"--ui", "off", "--out", (dir_ / "window_plain").string()}));
    if (saved) {
        setenv("DISPLAY", savedDisplay.c_str(), 1);
    } else {
        unsetenv("DISPLAY");
    }
    ASSERT_EQ(panel.exitStatus, 0) << panel.err;
    ASSERT_EQ(plain.exitStatus, 0) << plain.err;
    EXPECT_NE(panel.out.find("courtyard (window)"), std::string::npos) << panel.out;
    for (std::size_t i = 0; i < 2; ++i) {
        const Image image = readPng(framePath(dir_ / "window", i));
        ASSERT_EQ(image.width, 320);
        ASSERT_EQ(image.height, 200);
        std::set<std::uint32_t> colours;
        for (std::size_t p = 0; p < image.rgba.size(); p += 4) {
            colours.insert(std::uint32_t(image.rgba[p]) << 16 | image.rgba[p + 1] << 8 |
                           image.rgba[p + 2]);
        }
        EXPECT_GT(colours.size(), 100u) << "frame " << i;
    }
    // Frame 0 is at the walk's start in both modes: the window shows exactly what headless
    // does, so neither adds a colour conversion (sRGB is encoded once, by the module).
    const ProcessResult headless =
        run(withArgs({"--headless", "--ui", "off", "--out", (dir_ / "headless").string()}));
    ASSERT_EQ(headless.exitStatus, 0) << headless.err;
    const Image window = readPng(framePath(dir_ / "window_plain", 0));
    const Image offscreen = readPng(framePath(dir_ / "headless", 0));
    ASSERT_EQ(window.rgba.size(), offscreen.rgba.size());
    EXPECT_TRUE(window.rgba == offscreen.rgba);
}

TEST(FramePath, FourDigitsThenAsManyAsNeeded) {
    EXPECT_EQ(framePath("d", 0), fs::path("d") / "frame_0000.png");
    EXPECT_EQ(framePath("d", 42), fs::path("d") / "frame_0042.png");
    EXPECT_EQ(framePath("d", 12345), fs::path("d") / "frame_12345.png");
}

}  // namespace
}  // namespace gnomon::walkthrough
