// cameraFromGlMatrices (gnomon/hybrid.h): an OpenGL view and projection back to the pinhole
// camera they were made from, in double so the round trip costs no more than float rounding.

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "gnomon/hybrid.h"

namespace gnomon {
namespace {

// glm::perspective writes exact zeros; an engine's own matrix code may leave rounding there.
constexpr double kZeroTolerance = 1e-6;
constexpr double kRigidTolerance = 1e-4;

}  // namespace

bool cameraFromGlMatrices(const glm::mat4& view, const glm::mat4& projection, std::uint32_t width,
                          std::uint32_t height, Camera& camera, float& nearPlane, float& farPlane) {
    if (width == 0 || height == 0) return false;
    const glm::dmat4 p(projection);  // p[column][row]
    const double sy = p[1][1], sx = p[0][0];
    if (!(sy > 0.0 && sx > 0.0) || !std::isfinite(sx) || !std::isfinite(sy)) return false;
    // Symmetric perspective: only the diagonal, the -1 that makes w = -z, and z's offset.
    const double zeros[] = {p[0][1], p[0][2], p[0][3], p[1][0], p[1][2], p[1][3],
                            p[2][0], p[2][1], p[3][0], p[3][1], p[3][3]};
    for (const double z : zeros)
        if (!(std::fabs(z) <= kZeroTolerance * sy)) return false;
    if (!(std::fabs(p[2][3] + 1.0) <= kZeroTolerance)) return false;
    const double aspect = double(width) / double(height);
    if (!(std::fabs(sy / sx - aspect) <= 1e-4 * aspect)) return false;
    // p[2][2] = -(f + n) / (f - n), p[3][2] = -2 f n / (f - n).
    const double a = p[2][2], b = p[3][2];
    const double n = b / (a - 1.0), f = b / (a + 1.0);
    if (!(n > 0.0 && f > n) || !std::isfinite(f)) return false;

    const glm::dmat4 v(view);
    const glm::dmat3 r(v);
    const glm::dmat3 rtr = glm::transpose(r) * r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (!(std::fabs(rtr[i][j] - (i == j ? 1.0 : 0.0)) <= kRigidTolerance)) return false;
    if (!(glm::determinant(r) > 0.0)) return false;
    // World to camera is x_c = r x + t; the camera's axes are r's rows, its centre -r^T t.
    const glm::dvec3 t(v[3]);
    const glm::dvec3 eye = -(glm::transpose(r) * t);
    const glm::dvec3 up(r[0][1], r[1][1], r[2][1]);
    const glm::dvec3 forward(-r[0][2], -r[1][2], -r[2][2]);
    if (!std::isfinite(eye.x + eye.y + eye.z)) return false;

    camera.eye = glm::vec3(eye);
    // The target as far out as the eye's own magnitude, so target - eye in float keeps the
    // direction to a few ulps wherever the camera is.
    const double reach =
        std::fmax(1.0, std::fmax(std::fabs(eye.x), std::fmax(std::fabs(eye.y), std::fabs(eye.z))));
    camera.target = glm::vec3(eye + reach * glm::normalize(forward));
    camera.up = glm::vec3(glm::normalize(up));
    camera.fovYDegrees = float(2.0 * std::atan(1.0 / sy) * 180.0 / 3.14159265358979323846);
    camera.width = width;
    camera.height = height;
    nearPlane = float(n);
    farPlane = float(f);
    return true;
}

}  // namespace gnomon
