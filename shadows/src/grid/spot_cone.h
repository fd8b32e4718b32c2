#pragma once
// The spot light's cone, computed one way for the grid and for unshadowed shading alike, so
// "outside the cone" means the same thing with shadows on and off.

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "gnomon/light.h"

namespace gnomon::detail {

struct SpotCone {
    glm::vec3 axis{0.0f, -1.0f, 0.0f};  ///< unit
    float cosHalfAngle = -1.0f;
    float tanHalfAngle = 0.0f;

    /// True when the direction q from the light lies inside the cone (boundary included).
    bool contains(const glm::vec3& q) const {
        const float d = glm::dot(axis, q);
        return d > 0.0f && d >= cosHalfAngle * glm::length(q);
    }
};

inline SpotCone spotCone(const Light& light) {
    constexpr float kPi = 3.14159265358979f;
    const float half = 0.5f * std::clamp(light.coneAngleDegrees, 1e-3f, 170.0f) * kPi / 180.0f;
    return {glm::normalize(light.direction), std::cos(half), std::tan(half)};
}

}  // namespace gnomon::detail
