// The courtyard walkthrough itself (Walkthrough::frame on a headless presenter, as
// `courtyard --headless` runs it) at a fixed time with its props and lights animated, and the
// same frame traced by 1 and by 8 worker threads.

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "camera_path.h"
#include "debug_view.h"
#include "gnomon/engine/animation.h"
#include "gnomon/engine/job_system.h"
#include "gnomon/engine/scene_loader.h"
#include "gnomon/engine/world_triangles.h"
#include "light_rig.h"
#include "prop_animation.h"
#include "reference_samples.h"
#include "walkthrough.h"

namespace gnomon::screenshot {
namespace {

using walkthrough::DebugView;

constexpr std::uint32_t kWidth = 320, kHeight = 200;
// 16 s into the walk: past the fountain, a floating ball on its pedestal in front, sky above
// the walls, the main light's shadows across the yard.
constexpr double kWalkSeconds = 16.0;
constexpr const char* kGolden = "walkthrough_16s";
constexpr std::size_t kMainLight = 3;  // LightRig::courtyard(): torch, torch, lamp, main
constexpr std::uint32_t kStride = 16;

struct WalkFrame {
    Image shown;                       ///< read back before present(), as --headless writes it
    std::vector<std::uint8_t> traced;  ///< what the session handed the presenter
    std::uint32_t threads = 0;         ///< workers the session used
};

class WalkthroughScreenshot : public ::testing::Test {
protected:
    void SetUp() override {
        engine::LoadResult loaded = engine::loadScene(GNOMON_COURTYARD_ASSET);
        ASSERT_TRUE(loaded.ok) << loaded.error;
        loaded_ = std::move(loaded.scene);
    }

    // A fresh copy of the scene each time: a Walkthrough's prop animator takes the node
    // transforms it finds as the rest pose, and a frame leaves them posed.
    WalkFrame walk(DebugView view, int maskLight, int threads) {
        engine::Scene scene = loaded_;
        walkthrough::WalkthroughConfig config;
        config.settings.threads = threads;
        config.settings.view = view;
        config.settings.maskLight = maskLight;
        config.settings.showUi = false;
        config.startSeconds = kWalkSeconds;
        config.sceneName = "courtyard.glb";
        WalkFrame out;
        std::unique_ptr<engine::Presenter> presenter = headlessPresenter(kWidth, kHeight, false);
        if (!presenter) return out;
        walkthrough::Walkthrough walk(scene, config);
        const RenderResult result =
            walk.frame(*presenter, [&](engine::Presenter& p) { out.shown = readBack(p); });
        EXPECT_TRUE(result.ok()) << result.message;
        const std::uint8_t* image = walk.session().image();
        if (image) out.traced.assign(image, image + std::size_t(kWidth) * kHeight * 4);
        out.threads = walk.session().threads();
        return out;
    }

    // The courtyard flattened with its animations and props posed at kWalkSeconds (or at
    // rest), for the reference. It keeps the scene and the flattened arrays: the reference's
    // triangles point into their alpha masks.
    struct Flat {
        engine::Scene scene;
        engine::WorldTriangles triangles;
        reference::Triangles reference;
    };
    std::unique_ptr<Flat> flatten(bool posed) const {
        auto flat = std::make_unique<Flat>();
        flat->scene = loaded_;
        if (posed) {
            // As the walkthrough does: the props' rest pose as loaded; each frame the asset's
            // glTF animations (the session's FrameLoop), then the props (its update hook).
            const walkthrough::PropAnimator props(flat->scene, walkthrough::courtyardMotions());
            EXPECT_GT(props.animatedCount(), 0u);
            engine::applyAnimations(flat->scene, kWalkSeconds);
            props.apply(flat->scene, kWalkSeconds);
        }
        std::vector<glm::mat4> world;
        flat->scene.computeWorldMatrices(world);
        engine::JobSystem jobs(1);
        flat->triangles.flatten(flat->scene, world, jobs);
        flat->reference = reference::toDouble(flat->triangles.view());
        return flat;
    }

    engine::Scene loaded_;
};

// The walk's camera and main light at kWalkSeconds, from the demo's own definitions.
Camera walkCamera() {
    const walkthrough::CameraPath path(walkthrough::courtyardWaypoints(), walkthrough::kWalkSpeed,
                                       walkthrough::kCourtyardFocus,
                                       walkthrough::kCourtyardFocusWeight);
    return path.camera(kWalkSeconds, walkthrough::WalkthroughConfig{}.fovYDegrees, kWidth, kHeight);
}

Light mainLight() {
    walkthrough::LightRig rig = walkthrough::LightRig::courtyard();
    rig.animate(kWalkSeconds);
    return rig.enabledLights().at(kMainLight);
}

bool shows(const Image& image, const Pixel& p, const std::uint8_t rgb[3]) {
    return std::memcmp(image.pixel(p.x, p.y), rgb, 3) == 0;
}

TEST_F(WalkthroughScreenshot, AnimatedFrameAtAFixedTime) {
    const WalkFrame colour = walk(DebugView::kColor, 0, 2);
    const WalkFrame ids = walk(DebugView::kTriangleId, 0, 2);
    const WalkFrame mask = walk(DebugView::kMask, int(kMainLight), 2);
    ASSERT_FALSE(colour.traced.empty());
    expectShowsTraced(colour.shown, colour.traced.data(), kWidth, kHeight);

    // The reference sees the props where they are at kWalkSeconds, from the path's camera.
    const std::unique_ptr<Flat> posed = flatten(true);
    const Light light = mainLight();
    const std::vector<Sample> samples =
        referenceSamples(posed->reference, walkCamera(), std::span<const Light>(&light, 1),
                         samplePixels(kWidth, kHeight, kStride));
    // And the animation shows in this view: with everything at rest some samples see other
    // triangles, so matching the ids below needs the scene posed at this time.
    {
        const Camera camera = walkCamera();
        const std::vector<Sample> rest = referenceSamples(flatten(false)->reference, camera, {},
                                                          samplePixels(kWidth, kHeight, kStride));
        std::size_t moved = 0;
        for (std::size_t i = 0; i < rest.size(); ++i)
            moved += rest[i].eye.triangle != samples[i].eye.triangle;
        EXPECT_GE(moved, 3u) << "no animated prop in view at " << kWalkSeconds << " s";
    }

    std::size_t checked = 0, idWrong = 0, maskWrong = 0, shadowed = 0, background = 0;
    std::map<std::uint32_t, std::size_t> backgroundColours;  // in the colour frame
    for (const Sample& s : samples) {
        if (s.eyeTie) continue;
        ++checked;
        std::uint8_t idColour[3];
        walkthrough::triangleIdColor(s.eye.hit() ? s.eye.triangle : kNoTriangle, idColour);
        if (!shows(ids.shown, s.pixel, idColour) && ++idWrong <= 8) {
            ADD_FAILURE() << "triangle id view, pixel (" << s.pixel.x << ", " << s.pixel.y
                          << "): not the colour of reference triangle " << s.eye.triangle;
        }
        if (!s.eye.hit()) {
            ++background;
            const std::uint8_t* c = colour.shown.pixel(s.pixel.x, s.pixel.y);
            ++backgroundColours[std::uint32_t(c[0]) << 16 | c[1] << 8 | c[2]];
        }
        if (s.eye.hit() && s.shadowTie[0]) continue;
        const std::uint8_t v = s.mask(0);
        shadowed += v == 0;
        std::uint8_t maskColour[3] = {v, v, v};
        if (v == 128) std::memcpy(maskColour, walkthrough::kBackground, 3);
        if (!shows(mask.shown, s.pixel, maskColour) && ++maskWrong <= 8) {
            ADD_FAILURE() << "mask view of the main light, pixel (" << s.pixel.x << ", "
                          << s.pixel.y << "): reference mask " << int(v);
        }
    }
    EXPECT_EQ(idWrong, 0u);
    EXPECT_EQ(maskWrong, 0u);
    EXPECT_GT(checked, samples.size() * 9 / 10);
    EXPECT_GT(shadowed, 10u);
    // The colour frame shows one background colour wherever the reference's ray escapes.
    EXPECT_GT(background, 10u);
    EXPECT_EQ(backgroundColours.size(), 1u) << "several colours where the reference sees sky";

    expectMatchesGolden(kGolden, colour.shown);
}

TEST_F(WalkthroughScreenshot, OneAndEightThreadsGiveTheSameImage) {
    const WalkFrame one = walk(DebugView::kColor, 0, 1);
    const WalkFrame eight = walk(DebugView::kColor, 0, 8);
    EXPECT_EQ(one.threads, 1u);
    EXPECT_EQ(eight.threads, 8u);
    ASSERT_EQ(one.traced.size(), std::size_t(kWidth) * kHeight * 4);
    std::size_t differing = 0;
    for (std::size_t i = 0; i < one.traced.size(); ++i)
        differing += one.traced[i] != eight.traced[i];
    EXPECT_EQ(differing, 0u) << "bytes of the traced image differ between 1 and 8 threads";
    EXPECT_TRUE(one.shown.rgba == eight.shown.rgba) << "the shown images differ";
    expectShowsTraced(eight.shown, eight.traced.data(), kWidth, kHeight);
    // The same frame as AnimatedFrameAtAFixedTime (2 threads), so the same golden.
    expectMatchesGolden(kGolden, eight.shown);
}

}  // namespace
}  // namespace gnomon::screenshot
