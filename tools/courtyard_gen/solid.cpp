#include "solid.h"

#include <utility>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

namespace gnomon::courtyard {

std::uint32_t Solid::addPoint(const glm::dvec3& p) {
    points.push_back(p);
    return static_cast<std::uint32_t>(points.size() - 1);
}

void Solid::addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    triangles.push_back({a, b, c});
}

void Solid::addQuad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    addTriangle(a, b, c);
    addTriangle(a, c, d);
}

void Solid::append(const Solid& other) {
    const auto base = static_cast<std::uint32_t>(points.size());
    points.insert(points.end(), other.points.begin(), other.points.end());
    for (const auto& t : other.triangles) {
        triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
}

double signedVolume(const Solid& solid) {
    double sixV = 0.0;
    for (const auto& t : solid.triangles) {
        sixV += glm::dot(solid.points[t[0]], glm::cross(solid.points[t[1]], solid.points[t[2]]));
    }
    return sixV / 6.0;
}

void orientOutward(Solid& solid) {
    if (signedVolume(solid) >= 0.0) return;
    for (auto& t : solid.triangles)
        std::swap(t[1], t[2]);
}

Solid transformed(const Solid& solid, const glm::dmat4& m) {
    Solid out = solid;
    for (auto& p : out.points)
        p = glm::dvec3(m * glm::dvec4(p, 1.0));
    return out;
}

}  // namespace gnomon::courtyard
