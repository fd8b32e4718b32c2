// The walkthrough keeps running when a light is misconfigured (issue 9): the module rejects
// the frame naming lights[i]; the walkthrough traces that light's last accepted value instead
// (the same image as before the edit), keeps the module's message for the panel, and takes the
// light again once it is mended. Headless, through OSMesa, panel drawn.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "headless_walkthrough.h"

namespace gnomon::walkthrough {
namespace {

constexpr std::size_t kTorch = 0, kLamp = 2;

class WalkthroughLights : public HeadlessWalkthrough {
protected:
    void SetUp() override {
        HeadlessWalkthrough::SetUp();
        if (IsSkipped() || HasFatalFailure()) return;
        Settings settings;
        settings.threads = 1;
        settings.paused = true;  // every frame at the same time: the same image
        start(settings);
    }
};

TEST_F(WalkthroughLights, ARejectedLightKeepsItsLastGoodValue) {
    frame();  // the first frame's tone-mapping range is the analytic one; compare later frames
    const std::vector<std::uint8_t> good = frame();
    const gnomon::Light lampBefore = walk_->frameLights()[kLamp];
    const gnomon::Light lampBase = walk_->lights().lights()[kLamp].base;
    const gnomon::Light torchBase = walk_->lights().lights()[kTorch].base;
    for (const std::string& e : walk_->lightErrors())
        EXPECT_TRUE(e.empty()) << e;

    walk_->lights().lights()[kLamp].base.direction = glm::vec3(0.0f);
    const std::vector<std::uint8_t> rejected = frame();
    ASSERT_EQ(walk_->lightErrors().size(), walk_->lights().lights().size());
    EXPECT_NE(walk_->lightErrors()[kLamp].find("lights[2].direction"), std::string::npos)
        << walk_->lightErrors()[kLamp];
    EXPECT_TRUE(walk_->lightErrors()[kTorch].empty());
    ASSERT_EQ(walk_->frameLights().size(), 4u);
    EXPECT_EQ(walk_->frameLights()[kLamp].direction, lampBefore.direction);
    EXPECT_EQ(rejected, good);

    // Two at once: a NaN torch position as well.
    walk_->lights().lights()[kTorch].base.position.x = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(frame(), good);
    EXPECT_NE(walk_->lightErrors()[kTorch].find("lights[0].position"), std::string::npos)
        << walk_->lightErrors()[kTorch];
    EXPECT_FALSE(walk_->lightErrors()[kLamp].empty());

    // Mended: the lights are taken again and the messages go.
    walk_->lights().lights()[kLamp].base = lampBase;
    walk_->lights().lights()[kTorch].base = torchBase;
    EXPECT_EQ(frame(), good);
    for (const std::string& e : walk_->lightErrors())
        EXPECT_TRUE(e.empty()) << e;
}

TEST_F(WalkthroughLights, ALightNeverAcceptedIsLeftOut) {
    walk_->lights().lights()[kTorch].base.radius = -1.0f;  // before any frame
    frame();
    EXPECT_NE(walk_->lightErrors()[kTorch].find("lights[0]"), std::string::npos)
        << walk_->lightErrors()[kTorch];
    ASSERT_EQ(walk_->frameLights().size(), 3u);
    EXPECT_EQ(walk_->frameRigIndex(), (std::vector<std::size_t>{1, 2, 3}));

    // The same as the three others alone.
    const std::vector<std::uint8_t> without = frame();
    walk_->lights().lights()[kTorch].enabled = false;
    walk_->lights().lights()[kTorch].base.radius = LightRig::kTorchRadius;
    EXPECT_EQ(frame(), without);
    EXPECT_TRUE(walk_->lightErrors()[kTorch].empty());
}

TEST(RejectedLight, ReadsTheIndexOfTheModulesMessage) {
    EXPECT_EQ(rejectedLight("lights[0].position is not finite"), 0u);
    EXPECT_EQ(rejectedLight("lights[12].direction must be finite and non-zero"), 12u);
    EXPECT_FALSE(rejectedLight("camera is degenerate"));
    EXPECT_FALSE(rejectedLight("lights[].x"));
    EXPECT_FALSE(rejectedLight("lights[3"));
    EXPECT_FALSE(rejectedLight("triangles.lights[1]"));
}

}  // namespace
}  // namespace gnomon::walkthrough
