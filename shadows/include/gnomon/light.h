#pragma once

#include <cstdint>

#include <glm/vec3.hpp>

namespace gnomon {

enum class LightType {
    kPoint,        ///< omni light: a cube of six perspective grids
    kSpot,         ///< cone: one perspective grid over the cone's square footprint
    kDirectional,  ///< sun: parallel rays along `direction`; one orthographic grid fitted to
                   ///< what the eye sees each frame
};

/// The emitting shape of a point light for soft shadows (ShadowMode::kSoft, paper 5.3). Area
/// lights emit from both faces; with hard shadows, and at zero size, they are the point at
/// `position`.
enum class AreaShape : std::uint8_t {
    kNone,    ///< a point: exact hard shadows in every mode
    kRect,    ///< parallelogram, corners at position +- edgeU / 2 +- edgeV / 2
    kDisk,    ///< disk centred at position, perpendicular to areaNormal, of `radius`
    kSphere,  ///< sphere centred at position, of `radius` (seen as its visible cap)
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
    /// Point lights only: the area that casts soft shadows (AreaShape); kNone on other types.
    AreaShape shape = AreaShape::kNone;
    glm::vec3 edgeU{0.0f};                    ///< kRect: full edge vector U, world units
    glm::vec3 edgeV{0.0f};                    ///< kRect: full edge vector V, world units
    glm::vec3 areaNormal{0.0f, -1.0f, 0.0f};  ///< kDisk: normal (either side; need not be unit)
    float radius = 0.0f;                      ///< kDisk, kSphere: radius, world units, >= 0
};

}  // namespace gnomon
