#pragma once
// Free flight: WASD moves in the view plane, Q/E (or Space) down/up, the mouse turns the view
// while the right button is held, Shift flies faster.

#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "gnomon/camera.h"

namespace gnomon::walkthrough {

/// One frame's flying input, each axis in [-1, 1].
struct FlyInput {
    float forward = 0.0f;  ///< W +1, S -1
    float right = 0.0f;    ///< D +1, A -1
    float up = 0.0f;       ///< E or Space +1, Q -1
    bool fast = false;     ///< Shift
    glm::vec2 look{0.0f};  ///< mouse movement while turning, pixels (x right, y down)
};

class FlyCamera {
public:
    /// Yaw 0 looks down -Z; positive yaw turns right (towards +X). Pitch positive looks up.
    glm::vec3 position{0.0f, 1.7f, 0.0f};
    float yawDegrees = 0.0f;
    float pitchDegrees = 0.0f;
    /// Multiplies kSpeed: a scene loaded while running sets it to its size over the first
    /// scene's (scene_switch.h), so flying crosses a bunny and a courtyard in the same time.
    float speedScale = 1.0f;

    static constexpr float kSpeed = 3.0f;             ///< metres per second
    static constexpr float kFastFactor = 4.0f;        ///< with Shift
    static constexpr float kDegreesPerPixel = 0.15f;  ///< mouse look
    static constexpr float kMaxPitch = 89.0f;

    glm::vec3 forward() const;
    glm::vec3 right() const;  ///< horizontal

    /// Places the camera at `eye` looking at `target` (from the walkthrough, so the switch
    /// does not jump).
    void lookAt(const glm::vec3& eye, const glm::vec3& target);
    /// Turns, then moves for `seconds` (moving along the new view).
    void update(const FlyInput& input, float seconds);

    gnomon::Camera camera(float fovYDegrees, std::uint32_t width, std::uint32_t height) const;
};

}  // namespace gnomon::walkthrough
