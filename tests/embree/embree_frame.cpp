#include "embree_frame.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace gnomon::reference {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFloatEpsilon = 0x1p-24;  // half an ulp of 1: float rounding, relative

double maxAbs(const glm::dvec3& v) {
    return std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
}

}  // namespace

const char* causeName(ShadowCause cause) {
    switch (cause) {
        case ShadowCause::kLit:
            return "lit";
        case ShadowCause::kFacingAway:
            return "facing away";
        case ShadowCause::kOutOfRange:
            return "beyond the range";
        case ShadowCause::kOutsideCone:
            return "outside the cone";
        case ShadowCause::kOccluded:
            return "occluded";
    }
    return "?";
}

glm::dvec3 PixelRays::direction(std::uint32_t x, std::uint32_t y) const {
    const double px = (double(x) + 0.5 - 0.5 * double(width)) * pixelSize;
    const double py = (double(y) + 0.5 - 0.5 * double(height)) * pixelSize;
    return glm::normalize(forward + px * right - py * up);
}

PixelRays pixelRays(const Camera& camera) {
    PixelRays r;
    r.eye = glm::dvec3(camera.eye);
    r.forward = glm::normalize(glm::dvec3(camera.target) - r.eye);
    r.right = glm::normalize(glm::cross(r.forward, glm::dvec3(camera.up)));
    r.up = glm::cross(r.right, r.forward);
    r.width = camera.width;
    r.height = camera.height;
    r.pixelSize = 2.0 * std::tan(0.5 * double(camera.fovYDegrees) * kPi / 180.0) /
                  double(std::max(camera.height, 1u));
    return r;
}

glm::dvec3 hitPoint(const EmbreeScene& scene, const glm::dvec3& eye, const glm::dvec3& dir,
                    std::uint32_t triangle) {
    const glm::dvec3& n = scene.normal(triangle);
    const double t = glm::dot(n, scene.vertex(triangle, 0) - eye) / glm::dot(n, dir);
    return eye + t * dir;
}

ShadowAnswer shadowQuery(const EmbreeScene& scene, const Light& light, const glm::dvec3& eye,
                         std::uint32_t triangle, const glm::dvec3& point) {
    ShadowAnswer a;
    const bool directional = light.type == LightType::kDirectional;
    const glm::dvec3 toLight =
        directional ? -glm::dvec3(light.direction) : glm::dvec3(light.position) - point;
    // The CONTRACT's facing rule: the geometric normal turned towards the eye.
    glm::dvec3 n = scene.normal(triangle);
    if (glm::dot(n, point - eye) > 0.0) n = -n;
    const double nl = glm::length(n) * glm::length(toLight);
    a.facing = nl > 0.0 ? glm::dot(n, toLight) / nl : 0.0;
    if (!(a.facing > 0.0)) {
        a.cause = ShadowCause::kFacingAway;
        return a;
    }
    if (!directional && light.range > 0.0f &&
        !(glm::dot(toLight, toLight) <= double(light.range) * double(light.range))) {
        a.cause = ShadowCause::kOutOfRange;
        return a;
    }
    if (light.type == LightType::kSpot) {
        const double half =
            0.5 * std::clamp(double(light.coneAngleDegrees), 1e-3, 170.0) * kPi / 180.0;
        const glm::dvec3 axis = glm::normalize(glm::dvec3(light.direction));
        const glm::dvec3 q = -toLight;  // light -> point
        const double c = glm::dot(axis, q) / glm::length(q);
        a.coneExcess = std::acos(std::clamp(c, -1.0, 1.0)) - half;
        if (!(c > 0.0 && c >= std::cos(half))) {
            a.cause = ShadowCause::kOutsideCone;
            return a;
        }
    }
    const double offset =
        kOriginUlps * kFloatEpsilon * maxAbs(point) / std::max(a.facing, kMinFacing);
    a.rayCast = true;
    a.origin = glm::vec3(point);
    if (directional) {
        a.dir = glm::vec3(glm::normalize(toLight));
        a.tnear = float(offset);
        a.tfar = std::numeric_limits<float>::infinity();
    } else {
        // d = L - P unnormalised: the light sits at t = 1.
        a.dir = glm::vec3(light.position) - a.origin;
        a.tnear = float(offset / glm::length(glm::dvec3(a.dir)));
        a.tfar = 1.0f;
    }
    if (scene.occluded(a.origin, a.dir, a.tnear, a.tfar, triangle))
        a.cause = ShadowCause::kOccluded;
    return a;
}

EyeImage traceEyeImage(const EmbreeScene& scene, const Camera& camera, TaskScheduler& scheduler) {
    const PixelRays rays = pixelRays(camera);
    EyeImage img;
    const std::size_t n = std::size_t(camera.width) * camera.height;
    img.ids.assign(n, kNoTriangle);
    img.depth.assign(n, std::numeric_limits<float>::infinity());
    const glm::vec3 eye = camera.eye;
    scheduler.parallelFor(camera.height, 1, [&](std::size_t b, std::size_t e, std::uint32_t) {
        for (std::size_t y = b; y < e; ++y) {
            for (std::uint32_t x = 0; x < camera.width; ++x) {
                const EmbreeHit h =
                    scene.intersect(eye, glm::vec3(rays.direction(x, std::uint32_t(y))));
                const std::size_t o = y * camera.width + x;
                img.ids[o] = h.triangle;
                img.depth[o] = h.distance;
            }
        }
    });
    return img;
}

std::vector<std::uint8_t> traceShadowMasks(const EmbreeScene& scene, const Camera& camera,
                                           std::span<const Light> lights,
                                           std::span<const std::uint32_t> visible,
                                           TaskScheduler& scheduler) {
    const PixelRays rays = pixelRays(camera);
    const std::size_t n = std::size_t(camera.width) * camera.height;
    std::vector<std::uint8_t> masks(lights.size() * n, 128);
    if (visible.size() != n) return masks;
    scheduler.parallelFor(camera.height, 1, [&](std::size_t b, std::size_t e, std::uint32_t) {
        for (std::size_t y = b; y < e; ++y) {
            for (std::uint32_t x = 0; x < camera.width; ++x) {
                const std::size_t o = y * camera.width + x;
                const std::uint32_t tri = visible[o];
                if (tri == kNoTriangle || tri >= scene.size()) continue;
                const glm::dvec3 dir = rays.direction(x, std::uint32_t(y));
                const glm::dvec3 p = hitPoint(scene, rays.eye, dir, tri);
                for (std::size_t l = 0; l < lights.size(); ++l)
                    masks[l * n + o] = shadowQuery(scene, lights[l], rays.eye, tri, p).mask();
            }
        }
    });
    return masks;
}

}  // namespace gnomon::reference
