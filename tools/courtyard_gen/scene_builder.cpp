#include "scene_builder.h"

#include <utility>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "rng.h"

namespace gnomon::courtyard {
namespace {

constexpr double kColorVariation = 0.06;

}  // namespace

glm::dquat yaw(double degrees) {
    return glm::angleAxis(glm::radians(degrees), glm::dvec3(0.0, 1.0, 0.0));
}

int SceneBuilder::mesh(const std::string& name, const Solid& solid, const glm::vec3& color) {
    return mesh(makeRenderMesh(name, solid, color, kColorVariation,
                               mix64(seed_ ^ mix64(scene_.meshes.size()))));
}

int SceneBuilder::mesh(RenderMesh mesh) {
    scene_.meshes.push_back(std::move(mesh));
    return static_cast<int>(scene_.meshes.size()) - 1;
}

int SceneBuilder::node(const std::string& name, int parent, const glm::dvec3& translation,
                       double yawDegrees, int mesh) {
    SceneNode n;
    n.name = name;
    n.translation = translation;
    n.rotation = yaw(yawDegrees);
    n.mesh = mesh;
    return addNode(scene_, std::move(n), parent);
}

void SceneBuilder::camera(const std::string& name, int parent, const glm::dvec3& eye,
                          const glm::dvec3& target, double yfovDegrees) {
    const glm::dvec3 forward = glm::normalize(target - eye);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0.0, 1.0, 0.0)));
    const glm::dvec3 up = glm::cross(right, forward);
    const glm::dmat3 basis(right, up, -forward);
    SceneCamera cam;
    cam.name = name;
    cam.yfovRadians = glm::radians(yfovDegrees);
    scene_.cameras.push_back(cam);
    const int id = node(name, parent, eye);
    scene_.nodes[id].rotation = glm::normalize(glm::quat_cast(basis));
    scene_.nodes[id].camera = static_cast<int>(scene_.cameras.size()) - 1;
}

std::uint64_t SceneBuilder::seedFor(std::uint64_t salt) const {
    return mix64(seed_ ^ mix64(salt));
}

}  // namespace gnomon::courtyard
