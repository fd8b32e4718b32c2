#include "light_rig.h"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

namespace gnomon::walkthrough {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// A torch's brightness factor at t: a few incommensurate sines, in [0.75, 1.05].
float flicker(double t, float phase) {
    const double f = 0.9 + 0.08 * std::sin(13.1 * t + phase) +
                     0.05 * std::sin(31.7 * t + 2.3 * phase) +
                     0.02 * std::sin(57.3 * t + 0.7 * phase);
    return static_cast<float>(f);
}

RigLight torch(const char* name, const glm::vec3& position, float phase) {
    RigLight light;
    light.name = name;
    light.kind = RigLightKind::kTorch;
    light.base.type = gnomon::LightType::kPoint;
    light.base.position = position;
    light.base.color = glm::vec3(0.60f, 0.34f, 0.12f);
    light.base.shape = gnomon::AreaShape::kSphere;
    light.base.radius = LightRig::kTorchRadius;
    light.phase = phase;
    light.current = light.base;
    return light;
}

}  // namespace

const char* kindName(RigLightKind kind) {
    switch (kind) {
        case RigLightKind::kTorch:
            return "torch";
        case RigLightKind::kLamp:
            return "lamp";
        case RigLightKind::kSun:
            return "sun";
    }
    return "?";
}

LightRig LightRig::courtyard() {
    LightRig rig;
    // 0.6 m off the inner face of the south wall (z = 19), beside the gate; and under the
    // arcade roof against the north wall (z = -19), so the columns throw shadows outwards.
    rig.lights_.push_back(torch("torch by the gate", {3.2f, 3.2f, 18.4f}, 0.0f));
    rig.lights_.push_back(torch("torch in the arcade", {-7.5f, 3.2f, -18.3f}, 1.7f));

    RigLight lamp;
    lamp.name = "lamp over the fountain";
    lamp.kind = RigLightKind::kLamp;
    lamp.base.type = gnomon::LightType::kSpot;
    lamp.base.position = glm::vec3(8.0f, 5.6f, 8.0f);
    lamp.base.direction = glm::normalize(glm::vec3(1.5f, 0.0f, 1.5f) - lamp.base.position);
    lamp.base.coneAngleDegrees = 60.0f;
    lamp.base.color = glm::vec3(0.40f, 0.46f, 0.58f);
    lamp.current = lamp.base;
    rig.lights_.push_back(lamp);

    RigLight sun;
    sun.name = "sun";
    sun.kind = RigLightKind::kSun;
    // Directional: parallel rays from the sun's place on its circle towards the courtyard's
    // centre; `position` keeps that place for the panel (a directional light ignores it).
    sun.base.type = gnomon::LightType::kDirectional;
    sun.base.position = glm::vec3(kSunRadius, kSunHeight, 0.0f);
    sun.base.color = glm::vec3(1.0f, 0.93f, 0.80f);
    sun.current = sun.base;
    rig.lights_.push_back(sun);
    rig.animate(0.0);
    return rig;
}

void LightRig::animate(double seconds) {
    for (RigLight& light : lights_) {
        light.current = light.base;
        switch (light.kind) {
            case RigLightKind::kTorch: {
                light.current.color = light.base.color * flicker(seconds, light.phase);
                // A few centimetres of flame movement: the shadows' edges shiver with it.
                const double t = seconds + light.phase;
                light.current.position +=
                    kFlameMovement * flameScale_ *
                    glm::vec3(std::sin(7.3 * t), std::sin(9.1 * t), std::cos(8.2 * t));
                break;
            }
            case RigLightKind::kLamp: {
                // Swinging +-8 degrees about the vertical through the lamp, once every 9 s.
                const float swing =
                    glm::radians(8.0f) * static_cast<float>(std::sin(kTwoPi * seconds / 9.0));
                const glm::quat turn = glm::angleAxis(swing, glm::vec3(0.0f, 1.0f, 0.0f));
                light.current.direction = turn * light.base.direction;
                break;
            }
            case RigLightKind::kSun: {
                const double angle = kTwoPi * seconds / kSunPeriod;
                light.current.position =
                    glm::vec3(kSunRadius * static_cast<float>(std::cos(angle)), kSunHeight,
                              kSunRadius * static_cast<float>(std::sin(angle)));
                light.current.direction = -light.current.position;
                break;
            }
        }
    }
}

const std::vector<gnomon::Light>& LightRig::enabledLights() {
    enabled_.clear();
    enabledIndex_.clear();
    for (std::size_t i = 0; i < lights_.size(); ++i) {
        if (!lights_[i].enabled) continue;
        enabled_.push_back(lights_[i].current);
        enabledIndex_.push_back(i);
    }
    return enabled_;
}

}  // namespace gnomon::walkthrough
