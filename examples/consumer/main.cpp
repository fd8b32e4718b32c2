// The smallest engine-side use of an installed Gnomon: hand-built world triangles, one point
// light, the serial scheduler and a caller-owned mask buffer. Exits 0 only when a ground point
// inside the occluder's shadow reads 0 in the mask and a ground point outside it reads 255.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <span>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec3.hpp>

#include <gnomon/shadow_system.h>

namespace {

struct Pixel {
    std::uint32_t x;
    std::uint32_t y;
};

// The pixel whose area the camera ray through world point p crosses, from the pinhole model
// documented in gnomon/camera.h (row 0 at the top).
Pixel pixelOf(const gnomon::Camera& camera, const glm::vec3& p) {
    const glm::vec3 forward = glm::normalize(camera.target - camera.eye);
    const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
    const glm::vec3 up = glm::cross(right, forward);
    const glm::vec3 d = p - camera.eye;
    const float depth = glm::dot(d, forward);
    const float tanHalfFov = std::tan(glm::radians(camera.fovYDegrees) * 0.5f);
    const float aspect = static_cast<float>(camera.width) / static_cast<float>(camera.height);
    const float ndcX = glm::dot(d, right) / depth / (tanHalfFov * aspect);
    const float ndcY = glm::dot(d, up) / depth / tanHalfFov;
    return {static_cast<std::uint32_t>((ndcX + 1.0f) * 0.5f * static_cast<float>(camera.width)),
            static_cast<std::uint32_t>((1.0f - ndcY) * 0.5f * static_cast<float>(camera.height))};
}

bool expectMask(const std::vector<std::uint8_t>& mask, const gnomon::Camera& camera,
                const glm::vec3& point, std::uint8_t expected, const char* what) {
    const Pixel px = pixelOf(camera, point);
    const std::uint8_t got = mask[std::size_t{px.y} * camera.width + px.x];
    std::printf("%s: world (%g, %g, %g) -> pixel (%u, %u): mask %u, expected %u\n", what, point.x,
                point.y, point.z, px.x, px.y, got, expected);
    return got == expected;
}

}  // namespace

int main() {
    // World-space triangles, three vertices each: a ground quad at y = 0 over [-4, 4]^2 facing
    // +y, and an occluder triangle at y = 2.
    const std::vector<glm::vec3> positions = {
        {-4.0f, 0.0f, -4.0f}, {-4.0f, 0.0f, 4.0f}, {4.0f, 0.0f, 4.0f},   //
        {-4.0f, 0.0f, -4.0f}, {4.0f, 0.0f, 4.0f},  {4.0f, 0.0f, -4.0f},  //
        {-0.6f, 2.0f, -1.0f}, {0.0f, 2.0f, 1.0f},  {0.6f, 2.0f, -1.0f},
    };
    gnomon::TriangleInput triangles;
    triangles.positions = positions.data();
    triangles.count = positions.size() / 3;

    // Looking straight down at the ground from (-2, 6, 0); image right is +x, image up is -z.
    gnomon::Camera camera;
    camera.eye = {-2.0f, 6.0f, 0.0f};
    camera.target = {-2.0f, 0.0f, 0.0f};
    camera.up = {0.0f, 0.0f, -1.0f};
    camera.fovYDegrees = 60.0f;
    camera.width = 64;
    camera.height = 48;

    gnomon::Light light;
    light.type = gnomon::LightType::kPoint;
    light.position = {2.0f, 6.0f, 0.0f};

    // By hand: the light at height 6 projects the occluder (height 2) onto the ground scaled
    // by 6 / (6 - 2) = 1.5 about the light's foot (2, 0, 0), giving the shadow triangle
    // (-1.9, -1.5), (-0.1, -1.5), (-1, 1.5) in (x, z). Its centroid (-1, 0, -0.5) is shadowed;
    // the camera sees the occluder itself at x in [0.1, 1.9], so nothing hides that point.
    // (-2, 0, 2.5) lies outside the shadow (|z| > 1.5) and faces the light: lit.
    const glm::vec3 shadowedPoint{-1.0f, 0.0f, -0.5f};
    const glm::vec3 litPoint{-2.0f, 0.0f, 2.5f};

    gnomon::FrameInput input;
    input.triangles = triangles;
    input.camera = camera;
    input.lights = std::span<const gnomon::Light>(&light, 1);

    std::vector<std::uint8_t> mask(std::size_t{camera.width} * camera.height);
    gnomon::FrameOutput output;  // colour, depth and ids stay null: not needed here
    output.masks = mask.data();

    gnomon::ShadowSystem shadows;
    gnomon::SerialScheduler scheduler;
    const gnomon::RenderResult result = shadows.renderFrame(input, scheduler, output);
    if (!result.ok()) {
        std::fprintf(stderr, "gnomon-consumer: renderFrame failed: %s\n", result.message.c_str());
        return 1;
    }

    bool ok = expectMask(mask, camera, shadowedPoint, 0, "shadowed");
    ok = expectMask(mask, camera, litPoint, 255, "lit") && ok;
    if (!ok) {
        std::fprintf(stderr, "gnomon-consumer: shadow mask differs from the hand-computed one\n");
        return 1;
    }
    std::printf("gnomon-consumer: ok\n");
    return 0;
}
