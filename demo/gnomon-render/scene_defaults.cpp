#include "scene_defaults.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/trigonometric.hpp>

namespace gnomon::demo {

std::filesystem::path resolveScenePath(const std::filesystem::path& given,
                                       const std::filesystem::path& sourceDir,
                                       std::vector<std::filesystem::path>& tried) {
    tried.clear();
    if (!given.empty()) {
        tried.push_back(given);
        return given;
    }
    const std::filesystem::path relative = kDefaultScene;
    tried.push_back(relative);
    std::error_code ec;
    if (std::filesystem::exists(relative, ec) || sourceDir.empty()) return relative;
    const std::filesystem::path inSource = sourceDir / relative;
    tried.push_back(inSource);
    if (std::filesystem::exists(inSource, ec)) return inSource;
    return relative;
}

bool sceneCamera(const engine::Scene& scene, gnomon::Camera& out) {
    if (scene.cameras.empty()) return false;
    const engine::SceneCamera& camera = scene.cameras.front();
    if (camera.node < 0 || static_cast<std::size_t>(camera.node) >= scene.nodes.size())
        return false;
    std::vector<glm::mat4> world;
    scene.computeWorldMatrices(world);
    const glm::mat4& m = world[static_cast<std::size_t>(camera.node)];
    const glm::vec3 eye(m[3]);
    const glm::vec3 forward(m * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f));
    const glm::vec3 up(m * glm::vec4(0.0f, 1.0f, 0.0f, 0.0f));
    if (!(glm::length(forward) > 0.0f) || !(glm::length(up) > 0.0f)) return false;
    out.eye = eye;
    out.target = eye + glm::normalize(forward);
    out.up = glm::normalize(up);
    out.fovYDegrees = camera.fovYDegrees;
    return true;
}

gnomon::Camera boundsCamera(const engine::Bounds& bounds, float fovYDegrees, std::uint32_t width,
                            std::uint32_t height) {
    gnomon::Camera camera;
    const glm::vec3 centre = bounds.empty ? glm::vec3(0.0f) : bounds.center();
    const float radius = std::max(bounds.empty ? 1.0f : 0.5f * glm::length(bounds.extent()), 1e-3f);
    // The narrower of the two fields of view must hold the bounding sphere: the sphere of
    // radius r seen from distance d fills a half-angle asin(r / d).
    const float halfY = 0.5f * glm::radians(fovYDegrees);
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    const float halfX = std::atan(aspect * std::tan(halfY));
    const float distance = 1.05f * radius / std::sin(std::min(halfX, halfY));
    const glm::vec3 direction = glm::normalize(glm::vec3(0.6f, 0.5f, 0.9f));
    camera.eye = centre + distance * direction;
    camera.target = centre;
    camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    camera.fovYDegrees = fovYDegrees;
    return camera;
}

gnomon::Light defaultLight(const engine::Bounds& bounds) {
    gnomon::Light light;
    light.type = gnomon::LightType::kPoint;
    light.color = glm::vec3(1.0f);
    if (bounds.empty) {
        light.position = glm::vec3(0.0f, 10.0f, 0.0f);
        return light;
    }
    const glm::vec3 centre = bounds.center();
    const glm::vec3 extent = bounds.extent();
    // 90% of the height keeps the light inside an enclosed courtyard (under any roof line) so
    // its floor is lit; a nearly flat scene gets it at least 10% of its width above the floor
    // so nothing is lit at grazing angles only.
    const float height = std::max(0.9f * extent.y, 0.1f * std::max(extent.x, extent.z));
    light.position =
        glm::vec3(centre.x + 0.08f * extent.x, bounds.min.y + height, centre.z + 0.05f * extent.z);
    return light;
}

bool replaceParallelUp(gnomon::Camera& camera) {
    const glm::vec3 view = camera.target - camera.eye;
    const float length = glm::length(view);
    if (!(length > 0.0f) || !std::isfinite(length)) return false;
    const glm::vec3 forward = view / length;
    const float upLength = glm::length(camera.up);
    if (upLength > 0.0f && glm::length(glm::cross(forward, camera.up / upLength)) > 1e-6f)
        return false;
    camera.up =
        std::fabs(forward.z) < 0.9f ? glm::vec3(0.0f, 0.0f, -1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
    return true;
}

std::string cameraProblem(const gnomon::Camera& camera) {
    const glm::vec3 view = camera.target - camera.eye;
    if (!(glm::length(view) > 0.0f)) return "eye and target coincide";
    if (!std::isfinite(glm::length(view)))
        return "eye and target are too far apart (their distance overflows float)";
    if (!(glm::length(camera.up) > 0.0f)) return "the up vector is zero";
    const glm::vec3 side = glm::cross(glm::normalize(view), glm::normalize(camera.up));
    if (!(glm::length(side) > 1e-6f)) return "up is parallel to the view direction";
    return {};
}

}  // namespace gnomon::demo
