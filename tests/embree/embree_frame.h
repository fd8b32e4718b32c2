#pragma once
// Whole frames from the Embree reference: the pixel rays of CONTRACT.md, and the hard-shadow
// mask of every visible point the way the CONTRACT defines it (facing away, beyond a light's
// range or outside a spot's cone: shadowed without a ray; otherwise one any-hit ray from the
// point towards the light).

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "embree_scene.h"
#include "gnomon/camera.h"
#include "gnomon/light.h"
#include "gnomon/task_scheduler.h"

namespace gnomon::reference {

/// The pixel rays of CONTRACT.md, in double from the float camera.
struct PixelRays {
    glm::dvec3 eye{0.0}, right{1.0, 0.0, 0.0}, up{0.0, 1.0, 0.0}, forward{0.0, 0.0, -1.0};
    double pixelSize = 0.0;  ///< image-plane size of one pixel at distance 1
    std::uint32_t width = 0, height = 0;
    /// Normalised direction through the centre of pixel (x, y), row 0 at the top.
    glm::dvec3 direction(std::uint32_t x, std::uint32_t y) const;
};
/// The camera must be valid (eye != target, up not along the view, fov in (0, 180)).
PixelRays pixelRays(const Camera& camera);

/// Where the ray eye + t dir crosses the plane of `triangle`, in double: the visible point
/// of a pixel once the visible triangle is known.
glm::dvec3 hitPoint(const EmbreeScene& scene, const glm::dvec3& eye, const glm::dvec3& dir,
                    std::uint32_t triangle);

/// The shadow ray starts this many float ulps of the point's largest coordinate off the surface
/// (along the ray, divided by the facing cosine): the point is rounded to float for Embree, so
/// it may sit that far on the wrong side of its own plane, where a neighbouring triangle of the
/// same surface could be crossed at once. The own triangle is excluded by id besides.
inline constexpr double kOriginUlps = 8.0;
/// Facing cosines below this are taken as this for the offset (grazing light is a tie anyway).
inline constexpr double kMinFacing = 1e-3;

enum class ShadowCause { kLit, kFacingAway, kOutOfRange, kOutsideCone, kOccluded };
const char* causeName(ShadowCause cause);

/// One shadow query and the ray it cast (if any), for diagnostics.
struct ShadowAnswer {
    ShadowCause cause = ShadowCause::kLit;
    /// cos between the eye-side geometric normal and the direction to the light (<= 0: away).
    double facing = 0.0;
    /// Spot only: angle between the spot axis and light -> point, minus the half angle (rad).
    double coneExcess = 0.0;
    bool rayCast = false;
    glm::vec3 origin{0.0f}, dir{0.0f};  ///< the ray: origin + t dir, t in (tnear, tfar)
    float tnear = 0.0f, tfar = 0.0f;
    bool shadowed() const { return cause != ShadowCause::kLit; }
    std::uint8_t mask() const { return shadowed() ? 0 : 255; }
};
/// The hard shadow of `point` on `triangle`, seen from `eye`, for one light.
ShadowAnswer shadowQuery(const EmbreeScene& scene, const Light& light, const glm::dvec3& eye,
                         std::uint32_t triangle, const glm::dvec3& point);

/// Embree's eye rays: visible triangle and depth (along the normalised pixel ray) per pixel.
struct EyeImage {
    std::vector<std::uint32_t> ids;  ///< kNoTriangle on background
    std::vector<float> depth;        ///< +inf on background
};
EyeImage traceEyeImage(const EmbreeScene& scene, const Camera& camera, TaskScheduler& scheduler);

/// CONTRACT mask bytes (255 lit, 0 shadowed, 128 background), lightCount * width * height,
/// for the visible triangles `visible` (width * height, e.g. Gnomon's triangleIds output): each
/// pixel's point is where its ray crosses that triangle's plane.
std::vector<std::uint8_t> traceShadowMasks(const EmbreeScene& scene, const Camera& camera,
                                           std::span<const Light> lights,
                                           std::span<const std::uint32_t> visible,
                                           TaskScheduler& scheduler);

}  // namespace gnomon::reference
