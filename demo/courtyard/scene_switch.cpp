#include "scene_switch.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "gnomon/engine/scene_loader.h"
#include "scene_defaults.h"

namespace gnomon::walkthrough {

SceneLoadAttempt prepareScene(const std::filesystem::path& path, float fovYDegrees,
                              std::uint32_t width, std::uint32_t height) {
    SceneLoadAttempt attempt;
    attempt.path = path.string();
    if (path.empty()) {
        attempt.error = "no scene file given";
        return attempt;
    }
    engine::LoadResult loaded = engine::loadScene(path);
    attempt.warnings = std::move(loaded.warnings);
    if (!loaded.ok) {
        attempt.error = loaded.error;
        return attempt;
    }
    const std::size_t triangles = loaded.scene.instancedTriangleCount();
    if (triangles == 0) {
        // gnomon-render's line: the loader's warnings usually say why nothing was left.
        attempt.error = path.string() + ": the scene has no triangles to render";
        if (!attempt.warnings.empty()) {
            attempt.error += " (" + std::to_string(attempt.warnings.size()) +
                             " loader warning(s), first: " + attempt.warnings.front() + ")";
        }
        return attempt;
    }
    const engine::Bounds bounds = loaded.scene.worldBounds();
    const glm::vec3 extent = bounds.extent();
    if (bounds.empty || !std::isfinite(extent.x) || !std::isfinite(extent.y) ||
        !std::isfinite(extent.z)) {
        attempt.error = path.string() + ": the scene's bounds are not finite";
        return attempt;
    }

    PreparedScene prepared;
    prepared.scene = std::make_unique<engine::Scene>(std::move(loaded.scene));
    prepared.name = path.filename().string();
    prepared.bounds = bounds;
    prepared.triangles = triangles;
    gnomon::Camera camera;
    if (demo::sceneCamera(*prepared.scene, camera) && demo::cameraProblem(camera).empty()) {
        prepared.viewSource = "the scene's camera";
    } else {
        camera = demo::boundsCamera(bounds, fovYDegrees, width == 0 ? 16 : width,
                                    height == 0 ? 9 : height);
        prepared.viewSource = "a view of its bounds";
    }
    prepared.view = camera;
    attempt.scene = std::move(prepared);
    return attempt;
}

RigPlacement placementBetween(const engine::Bounds& from, const engine::Bounds& to) {
    RigPlacement placement;
    if (from.empty || to.empty) return placement;  // nothing to measure against: leave the rig
    placement.from = from.center();
    placement.to = to.center();
    const float before = glm::length(from.extent());
    const float after = glm::length(to.extent());
    // A flat or point-like scene has a zero diagonal: keep the size rather than collapse it.
    if (before > 0.0f && after > 0.0f && std::isfinite(after / before))
        placement.scale = after / before;
    return placement;
}

gnomon::Light placeLight(const gnomon::Light& light, const RigPlacement& p) {
    gnomon::Light placed = light;
    placed.position = p.to + p.scale * (light.position - p.from);
    placed.range = light.range * p.scale;
    placed.radius = light.radius * p.scale;
    placed.edgeU = light.edgeU * p.scale;
    placed.edgeV = light.edgeV * p.scale;
    return placed;
}

void placeRig(LightRig& rig, const RigPlacement& placement) {
    for (RigLight& light : rig.lights()) {
        light.base = placeLight(light.base, placement);
        light.current = placeLight(light.current, placement);
    }
    rig.setFlameScale(rig.flameScale() * placement.scale);
}

}  // namespace gnomon::walkthrough
