#pragma once
// Adding meshes and nodes to a CourtyardScene: what every part of the layout uses.

#include <cstdint>
#include <string>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "courtyard_scene.h"
#include "solid.h"

namespace gnomon::courtyard {

/// Rotation about +Y by `degrees`.
glm::dquat yaw(double degrees);

class SceneBuilder {
public:
    SceneBuilder(CourtyardScene& scene, std::uint64_t seed) : scene_(scene), seed_(seed) {}

    /// A closed mesh, flat-shaded from `solid`, with ±6% colour noise seeded by its index.
    int mesh(const std::string& name, const Solid& solid, const glm::vec3& color);
    /// A finished mesh (open surfaces, skinned meshes); returns its index.
    int mesh(RenderMesh mesh);

    /// A node under `parent` (-1: a scene root), turned by `yawDegrees` about +Y.
    int node(const std::string& name, int parent, const glm::dvec3& translation,
             double yawDegrees = 0.0, int mesh = -1);

    /// A camera node at `eye` looking at `target` (glTF cameras look down local -Z, +Y up).
    void camera(const std::string& name, int parent, const glm::dvec3& eye,
                const glm::dvec3& target, double yfovDegrees);

    CourtyardScene& scene() { return scene_; }
    /// A seed for one named part, independent of how many meshes exist.
    std::uint64_t seedFor(std::uint64_t salt) const;

private:
    CourtyardScene& scene_;
    std::uint64_t seed_;
};

}  // namespace gnomon::courtyard
