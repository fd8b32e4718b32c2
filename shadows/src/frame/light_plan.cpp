#include "frame/light_plan.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "grid/spot_cone.h"

namespace gnomon::detail {

bool reachesNothing(const Light& light, const Box& box) {
    if (box.empty()) return true;
    if (light.type == LightType::kDirectional) return false;
    const glm::vec3 nearest = glm::clamp(light.position, box.min, box.max);
    if (light.range > 0.0f && glm::length(nearest - light.position) > light.range) return true;
    if (light.type != LightType::kSpot) return false;
    // The box's bounding sphere against the cone: it is outside when the angle from the axis
    // to the sphere's centre exceeds the half angle plus the angle the sphere subtends.
    const SpotCone cone = spotCone(light);
    // Entirely behind the light: the cone (never wider than 170 degrees) holds only points in
    // front of it (SpotCone::contains asks axis . q > 0).
    bool behind = true;
    for (int k = 0; k < 8 && behind; ++k) {
        const glm::vec3 corner((k & 1) ? box.max.x : box.min.x, (k & 2) ? box.max.y : box.min.y,
                               (k & 4) ? box.max.z : box.min.z);
        behind = glm::dot(corner - light.position, cone.axis) <= 0.0f;
    }
    if (behind) return true;
    const glm::vec3 c = 0.5f * (box.min + box.max) - light.position;
    const float r = 0.5f * glm::length(box.max - box.min);
    const float d = glm::length(c);
    if (!(d > r * 1.001f)) return false;  // the light is in or at the sphere
    const float phi = std::acos(std::clamp(glm::dot(c, cone.axis) / d, -1.0f, 1.0f));
    const float half = std::acos(std::clamp(cone.cosHalfAngle, -1.0f, 1.0f));
    // A margin of 1e-3 rad keeps float rounding of the angles on the safe side.
    return phi > half + std::asin(std::min(1.0f, r / d)) + 1e-3f;
}

void planLights(std::span<const Light> lights, const Box& receivers, bool shadows,
                std::uint32_t budget, std::vector<LightPlan>& plans,
                std::vector<std::uint32_t>& order) {
    plans.resize(lights.size());
    order.clear();
    for (std::size_t i = 0; i < lights.size(); ++i) {
        plans[i] = {};
        if (reachesNothing(lights[i], receivers))
            plans[i].cost = LightCost::kCulled;
        else
            order.push_back(std::uint32_t(i));
    }
    auto brightness = [&](std::uint32_t i) {
        const glm::vec3& c = lights[i].color;
        return std::max(c.r, std::max(c.g, c.b));
    };
    // Insertion sort: stable, and unlike std::stable_sort it never allocates (steady-state
    // frames allocate nothing); light counts are small.
    for (std::size_t k = 1; k < order.size(); ++k) {
        const std::uint32_t x = order[k];
        std::size_t j = k;
        for (; j > 0 && brightness(order[j - 1]) < brightness(x); --j)
            order[j] = order[j - 1];
        order[j] = x;
    }
    for (std::size_t k = 0; k < order.size(); ++k) {
        const bool traced = shadows && (budget == 0 || k < budget);
        plans[order[k]].cost = traced ? LightCost::kTraced : LightCost::kUnshadowed;
    }
}

}  // namespace gnomon::detail
