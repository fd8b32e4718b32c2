#include "lathe_solid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace gnomon::courtyard {
namespace {

struct Ring {
    std::uint32_t first = 0;  ///< id of segment 0; a pole has count 1
    int count = 1;
    std::uint32_t at(int m) const { return first + static_cast<std::uint32_t>(m % count); }
};

std::vector<glm::dvec2> subdividedProfile(const LatheProfile& profile, double edge) {
    const auto& in = profile.points;
    std::vector<glm::dvec2> out;
    const std::size_t segments = profile.closedLoop ? in.size() : in.size() - 1;
    for (std::size_t s = 0; s < segments; ++s) {
        const glm::dvec2 a = in[s];
        const glm::dvec2 b = in[(s + 1) % in.size()];
        const int parts =
            std::max(1, static_cast<int>(std::ceil(glm::length(b - a) / edge - 1e-9)));
        for (int p = 0; p < parts; ++p)
            out.push_back(a + (b - a) * (double(p) / parts));
    }
    if (!profile.closedLoop) out.push_back(in.back());
    return out;
}

// Joins ring a to ring b by walking both in angle order; segment m of a ring with n segments
// starts at angle 2 pi m / n, compared exactly in integers. Ring a is walked forward and b
// backward along the strip's boundary, so neighbouring strips wind consistently.
void zipRings(Solid& solid, const Ring& a, const Ring& b) {
    int i = 0;
    int j = 0;
    while (i < a.count || j < b.count) {
        const bool advanceA =
            i < a.count && (j >= b.count || static_cast<long>(i + 1) * b.count <=
                                                static_cast<long>(j + 1) * a.count);
        if (advanceA) {
            if (a.count > 1) solid.addTriangle(a.at(i), a.at(i + 1), b.at(j));
            ++i;
        } else {
            if (b.count > 1) solid.addTriangle(a.at(i), b.at(j + 1), b.at(j));
            ++j;
        }
    }
}

}  // namespace

Solid latheSolid(const LatheProfile& profile, double edge, int minSegments) {
    if (profile.points.size() < 3) {
        throw std::invalid_argument("lathe profile needs at least three points");
    }
    const std::vector<glm::dvec2> pts = subdividedProfile(profile, edge);
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const bool end = !profile.closedLoop && (i == 0 || i + 1 == pts.size());
        if (end ? pts[i].x != 0.0 : !(pts[i].x > 0.0)) {
            throw std::invalid_argument(
                "lathe profile: only the ends of an open path lie on the axis");
        }
    }
    double rMax = 0.0;
    for (const auto& p : pts)
        rMax = std::max(rMax, p.x);
    const double twoPi = 2.0 * std::numbers::pi;
    int nMax = std::max(minSegments, static_cast<int>(std::ceil(twoPi * rMax / edge)));
    nMax = (nMax + 3) / 4 * 4;

    Solid solid;
    std::vector<Ring> rings;
    for (const auto& p : pts) {
        Ring ring;
        if (p.x == 0.0) {
            ring.first = solid.addPoint({0.0, p.y, 0.0});
            ring.count = 1;
        } else {
            int n = nMax;
            double limit = rMax / 2.0;
            while (n % 2 == 0 && n / 2 >= 6 && p.x <= limit * (1.0 + 1e-9)) {
                n /= 2;
                limit /= 2.0;
            }
            ring.first = static_cast<std::uint32_t>(solid.points.size());
            ring.count = n;
            for (int m = 0; m < n; ++m) {
                const double angle = twoPi * m / n;
                solid.addPoint({p.x * std::cos(angle), p.y, -p.x * std::sin(angle)});
            }
        }
        rings.push_back(ring);
    }
    for (std::size_t r = 0; r + 1 < rings.size(); ++r)
        zipRings(solid, rings[r], rings[r + 1]);
    if (profile.closedLoop) zipRings(solid, rings.back(), rings.front());
    orientOutward(solid);
    return solid;
}

Solid cylinderSolid(double radius, double y0, double y1, double edge, int minSegments) {
    LatheProfile profile;
    profile.points = {{0.0, y0}, {radius, y0}, {radius, y1}, {0.0, y1}};
    return latheSolid(profile, edge, minSegments);
}

Solid sphereSolid(double radius, double edge, int minSegments) {
    // The meridian gets half the equator's segment count, so equatorial quads are near square;
    // it is not cut further (edge passed as infinite), the poles being the profile's ends.
    int n =
        std::max(minSegments, static_cast<int>(std::ceil(2.0 * std::numbers::pi * radius / edge)));
    n = (n + 3) / 4 * 4;
    const int half = n / 2;
    LatheProfile profile;
    for (int k = 0; k <= half; ++k) {
        const double a = -std::numbers::pi / 2.0 + std::numbers::pi * k / half;
        const double r = (k == 0 || k == half) ? 0.0 : radius * std::cos(a);
        profile.points.push_back({r, radius * std::sin(a)});
    }
    return latheSolid(profile, std::numeric_limits<double>::infinity(), n);
}

}  // namespace gnomon::courtyard
