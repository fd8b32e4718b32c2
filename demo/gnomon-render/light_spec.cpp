#include "light_spec.h"

#include <vector>

#include <glm/geometric.hpp>

#include "number_parse.h"

namespace gnomon::demo {
namespace {

std::vector<std::string_view> splitColons(std::string_view text) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t colon = text.find(':', start);
        parts.push_back(
            text.substr(start, colon == std::string_view::npos ? colon : colon - start));
        if (colon == std::string_view::npos) break;
        start = colon + 1;
    }
    return parts;
}

struct FormInfo {
    std::string_view name;
    LightForm form;
    std::string_view usage;  ///< the groups after the name, for error messages
    std::size_t groups;      ///< groups after the name, without the optional colour
};

constexpr FormInfo kForms[] = {
    {"point", LightForm::kPoint, "point:X,Y,Z[:R,G,B]", 1},
    {"spot", LightForm::kSpot, "spot:X,Y,Z:DX,DY,DZ:ANGLE_DEG[:R,G,B]", 3},
    {"dir", LightForm::kDirectional, "dir:DX,DY,DZ[:R,G,B]", 1},
    {"rect", LightForm::kRect, "rect:X,Y,Z:UX,UY,UZ:VX,VY,VZ[:R,G,B]", 3},
    {"disk", LightForm::kDisk, "disk:X,Y,Z:NX,NY,NZ:RADIUS[:R,G,B]", 3},
    {"sphere", LightForm::kSphere, "sphere:X,Y,Z:RADIUS[:R,G,B]", 2},
};

// Prefixes a number error with the group it came from so "'x' is not a number" says where.
std::string vec3Group(std::string_view text, std::string_view what, glm::vec3& out) {
    std::string error = parseVec3(text, out);
    return error.empty() ? error : std::string(what) + ": " + error;
}

bool isZero(const glm::vec3& v) {
    return v.x == 0.0f && v.y == 0.0f && v.z == 0.0f;
}

}  // namespace

std::string parseLightSpec(std::string_view text, LightSpec& out) {
    const std::vector<std::string_view> parts = splitColons(text);
    const FormInfo* info = nullptr;
    for (const FormInfo& candidate : kForms) {
        if (parts[0] == candidate.name) info = &candidate;
    }
    if (info == nullptr) {
        return "unknown light form '" + std::string(parts[0]) +
               "' (expected point, spot, dir, rect, disk or sphere)";
    }
    const std::size_t groups = parts.size() - 1;
    if (groups != info->groups && groups != info->groups + 1) {
        return "expected " + std::string(info->usage);
    }

    LightSpec spec;
    spec.form = info->form;
    std::string error;
    switch (info->form) {
        case LightForm::kPoint:
            error = vec3Group(parts[1], "position", spec.position);
            break;
        case LightForm::kSpot:
            error = vec3Group(parts[1], "position", spec.position);
            if (error.empty()) error = vec3Group(parts[2], "direction", spec.direction);
            if (error.empty() && isZero(spec.direction)) error = "spot direction is zero";
            if (error.empty()) {
                error = parseFloat(parts[3], spec.coneAngleDegrees);
                if (!error.empty()) error = "cone angle: " + error;
            }
            if (error.empty() &&
                !(spec.coneAngleDegrees > 0.0f && spec.coneAngleDegrees <= 170.0f)) {
                error = "cone angle must be in (0, 170] degrees";
            }
            break;
        case LightForm::kDirectional:
            error = vec3Group(parts[1], "direction", spec.direction);
            if (error.empty() && isZero(spec.direction)) error = "direction is zero";
            break;
        case LightForm::kRect:
            error = vec3Group(parts[1], "centre", spec.position);
            if (error.empty()) error = vec3Group(parts[2], "edge U", spec.edgeU);
            if (error.empty()) error = vec3Group(parts[3], "edge V", spec.edgeV);
            // A zero or parallel pair of edges spans no area: there is nothing to emit from.
            if (error.empty() && !(glm::length(glm::cross(spec.edgeU, spec.edgeV)) > 0.0f)) {
                error = "edges U and V span no area (zero or parallel)";
            }
            break;
        case LightForm::kDisk:
            error = vec3Group(parts[1], "centre", spec.position);
            if (error.empty()) error = vec3Group(parts[2], "normal", spec.normal);
            if (error.empty() && isZero(spec.normal)) error = "disk normal is zero";
            if (error.empty()) {
                error = parseFloat(parts[3], spec.radius);
                if (!error.empty()) error = "radius: " + error;
            }
            if (error.empty() && !(spec.radius > 0.0f)) error = "radius must be positive";
            break;
        case LightForm::kSphere:
            error = vec3Group(parts[1], "centre", spec.position);
            if (error.empty()) {
                error = parseFloat(parts[2], spec.radius);
                if (!error.empty()) error = "radius: " + error;
            }
            if (error.empty() && !(spec.radius > 0.0f)) error = "radius must be positive";
            break;
    }
    if (error.empty() && groups == info->groups + 1) {
        error = vec3Group(parts.back(), "colour", spec.color);
        if (error.empty() && (spec.color.r < 0.0f || spec.color.g < 0.0f || spec.color.b < 0.0f)) {
            error = "colour components must not be negative";
        }
    }
    if (!error.empty()) return error;
    out = spec;
    return {};
}

std::string toModuleLight(const LightSpec& spec, gnomon::Light& out) {
    switch (spec.form) {
        case LightForm::kPoint:
            out = gnomon::Light{};
            out.type = gnomon::LightType::kPoint;
            out.position = spec.position;
            out.color = spec.color;
            return {};
        case LightForm::kSpot:
            out = gnomon::Light{};
            out.type = gnomon::LightType::kSpot;
            out.position = spec.position;
            out.direction = spec.direction;
            out.coneAngleDegrees = spec.coneAngleDegrees;
            out.color = spec.color;
            return {};
        case LightForm::kDirectional:
            out = gnomon::Light{};
            out.type = gnomon::LightType::kDirectional;
            out.direction = spec.direction;
            out.color = spec.color;
            return {};
        case LightForm::kRect:
            out = gnomon::Light{};
            out.type = gnomon::LightType::kPoint;
            out.position = spec.position;
            out.shape = gnomon::AreaShape::kRect;
            out.edgeU = spec.edgeU;
            out.edgeV = spec.edgeV;
            out.color = spec.color;
            return {};
        case LightForm::kDisk:
            out = gnomon::Light{};
            out.type = gnomon::LightType::kPoint;
            out.position = spec.position;
            out.shape = gnomon::AreaShape::kDisk;
            out.areaNormal = spec.normal;
            out.radius = spec.radius;
            out.color = spec.color;
            return {};
        case LightForm::kSphere:
            out = gnomon::Light{};
            out.type = gnomon::LightType::kPoint;
            out.position = spec.position;
            out.shape = gnomon::AreaShape::kSphere;
            out.radius = spec.radius;
            out.color = spec.color;
            return {};
    }
    return "unknown light form";
}

}  // namespace gnomon::demo
