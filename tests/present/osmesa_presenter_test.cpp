// The headless presenter: what it is given is what it shows, byte for byte; the UI changes
// only the pixels it covers. Runs without any display (OSMesa, llvmpipe).

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include <imgui.h>

#include "gnomon/engine/presenter.h"

namespace gnomon::engine {
namespace {

// A pattern with every channel varying and no two neighbouring rows or columns alike, so a
// flip, shift or channel swap changes it. Opaque, as the module's colour output is.
std::vector<std::uint8_t> pattern(std::uint32_t width, std::uint32_t height, std::uint32_t seed) {
    std::vector<std::uint8_t> rgba(std::size_t{width} * height * 4);
    for (std::uint32_t y = 0; y < height; ++y) {
        for (std::uint32_t x = 0; x < width; ++x) {
            std::uint32_t h = (x * 73856093u) ^ (y * 19349663u) ^ (seed * 83492791u);
            h ^= h >> 13;
            h *= 0x5bd1e995u;
            h ^= h >> 15;
            std::uint8_t* p = &rgba[(std::size_t{y} * width + x) * 4];
            p[0] = std::uint8_t(h);
            p[1] = std::uint8_t(h >> 8);
            p[2] = std::uint8_t(h >> 16);
            p[3] = 255;
        }
    }
    return rgba;
}

std::unique_ptr<Presenter> headless(std::uint32_t width, std::uint32_t height, bool ui) {
    PresenterOptions options;
    options.width = width;
    options.height = height;
    options.ui = ui;
    PresenterResult made = createHeadlessPresenter(options);
    EXPECT_EQ(made.status, PresenterStatus::kOk) << made.message;
    return std::move(made.presenter);
}

std::vector<std::uint8_t> show(Presenter& presenter, const std::vector<std::uint8_t>& image,
                               std::uint32_t width, std::uint32_t height,
                               const std::function<void()>& ui = {}) {
    presenter.beginFrame();
    EXPECT_TRUE(presenter.uploadImage(image.data(), width, height));
    if (ui) presenter.drawUi(ui);
    presenter.endFrame();
    std::vector<std::uint8_t> pixels;
    FramebufferSize size;
    presenter.readPixels(pixels, size);
    presenter.present();
    EXPECT_EQ(size.width, presenter.framebufferSize().width);
    EXPECT_EQ(size.height, presenter.framebufferSize().height);
    return pixels;
}

TEST(OsmesaPresenter, ShowsExactlyTheUploadedPixels) {
    // An odd width, so rows are not a multiple of 8 or 16 bytes.
    const std::uint32_t w = 67, h = 41;
    std::unique_ptr<Presenter> presenter = headless(w, h, false);
    ASSERT_TRUE(presenter);
    EXPECT_EQ(presenter->framebufferSize().width, w);
    EXPECT_EQ(presenter->framebufferSize().height, h);
    EXPECT_FALSE(presenter->shouldClose());
    // Three frames: both pixel buffers are used, then the first again.
    for (std::uint32_t frame = 0; frame < 3; ++frame) {
        const std::vector<std::uint8_t> image = pattern(w, h, frame);
        const std::vector<std::uint8_t> shown = show(*presenter, image, w, h);
        ASSERT_EQ(shown.size(), image.size());
        std::size_t differing = 0;
        for (std::size_t i = 0; i < image.size(); ++i)
            differing += shown[i] != image[i];
        EXPECT_EQ(differing, 0u) << "frame " << frame;
    }
}

TEST(OsmesaPresenter, UiChangesOnlyThePixelsOfItsWindow) {
    const std::uint32_t w = 160, h = 120;
    std::unique_ptr<Presenter> presenter = headless(w, h, true);
    ASSERT_TRUE(presenter);
    const std::vector<std::uint8_t> image = pattern(w, h, 7);
    // Dear ImGui's coordinates run from the top-left corner, so this also pins the read-back
    // orientation: the changed pixels must be near the top, not the bottom.
    const int x0 = 10, y0 = 6, ww = 90, wh = 50;
    const auto ui = [&] {
        ImGui::SetNextWindowPos(ImVec2(float(x0), float(y0)));
        ImGui::SetNextWindowSize(ImVec2(float(ww), float(wh)));
        ImGui::Begin("test panel", nullptr, ImGuiWindowFlags_NoSavedSettings);
        ImGui::TextUnformatted("hello");
        ImGui::End();
    };
    for (int frame = 0; frame < 2; ++frame) {
        const std::vector<std::uint8_t> shown = show(*presenter, image, w, h, ui);
        std::size_t inside = 0, outside = 0;
        for (std::uint32_t y = 0; y < h; ++y) {
            for (std::uint32_t x = 0; x < w; ++x) {
                const std::size_t i = (std::size_t{y} * w + x) * 4;
                const bool differs = shown[i] != image[i] || shown[i + 1] != image[i + 1] ||
                                     shown[i + 2] != image[i + 2] || shown[i + 3] != image[i + 3];
                const bool inWindow =
                    int(x) >= x0 && int(x) < x0 + ww && int(y) >= y0 && int(y) < y0 + wh;
                (inWindow ? inside : outside) += differs;
            }
        }
        EXPECT_EQ(outside, 0u) << "frame " << frame;
        // The window's background covers it (alpha ~0.94), so nearly every pixel changes.
        EXPECT_GT(inside, std::size_t(ww * wh * 9 / 10)) << "frame " << frame;
    }
    // Without a drawUi() call the frame has no UI.
    const std::vector<std::uint8_t> plain = show(*presenter, image, w, h);
    EXPECT_EQ(plain, image);
}

TEST(OsmesaPresenter, StretchesASmallerImageKeepingItsCorners) {
    // A 2 x 2 image over 64 x 48: each framebuffer corner samples only its own texel (linear
    // filtering clamped at the edge), so it shows that texel exactly, the right way up.
    std::unique_ptr<Presenter> presenter = headless(64, 48, false);
    ASSERT_TRUE(presenter);
    const std::vector<std::uint8_t> image = {10, 20, 30, 255, 40,  50,  60,  255,   // top row
                                             70, 80, 90, 255, 100, 110, 120, 255};  // bottom
    const std::vector<std::uint8_t> shown = show(*presenter, image, 2, 2);
    const auto at = [&](int x, int y, int c) { return shown[(std::size_t(y) * 64 + x) * 4 + c]; };
    EXPECT_EQ(at(0, 0, 0), 10);
    EXPECT_EQ(at(63, 0, 1), 50);
    EXPECT_EQ(at(0, 47, 2), 90);
    EXPECT_EQ(at(63, 47, 0), 100);
}

TEST(OsmesaPresenter, AnEmptyImageDrawsBlack) {
    std::unique_ptr<Presenter> presenter = headless(8, 8, false);
    ASSERT_TRUE(presenter);
    presenter->beginFrame();
    EXPECT_FALSE(presenter->uploadImage(nullptr, 0, 0));
    presenter->endFrame();
    std::vector<std::uint8_t> pixels;
    FramebufferSize size;
    presenter->readPixels(pixels, size);
    ASSERT_EQ(pixels.size(), 8u * 8u * 4u);
    for (std::size_t i = 0; i < pixels.size(); ++i)
        EXPECT_EQ(pixels[i], i % 4 == 3 ? 255 : 0);
}

TEST(OsmesaPresenter, OneAtATime) {
    std::unique_ptr<Presenter> first = headless(8, 8, false);
    ASSERT_TRUE(first);
    PresenterOptions options;
    options.width = options.height = 8;
    const PresenterResult second = createHeadlessPresenter(options);
    EXPECT_EQ(second.status, PresenterStatus::kBusy);
    EXPECT_FALSE(second.presenter);
    EXPECT_FALSE(second.message.empty());
    first.reset();
    const PresenterResult third = createHeadlessPresenter(options);
    EXPECT_EQ(third.status, PresenterStatus::kOk) << third.message;
}

TEST(OsmesaPresenter, RejectsAnImpossibleSizeWithOneLine) {
    PresenterOptions options;
    options.width = 0;
    options.height = 10;
    const PresenterResult made = createHeadlessPresenter(options);
    EXPECT_EQ(made.status, PresenterStatus::kContextFailed);
    EXPECT_FALSE(made.presenter);
    EXPECT_NE(made.message.find("0 x 10"), std::string::npos) << made.message;
    EXPECT_EQ(made.message.find('\n'), std::string::npos);
}

TEST(WindowPresenter, WithoutADisplaySaysSo) {
    // Runs with DISPLAY and WAYLAND_DISPLAY removed from this process's environment.
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    const std::string savedDisplay = display ? display : "", savedWayland = wayland ? wayland : "";
    unsetenv("DISPLAY");
    unsetenv("WAYLAND_DISPLAY");
    EXPECT_FALSE(displayAvailable());
    const PresenterResult made = createWindowPresenter(PresenterOptions{});
    if (display) setenv("DISPLAY", savedDisplay.c_str(), 1);
    if (wayland) setenv("WAYLAND_DISPLAY", savedWayland.c_str(), 1);
    EXPECT_EQ(made.status, PresenterStatus::kNoDisplay);
    EXPECT_FALSE(made.presenter);
    EXPECT_FALSE(made.message.empty());
}

}  // namespace
}  // namespace gnomon::engine
