#pragma once

#include <cstdint>

#include <glm/vec3.hpp>

namespace gnomon {

/// A pinhole camera. The ray of pixel (x, y), row 0 at the top, leaves `eye` through the pixel
/// centre (x + 0.5, y + 0.5) of an image plane with vertical field of view `fovYDegrees`
/// (right-handed: the camera looks from eye to target, `up` is the image's up).
struct Camera {
    glm::vec3 eye{0.0f, 0.0f, 1.0f};
    glm::vec3 target{0.0f, 0.0f, 0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovYDegrees = 60.0f;    ///< vertical field of view, degrees, in (0, 180)
    std::uint32_t width = 1920;   ///< image width in pixels, >= 1
    std::uint32_t height = 1200;  ///< image height in pixels, >= 1
};

}  // namespace gnomon
