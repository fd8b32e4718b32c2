// The walkthrough's lights over time.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "light_rig.h"

namespace gnomon::walkthrough {
namespace {

const RigLight& ofKind(const LightRig& rig, RigLightKind kind) {
    for (const RigLight& light : rig.lights())
        if (light.kind == kind) return light;
    throw std::runtime_error("no such light");
}

TEST(LightRig, TwoTorchesALampAndTheMainLight) {
    const LightRig rig = LightRig::courtyard();
    int torches = 0, lamps = 0, suns = 0;
    for (const RigLight& light : rig.lights()) {
        torches += light.kind == RigLightKind::kTorch;
        lamps += light.kind == RigLightKind::kLamp;
        suns += light.kind == RigLightKind::kSun;
        // Every light is inside the courtyard's walls (|x|, |z| < 19) or above them.
        EXPECT_TRUE(std::abs(light.base.position.x) < 19.0f &&
                    std::abs(light.base.position.z) < 19.0f)
            << light.name;
    }
    EXPECT_EQ(torches, 2);
    EXPECT_EQ(lamps, 1);
    EXPECT_EQ(suns, 1);
    EXPECT_EQ(ofKind(rig, RigLightKind::kLamp).base.type, gnomon::LightType::kSpot);
}

TEST(LightRig, MainLightCirclesHighAbove) {
    LightRig rig = LightRig::courtyard();
    rig.animate(0.0);
    const glm::vec3 start = ofKind(rig, RigLightKind::kSun).current.position;
    EXPECT_NEAR(start.x, LightRig::kSunRadius, 1e-4f);
    EXPECT_NEAR(start.z, 0.0f, 1e-4f);
    rig.animate(LightRig::kSunPeriod / 4);
    const glm::vec3 quarter = ofKind(rig, RigLightKind::kSun).current.position;
    EXPECT_NEAR(quarter.x, 0.0f, 1e-3f);
    EXPECT_NEAR(quarter.z, LightRig::kSunRadius, 1e-3f);
    EXPECT_FLOAT_EQ(quarter.y, LightRig::kSunHeight);
}

TEST(LightRig, TorchesFlickerWithinBoundsAndMoveOnlyCentimetres) {
    LightRig rig = LightRig::courtyard();
    float lo = 10.0f, hi = 0.0f;
    for (double t = 0.0; t < 20.0; t += 0.01) {
        rig.animate(t);
        const RigLight& torch = ofKind(rig, RigLightKind::kTorch);
        const float f = torch.current.color.r / torch.base.color.r;
        lo = std::min(lo, f);
        hi = std::max(hi, f);
        EXPECT_LT(glm::length(torch.current.position - torch.base.position), 0.06f);
    }
    EXPECT_GE(lo, 0.75f);
    EXPECT_LE(hi, 1.05f);
    EXPECT_LT(lo, 0.85f);  // it does flicker
    EXPECT_GT(hi, 0.95f);
}

TEST(LightRig, LampSwingsAFewDegrees) {
    LightRig rig = LightRig::courtyard();
    float widest = 0.0f;
    for (double t = 0.0; t < 9.0; t += 0.05) {
        rig.animate(t);
        const RigLight& lamp = ofKind(rig, RigLightKind::kLamp);
        const float cosine =
            glm::dot(glm::normalize(lamp.current.direction), glm::normalize(lamp.base.direction));
        widest = std::max(widest, std::acos(std::min(cosine, 1.0f)));
    }
    EXPECT_GT(widest, glm::radians(3.0f));
    EXPECT_LE(widest, glm::radians(8.01f));
}

TEST(LightRig, OnlyEnabledLightsAreTraced) {
    LightRig rig = LightRig::courtyard();
    rig.animate(2.0);
    EXPECT_EQ(rig.enabledLights().size(), rig.lights().size());
    rig.lights()[1].enabled = false;
    const std::vector<gnomon::Light>& lights = rig.enabledLights();
    ASSERT_EQ(lights.size(), rig.lights().size() - 1);
    EXPECT_EQ(lights[1].position, rig.lights()[2].current.position);
}

}  // namespace
}  // namespace gnomon::walkthrough
