#include "soft_reference.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <sstream>
#include <thread>

#include <glm/geometric.hpp>

namespace gnomon::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Two unit vectors completing n (unit) to an orthonormal frame.
void basis(const glm::dvec3& n, glm::dvec3& a, glm::dvec3& b) {
    a = glm::normalize(
        glm::cross(std::abs(n.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0), n));
    b = glm::cross(n, a);
}

}  // namespace

std::vector<glm::dvec3> referenceLightSamples(const Light& light, std::uint32_t count,
                                              std::uint64_t seed, const glm::dvec3& point) {
    std::mt19937_64 rng(seed * 0x9e3779b97f4a7c15ull + 12345);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const std::uint32_t k =
        std::max<std::uint32_t>(1, std::uint32_t(std::lround(std::sqrt(count))));
    const glm::dvec3 c(light.position);
    std::vector<glm::dvec3> out;
    out.reserve(std::size_t(k) * k);
    for (std::uint32_t i = 0; i < k; ++i) {
        for (std::uint32_t j = 0; j < k; ++j) {
            const double a = (i + u01(rng)) / k, b = (j + u01(rng)) / k;
            switch (light.shape) {
                case AreaShape::kRect:
                    out.push_back(c + (a - 0.5) * glm::dvec3(light.edgeU) +
                                  (b - 0.5) * glm::dvec3(light.edgeV));
                    break;
                case AreaShape::kDisk: {
                    // Equal-area rings (r^2 uniform) times equal angles.
                    glm::dvec3 e1, e2;
                    basis(glm::normalize(glm::dvec3(light.areaNormal)), e1, e2);
                    const double r = double(light.radius) * std::sqrt(a), phi = 2.0 * kPi * b;
                    out.push_back(c + r * (std::cos(phi) * e1 + std::sin(phi) * e2));
                    break;
                }
                case AreaShape::kSphere: {
                    const double radius = light.radius, d = glm::length(point - c);
                    glm::dvec3 axis(0, 0, 1), e1, e2;
                    double lo = -1.0;
                    if (d > radius) {
                        axis = (point - c) / d;
                        lo = radius / d;  // the cap seen from the point
                    }
                    basis(axis, e1, e2);
                    const double z = lo + (1.0 - lo) * a, s = std::sqrt(std::max(0.0, 1.0 - z * z));
                    const double phi = 2.0 * kPi * b;
                    out.push_back(
                        c + radius * (z * axis + s * (std::cos(phi) * e1 + std::sin(phi) * e2)));
                    break;
                }
                case AreaShape::kNone:
                    out.push_back(c);
                    break;
            }
        }
    }
    return out;
}

SoftReference softReference(const TriangleInput& triangles, const Camera& camera,
                            const Light& light, std::uint32_t samples) {
    SoftReference ref;
    const reference::Triangles tris = reference::toDouble(triangles);
    ref.eye = reference::renderFrame(tris, camera, {});
    ref.visible.assign(ref.eye.eye.size(), 0.0);
    const std::uint32_t w = camera.width, h = camera.height;
    std::atomic<std::uint32_t> next{0};
    auto work = [&] {
        for (std::uint32_t y; (y = next.fetch_add(1)) < h;) {
            for (std::uint32_t x = 0; x < w; ++x) {
                const std::size_t p = std::size_t(y) * w + x;
                const reference::EyeHit& hit = ref.eye.eye[p];
                if (!hit.hit()) continue;
                const std::vector<glm::dvec3> s =
                    referenceLightSamples(light, samples, p, hit.point);
                ref.visible[p] = reference::areaVisibility(tris, ref.eye.camera.eye, hit, s);
            }
        }
    };
    std::vector<std::thread> pool;
    for (unsigned i = 1; i < std::max(1u, std::thread::hardware_concurrency()); ++i)
        pool.emplace_back(work);
    work();
    for (std::thread& t : pool)
        t.join();
    return ref;
}

SoftError compareSoft(const SoftReference& ref, const std::vector<double>& fraction,
                      const std::vector<std::uint32_t>& ids) {
    SoftError e;
    for (std::size_t p = 0; p < ref.visible.size(); ++p) {
        const reference::EyeHit& hit = ref.eye.eye[p];
        if (!hit.hit() || ids[p] != hit.triangle) continue;
        const double d = fraction[p] - ref.visible[p];
        ++e.compared;
        e.meanAbs += std::abs(d);
        e.meanSigned += d;
        e.maxAbs = std::max(e.maxAbs, std::abs(d));
    }
    if (e.compared > 0) {
        e.meanAbs /= double(e.compared);
        e.meanSigned /= double(e.compared);
    }
    return e;
}

std::string SoftError::summary() const {
    std::ostringstream s;
    s.precision(4);
    s << compared << " pixels: mean |error| " << 100.0 * meanAbs << "%, mean error "
      << 100.0 * meanSigned << "%, max |error| " << 100.0 * maxAbs << "%";
    return s.str();
}

std::vector<double> maskFractions(const std::uint8_t* mask, std::size_t pixels,
                                  std::uint32_t samples) {
    std::vector<double> out(pixels);
    for (std::size_t p = 0; p < pixels; ++p) {
        if (samples <= 255)
            out[p] = std::round(double(mask[p]) * samples / 255.0) / double(samples);
        else
            out[p] = double(mask[p]) / 255.0;
    }
    return out;
}

}  // namespace gnomon::testing
