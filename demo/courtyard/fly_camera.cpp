#include "fly_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace gnomon::walkthrough {

glm::vec3 FlyCamera::forward() const {
    const float yaw = glm::radians(yawDegrees), pitch = glm::radians(pitchDegrees);
    return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), -std::cos(pitch) * std::cos(yaw)};
}

glm::vec3 FlyCamera::right() const {
    const float yaw = glm::radians(yawDegrees);
    return {std::cos(yaw), 0.0f, std::sin(yaw)};
}

void FlyCamera::lookAt(const glm::vec3& eye, const glm::vec3& target) {
    position = eye;
    const glm::vec3 d = target - eye;
    const float horizontal = std::sqrt(d.x * d.x + d.z * d.z);
    if (horizontal == 0.0f && d.y == 0.0f) return;
    yawDegrees = glm::degrees(std::atan2(d.x, -d.z));
    pitchDegrees = std::clamp(glm::degrees(std::atan2(d.y, horizontal)), -kMaxPitch, kMaxPitch);
}

void FlyCamera::update(const FlyInput& input, float seconds) {
    yawDegrees += input.look.x * kDegreesPerPixel;
    yawDegrees -= 360.0f * std::floor((yawDegrees + 180.0f) / 360.0f);  // keep in [-180, 180)
    pitchDegrees =
        std::clamp(pitchDegrees - input.look.y * kDegreesPerPixel, -kMaxPitch, kMaxPitch);
    glm::vec3 move =
        input.forward * forward() + input.right * right() + input.up * glm::vec3(0.0f, 1.0f, 0.0f);
    const float length = glm::length(move);
    if (length > 1.0f) move /= length;  // diagonals no faster than straight
    position += move * (kSpeed * speedScale * (input.fast ? kFastFactor : 1.0f) * seconds);
}

gnomon::Camera FlyCamera::camera(float fovYDegrees, std::uint32_t width,
                                 std::uint32_t height) const {
    gnomon::Camera camera;
    camera.eye = position;
    camera.target = position + forward();
    camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    camera.fovYDegrees = fovYDegrees;
    camera.width = width;
    camera.height = height;
    return camera;
}

}  // namespace gnomon::walkthrough
