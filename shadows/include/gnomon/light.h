#pragma once

#include <glm/vec3.hpp>

namespace gnomon {

enum class LightType {
    kPoint,  ///< omni light: a cube of six perspective grids
    kSpot,   ///< cone: one perspective grid over the cone's square footprint
};

/// A light in world space. Intensity is unattenuated: diffuse = colour * max(0, N.L).
struct Light {
    LightType type = LightType::kPoint;
    glm::vec3 position{0.0f, 10.0f, 0.0f};
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  ///< spot axis; need not be normalised
    float coneAngleDegrees = 60.0f;          ///< spot full cone angle, in (0, 170]
    glm::vec3 color{1.0f, 1.0f, 1.0f};       ///< linear RGB intensity
};

}  // namespace gnomon
