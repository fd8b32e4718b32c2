#include "prop_animation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gnomon::walkthrough {

std::vector<PropMotion> courtyardMotions() {
    // Bob heights keep each ball clear of what it rests on (it only ever rises from rest).
    return {
        {"ball_0", 0.45f, 4.0f, 0.0f, 0.0f},    {"ball_1", 0.45f, 4.6f, 1.3f, 0.0f},
        {"ball_2", 0.45f, 5.2f, 2.6f, 0.0f},    {"ball_3", 0.45f, 5.8f, 3.9f, 0.0f},
        {"dais_ball", 0.6f, 7.0f, 0.0f, 25.0f}, {"fountain_finial", 0.25f, 3.0f, 0.5f, 90.0f},
        {"crate_2", 0.0f, 1.0f, 0.0f, 20.0f},
    };
}

PropAnimator::PropAnimator(const engine::Scene& scene, std::vector<PropMotion> motions) {
    for (PropMotion& motion : motions) {
        int found = -1;
        for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
            if (scene.nodes[i].name == motion.node) {
                found = static_cast<int>(i);
                break;
            }
        }
        if (found < 0) {
            missing_.push_back(motion.node);
            continue;
        }
        const bool animated = std::any_of(
            scene.animations.begin(), scene.animations.end(), [&](const engine::Animation& a) {
                return std::any_of(
                    a.channels.begin(), a.channels.end(),
                    [&](const engine::AnimationChannel& c) { return c.node == found; });
            });
        if (animated) {
            superseded_.push_back(motion.node);
            continue;
        }
        const engine::Node& node = scene.nodes[static_cast<std::size_t>(found)];
        bound_.push_back({std::move(motion), found, node.translation, node.rotation});
    }
}

void PropAnimator::apply(engine::Scene& scene, double seconds) const {
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    for (const Bound& b : bound_) {
        engine::Node& node = scene.nodes[static_cast<std::size_t>(b.node)];
        const double wave = std::cos(kTwoPi * seconds / b.motion.bobPeriod + b.motion.bobPhase);
        const float rise = b.motion.bobHeight * 0.5f * static_cast<float>(1.0 - wave);
        node.translation = b.restTranslation + glm::vec3(0.0f, rise, 0.0f);
        const double turns = b.motion.spinDegreesPerSecond * seconds / 360.0;
        const float angle = static_cast<float>(kTwoPi * (turns - std::floor(turns)));
        node.rotation = b.restRotation * glm::angleAxis(angle, glm::vec3(0.0f, 1.0f, 0.0f));
    }
}

}  // namespace gnomon::walkthrough
