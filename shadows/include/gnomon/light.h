#pragma once

#include <glm/vec3.hpp>

namespace gnomon {

enum class LightType {
    kPoint,        ///< omni light: a cube of six perspective grids
    kSpot,         ///< cone: one perspective grid over the cone's square footprint
    kDirectional,  ///< sun: parallel rays along `direction`; one orthographic grid fitted to
                   ///< what the eye sees each frame
};

/// A light in world space. Intensity is unattenuated: diffuse = colour * max(0, N.L).
struct Light {
    LightType type = LightType::kPoint;
    glm::vec3 position{0.0f, 10.0f, 0.0f};   ///< point and spot lights
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  ///< spot axis, or the direction a directional
                                             ///< light travels; need not be normalised
    float coneAngleDegrees = 60.0f;          ///< spot full cone angle, in (0, 170]
    glm::vec3 color{1.0f, 1.0f, 1.0f};       ///< linear RGB intensity
    /// Point and spot lights: beyond this distance the light contributes nothing (an engine's
    /// light radius), which lets a frame skip lights that reach no visible surface. 0: no limit.
    float range = 0.0f;
};

}  // namespace gnomon
