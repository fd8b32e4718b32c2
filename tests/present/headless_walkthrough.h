#pragma once
// A courtyard walkthrough traced headless through OSMesa, for tests that drive it frame by
// frame (the light editor's last good values, scene loading). Skips when no OSMesa context can
// be made.

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "gnomon/engine/presenter.h"
#include "gnomon/engine/scene_loader.h"
#include "walkthrough.h"

namespace gnomon::walkthrough {

class HeadlessWalkthrough : public ::testing::Test {
protected:
    static constexpr std::uint32_t kWidth = 96, kHeight = 54;

    void SetUp() override {
        engine::LoadResult loaded = engine::loadScene(GNOMON_COURTYARD_ASSET);
        ASSERT_TRUE(loaded.ok) << loaded.error;
        scene_ = std::move(loaded.scene);
        engine::PresenterOptions options;
        options.width = kWidth;
        options.height = kHeight;
        engine::PresenterResult made = engine::createHeadlessPresenter(options);
        if (!made.presenter) GTEST_SKIP() << "no OSMesa context: " << made.message;
        presenter_ = std::move(made.presenter);
    }

    // The walkthrough of the courtyard from 3 s into its path with these settings.
    void start(const Settings& settings) {
        WalkthroughConfig config;
        config.settings = settings;
        config.startSeconds = 3.0;
        config.sceneName = "courtyard.glb";
        walk_ = std::make_unique<Walkthrough>(scene_, config);
    }

    // One frame; the traced image (what the presenter was given).
    std::vector<std::uint8_t> frame() {
        const gnomon::RenderResult result = walk_->frame(*presenter_);
        EXPECT_TRUE(result.ok()) << result.message;
        const std::uint8_t* image = walk_->session().image();
        return {image, image + std::size_t(kWidth) * kHeight * 4};
    }

    engine::Scene scene_;
    std::unique_ptr<engine::Presenter> presenter_;
    std::unique_ptr<Walkthrough> walk_;
};

}  // namespace gnomon::walkthrough
