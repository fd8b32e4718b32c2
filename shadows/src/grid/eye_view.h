#pragma once
// The camera as the eye grid sees it: an orthonormal basis and the pixel-ray formula of
// ../shared/CONTRACT.md. Eye rays are never stored: a pixel's direction is a linear function
// of its coordinates (paper 5.1), which is what lets the eye pass work like a tiled Z-buffer.

#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "gnomon/camera.h"

namespace gnomon::detail {

struct EyeView {
    glm::vec3 eye{0.0f};
    glm::vec3 right{1.0f, 0.0f, 0.0f};     ///< image +x
    glm::vec3 up{0.0f, 1.0f, 0.0f};        ///< image up (row 0 is at the top)
    glm::vec3 forward{0.0f, 0.0f, -1.0f};  ///< towards the target
    float pixelSize = 1.0f;                ///< image-plane size of one pixel at distance 1
    float halfWidth = 0.0f;                ///< width / 2, pixels
    float halfHeight = 0.0f;               ///< height / 2, pixels
    std::uint32_t width = 0, height = 0;

    /// Unnormalised direction through continuous pixel coordinate (px, py); the centre of pixel
    /// (x, y) is (x + 0.5, y + 0.5).
    glm::vec3 direction(float px, float py) const {
        return forward + ((px - halfWidth) * pixelSize) * right -
               ((py - halfHeight) * pixelSize) * up;
    }
};

/// Builds the basis; returns false when eye == target, up is parallel to the view direction, or
/// the field of view or size is invalid.
inline bool makeEyeView(const Camera& camera, EyeView& view) {
    const glm::vec3 f = camera.target - camera.eye;
    const float fl = glm::length(f);
    if (!(fl > 0.0f) || !std::isfinite(fl)) return false;
    view.forward = f / fl;
    glm::vec3 r = glm::cross(view.forward, camera.up);
    const float rl = glm::length(r);
    if (!(rl > 1e-12f) || !std::isfinite(rl)) return false;
    view.right = r / rl;
    view.up = glm::cross(view.right, view.forward);
    if (!(camera.fovYDegrees > 0.0f && camera.fovYDegrees < 180.0f)) return false;
    if (camera.width == 0 || camera.height == 0) return false;
    view.eye = camera.eye;
    view.width = camera.width;
    view.height = camera.height;
    view.halfWidth = 0.5f * float(camera.width);
    view.halfHeight = 0.5f * float(camera.height);
    view.pixelSize = 2.0f * std::tan(0.5f * camera.fovYDegrees * 3.14159265358979f / 180.0f) /
                     float(camera.height);
    return true;
}

}  // namespace gnomon::detail
