#include "leaf_texture.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "rng.h"

namespace gnomon::courtyard {
namespace {

struct Leaf {
    glm::dvec2 base;   ///< texel coordinates, y down
    glm::dvec2 axis;   ///< unit, base towards tip
    double length;     ///< texels
    double halfWidth;  ///< at the widest point
    glm::dvec3 color;  ///< linear-ish RGB in [0, 1]
};

/// Distance along the leaf and across it, relative to its size: (a in [0, 1], b in [-1, 1])
/// inside the outline. Zero-based pointed ellipse: half width sin(pi a)^0.7.
bool insideLeaf(const Leaf& leaf, const glm::dvec2& p, double& a, double& b) {
    const glm::dvec2 d = p - leaf.base;
    const glm::dvec2 across(-leaf.axis.y, leaf.axis.x);
    a = glm::dot(d, leaf.axis) / leaf.length;
    if (a <= 0.0 || a >= 1.0) return false;
    const double w = leaf.halfWidth * std::pow(std::sin(std::numbers::pi * a), 0.7);
    b = glm::dot(d, across) / std::max(w, 1e-9);
    return std::abs(b) <= 1.0;
}

/// Distance from p to the segment [a, b].
double segmentDistance(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b) {
    const glm::dvec2 ab = b - a;
    const double t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    return glm::length(p - (a + t * ab));
}

}  // namespace

SceneImage makeLeafTexture(std::uint32_t size, std::uint64_t seed) {
    Rng rng(mix64(seed ^ 0x1EAFull));
    const double n = size;
    const double margin = n / 32.0;
    // The twig: from the bottom centre up to near the top, bending slightly.
    const glm::dvec2 twigBottom(0.5 * n, n - margin);
    const glm::dvec2 twigTop(0.47 * n, 0.30 * n);
    std::vector<Leaf> leaves;
    const int pairs = 6;
    for (int i = 0; i < pairs; ++i) {
        const double s = 0.12 + 0.88 * (i + 0.5) / pairs;  // along the twig, bottom to top
        const glm::dvec2 at = twigBottom + s * (twigTop - twigBottom);
        for (const int side : {-1, 1}) {
            const double spread = glm::radians(rng.uniform(38.0, 58.0));
            // Up the twig is -y; leaves lean outwards by `spread` from it.
            const glm::dvec2 axis(side * std::sin(spread), -std::cos(spread));
            Leaf leaf;
            leaf.base = at + glm::dvec2(side * 0.01 * n, rng.uniform(-0.02, 0.02) * n);
            leaf.axis = glm::normalize(axis);
            leaf.length = n * (0.40 - 0.14 * s) * rng.uniform(0.85, 1.05);
            leaf.halfWidth = leaf.length * rng.uniform(0.19, 0.24);
            const double g = rng.uniform(0.0, 1.0);
            leaf.color = glm::dvec3(0.20 + 0.16 * g, 0.42 + 0.18 * g, 0.10 + 0.06 * g);
            leaves.push_back(leaf);
        }
    }
    Leaf tip;
    tip.base = twigTop + glm::dvec2(0.0, 0.02 * n);
    tip.axis = glm::normalize(glm::dvec2(-0.08, -1.0));
    tip.length = 0.26 * n;
    tip.halfWidth = 0.055 * n;
    tip.color = glm::dvec3(0.30, 0.55, 0.14);
    leaves.push_back(tip);

    // Every leaf must stay inside the margin (the wrap-around guarantee above).
    const double twigHalfWidth = std::max(1.0, n / 128.0);
    SceneImage image;
    image.name = "leaf_cluster";
    image.width = image.height = size;
    image.rgba.assign(4 * std::size_t(size) * size, 0);
    glm::dvec3 sum(0.0);
    std::size_t covered = 0;
    for (std::uint32_t y = 0; y < size; ++y) {
        for (std::uint32_t x = 0; x < size; ++x) {
            int hits = 0;
            glm::dvec3 color(0.0);
            for (int sy = 0; sy < 4; ++sy) {
                for (int sx = 0; sx < 4; ++sx) {
                    const glm::dvec2 p(x + (sx + 0.5) / 4.0, y + (sy + 0.5) / 4.0);
                    const bool inMargin =
                        p.x < margin || p.y < margin || p.x > n - margin || p.y > n - margin;
                    if (inMargin) continue;
                    bool hit = false;
                    glm::dvec3 c(0.0);
                    for (const Leaf& leaf : leaves) {  // later leaves lie on top
                        double a, b;
                        if (!insideLeaf(leaf, p, a, b)) continue;
                        hit = true;
                        const double rib = std::abs(b) < 0.08 ? 1.25 : 1.0 - 0.25 * std::abs(b);
                        c = leaf.color * rib * (0.85 + 0.15 * a);
                    }
                    if (!hit && segmentDistance(p, twigBottom, twigTop) < twigHalfWidth) {
                        hit = true;
                        c = glm::dvec3(0.22, 0.15, 0.07);
                    }
                    if (hit) {
                        ++hits;
                        color += c;
                    }
                }
            }
            std::uint8_t* t = &image.rgba[4 * (std::size_t(y) * size + x)];
            if (hits > 0) {
                color /= hits;
                sum += color;
                ++covered;
                for (int k = 0; k < 3; ++k) {
                    t[k] = static_cast<std::uint8_t>(
                        std::lround(255.0 * std::clamp(color[k], 0.0, 1.0)));
                }
            }
            t[3] = static_cast<std::uint8_t>((hits * 255 + 8) / 16);
        }
    }
    // Transparent texels: the average leaf colour.
    const glm::dvec3 average = covered > 0 ? sum / double(covered) : glm::dvec3(0.3, 0.5, 0.15);
    for (std::size_t i = 0; i < std::size_t(size) * size; ++i) {
        std::uint8_t* t = &image.rgba[4 * i];
        if (t[3] != 0) continue;
        for (int k = 0; k < 3; ++k)
            t[k] = static_cast<std::uint8_t>(std::lround(255.0 * average[k]));
    }
    return image;
}

}  // namespace gnomon::courtyard
