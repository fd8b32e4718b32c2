#pragma once
// The shape of an area light (gnomon::AreaShape) as the soft-shadow code sees it: an
// orthonormal frame centred on the light, the support function (how far the light reaches
// along a direction, which decides "front-facing from every point of the light" and "the whole
// light is behind this surface") and the half-size of the cube around the centre that holds
// every point of the light (the near region of the soft grid, paper 4: rays, geometry and
// bounds are clipped to a near plane to stay clear of the perspective singularity).

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "gnomon/light.h"

namespace gnomon::detail {

struct AreaLight {
    AreaShape shape = AreaShape::kNone;
    glm::vec3 centre{0.0f};
    /// Frame of the light: w is the rect or disk normal (either face: both emit), u along
    /// edge U for a rect; world axes for a sphere.
    glm::vec3 u{1, 0, 0}, v{0, 1, 0}, w{0, 0, 1};
    glm::vec3 edgeU{0.0f}, edgeV{0.0f};  ///< rect
    float radius = 0.0f;                 ///< disk, sphere

    /// max over points s of the light of (s - centre) . n (n need not be unit).
    float support(const glm::vec3& n) const {
        switch (shape) {
            case AreaShape::kRect:
                return 0.5f * (std::fabs(glm::dot(edgeU, n)) + std::fabs(glm::dot(edgeV, n)));
            case AreaShape::kDisk: {
                const float along = glm::dot(w, n);
                return radius * std::sqrt(std::max(0.0f, glm::dot(n, n) - along * along));
            }
            case AreaShape::kSphere:
                return radius * glm::length(n);
            case AreaShape::kNone:
                break;
        }
        return 0.0f;
    }
    /// Half-size of the cube, in the light's frame, that holds every point of the light.
    float halfExtent() const { return std::max(support(u), std::max(support(v), support(w))); }
};

/// True when the light has an area to sample: a rect whose edges span a parallelogram, a disk
/// or sphere of positive radius. Anything else takes the exact hard path.
inline bool hasArea(const Light& l) {
    if (l.type != LightType::kPoint) return false;
    switch (l.shape) {
        case AreaShape::kRect:
            return glm::length(glm::cross(l.edgeU, l.edgeV)) > 0.0f;
        case AreaShape::kDisk:
            return l.radius > 0.0f && glm::length(l.areaNormal) > 0.0f;
        case AreaShape::kSphere:
            return l.radius > 0.0f;
        case AreaShape::kNone:
            break;
    }
    return false;
}

/// What is wrong with a light's area fields, as the rest of a message after the light's name
/// (".radius must be ..."), or "" when they are valid. Zero sizes are valid (the hard path).
inline const char* areaLightProblem(const Light& l) {
    if (l.shape == AreaShape::kNone) return "";
    if (l.type != LightType::kPoint) return ".shape is set but area shapes need a point light";
    auto finite = [](const glm::vec3& v) {
        return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
    };
    switch (l.shape) {
        case AreaShape::kRect:
            if (!finite(l.edgeU) || !finite(l.edgeV)) return ".edgeU and .edgeV must be finite";
            break;
        case AreaShape::kDisk:
            if (!finite(l.areaNormal)) return ".areaNormal must be finite";
            if (!(l.radius >= 0.0f) || !std::isfinite(l.radius))
                return ".radius must be finite and non-negative";
            if (l.radius > 0.0f && !(glm::length(l.areaNormal) > 0.0f))
                return ".areaNormal must be non-zero for a disk";
            break;
        case AreaShape::kSphere:
            if (!(l.radius >= 0.0f) || !std::isfinite(l.radius))
                return ".radius must be finite and non-negative";
            break;
        default:
            return ".shape is not a known AreaShape";
    }
    return "";
}

/// The frame of a light with hasArea(l).
inline AreaLight makeAreaLight(const Light& l) {
    AreaLight a;
    a.shape = l.shape;
    a.centre = l.position;
    a.edgeU = l.edgeU;
    a.edgeV = l.edgeV;
    a.radius = l.radius;
    if (l.shape == AreaShape::kRect) {
        a.u = glm::normalize(l.edgeU);
        a.w = glm::normalize(glm::cross(l.edgeU, l.edgeV));
        a.v = glm::cross(a.w, a.u);
    } else if (l.shape == AreaShape::kDisk) {
        a.w = glm::normalize(l.areaNormal);
        const glm::vec3 helper = std::fabs(a.w.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
        a.u = glm::normalize(glm::cross(helper, a.w));
        a.v = glm::cross(a.w, a.u);
    }
    return a;
}

}  // namespace gnomon::detail
