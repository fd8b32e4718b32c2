// cameraFromGlMatrices: glm::lookAt and glm::perspective give back the camera they were made
// from, and matrices whose pixel rays would not be a Camera's are refused.

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "gnomon/hybrid.h"

namespace gnomon {
namespace {

void expectNear(const glm::vec3& a, const glm::vec3& b, float tolerance) {
    EXPECT_LE(glm::length(a - b), tolerance) << "(" << a.x << ", " << a.y << ", " << a.z << ") vs ("
                                             << b.x << ", " << b.y << ", " << b.z << ")";
}

TEST(CameraFromGlMatrices, RoundTripsLookAtAndPerspective) {
    const glm::vec3 eyes[] = {{5.5f, 2.4f, 15.5f}, {-300.0f, 40.0f, 1200.0f}, {0, 0, 0.5f}};
    const glm::vec3 targets[] = {{-1.0f, 1.8f, -12.0f}, {0, 0, 0}, {0.2f, -3.0f, 0.0f}};
    const glm::vec3 ups[] = {{0, 1, 0}, {0.1f, 1, 0}, {0, 0, 1}};
    for (int k = 0; k < 3; ++k) {
        const std::uint32_t w = 333, h = 201;
        const float fov = 40.0f + 10.0f * float(k), n = 0.05f * float(k + 1), f = 250.0f;
        const glm::mat4 view = glm::lookAt(eyes[k], targets[k], ups[k]);
        const glm::mat4 proj = glm::perspective(glm::radians(fov), float(w) / float(h), n, f);
        Camera c;
        float nearPlane = 0.0f, farPlane = 0.0f;
        ASSERT_TRUE(cameraFromGlMatrices(view, proj, w, h, c, nearPlane, farPlane)) << k;
        const float scale = glm::length(eyes[k]) + 1.0f;
        expectNear(c.eye, eyes[k], 1e-5f * scale);
        expectNear(glm::normalize(c.target - c.eye), glm::normalize(targets[k] - eyes[k]), 1e-5f);
        // up comes back orthogonalised: the image's up, perpendicular to the view.
        const glm::vec3 forward = glm::normalize(targets[k] - eyes[k]);
        const glm::vec3 up = glm::normalize(ups[k] - glm::dot(ups[k], forward) * forward);
        expectNear(c.up, up, 1e-5f);
        EXPECT_NEAR(c.fovYDegrees, fov, 1e-4f);
        EXPECT_NEAR(nearPlane, n, 1e-4f * n);
        EXPECT_NEAR(farPlane, f, 1e-3f * f);
        EXPECT_EQ(c.width, w);
        EXPECT_EQ(c.height, h);
    }
}

TEST(CameraFromGlMatrices, RefusesWhatIsNotAPinholeCamera) {
    const glm::mat4 view = glm::lookAt(glm::vec3(1, 2, 3), glm::vec3(0), glm::vec3(0, 1, 0));
    const glm::mat4 proj = glm::perspective(glm::radians(60.0f), 1.5f, 0.1f, 100.0f);
    Camera c;
    float n = 0.0f, f = 0.0f;
    ASSERT_TRUE(cameraFromGlMatrices(view, proj, 300, 200, c, n, f));
    EXPECT_FALSE(cameraFromGlMatrices(view, proj, 200, 200, c, n, f)) << "aspect != width / height";
    glm::mat4 jittered = proj;
    jittered[2][0] = 0.5f / 300.0f;  // a TAA sub-pixel offset moves every pixel ray
    EXPECT_FALSE(cameraFromGlMatrices(view, jittered, 300, 200, c, n, f)) << "jitter";
    EXPECT_FALSE(
        cameraFromGlMatrices(view, glm::ortho(-1.f, 1.f, -1.f, 1.f, 0.1f, 10.f), 300, 200, c, n, f))
        << "orthographic";
    EXPECT_FALSE(cameraFromGlMatrices(glm::scale(view, glm::vec3(2.0f)), proj, 300, 200, c, n, f))
        << "scaled view";
    EXPECT_FALSE(
        cameraFromGlMatrices(glm::scale(view, glm::vec3(1, 1, -1)), proj, 300, 200, c, n, f))
        << "mirrored view";
    EXPECT_FALSE(cameraFromGlMatrices(view, proj, 0, 200, c, n, f)) << "zero width";
}

}  // namespace
}  // namespace gnomon
