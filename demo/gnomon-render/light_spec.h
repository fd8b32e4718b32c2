#pragma once
// The --light SPEC forms of CONTRACT.md, plus sphere:X,Y,Z:RADIUS (a point light with a sphere
// radius, an extension). Every form parses, validates fully and maps onto the module; the area
// forms (rect, disk, sphere) cast soft shadows with --shadows soft and the hard shadow of
// their centre otherwise.

#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "gnomon/light.h"

namespace gnomon::demo {

enum class LightForm {
    kPoint,        ///< point:X,Y,Z
    kSpot,         ///< spot:X,Y,Z:DX,DY,DZ:ANGLE_DEG (full cone angle, in (0, 170])
    kDirectional,  ///< dir:DX,DY,DZ (travelling along D)
    kRect,         ///< rect:X,Y,Z:UX,UY,UZ:VX,VY,VZ (centre, full edge vectors)
    kDisk,         ///< disk:X,Y,Z:NX,NY,NZ:RADIUS
    kSphere,       ///< sphere:X,Y,Z:RADIUS (extension: a spherical area light, radius > 0)
};

/// A parsed light, world space. Fields a form does not use keep their defaults.
struct LightSpec {
    LightForm form = LightForm::kPoint;
    glm::vec3 position{0.0f};                ///< point, spot, rect and disk centre
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  ///< spot axis, dir travel direction (not normalised)
    float coneAngleDegrees = 60.0f;          ///< spot full cone angle
    glm::vec3 edgeU{0.0f}, edgeV{0.0f};      ///< rect full edge vectors
    glm::vec3 normal{0.0f, 1.0f, 0.0f};      ///< disk normal (not normalised)
    float radius = 0.0f;                     ///< disk or sphere radius, > 0
    glm::vec3 color{1.0f};                   ///< linear RGB intensity, each >= 0 (optional :R,G,B)
};

/// Parses one SPEC. Returns "" on success, else the reason (without the SPEC itself),
/// e.g. "spot direction is zero".
std::string parseLightSpec(std::string_view text, LightSpec& out);

/// The module light for a parsed SPEC; returns "" (every form is supported), or a reason for a
/// form the module cannot take.
std::string toModuleLight(const LightSpec& spec, gnomon::Light& out);

}  // namespace gnomon::demo
