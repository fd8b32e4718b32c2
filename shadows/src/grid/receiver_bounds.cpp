#include "grid/receiver_bounds.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

namespace gnomon::detail {
namespace {
// The clip runs in float on camera-relative coordinates; the box grows by this much relative
// to its size and to the coordinates' magnitude, far above the clip's rounding (a few ulps),
// so no hit point computed from barycentrics can fall outside it.
constexpr float kGrowth = 1e-4f;
constexpr float kBlockerGrowth = 1e-4f;  // blockerBounds: 28 x a ray start's offset

float maxAbs(const glm::vec3& v) {
    return std::max(std::fabs(v.x), std::max(std::fabs(v.y), std::fabs(v.z)));
}
}  // namespace

void ReceiverBounds::build(const EyeGrid& eyeGrid, const EyeView& view) {
    box_ = eyeGrid.listedBox();
    // The listed triangles' scale is camera-relative: with the eye's own coordinates it bounds
    // their world coordinates.
    scale_ = eyeGrid.listedScale() + maxAbs(view.eye);
    if (box_.empty()) return;
    const glm::vec3 grow =
        kGrowth * (box_.max - box_.min + glm::max(glm::abs(box_.min), glm::abs(box_.max)) +
                   glm::abs(view.eye));
    box_.min -= grow;
    box_.max += grow;
}

Box blockerBounds(const Box& receivers, float scale, const glm::vec3& light) {
    if (receivers.empty()) return receivers;
    Box b = receivers;
    b.extend(light);
    const float size = std::max(scale, std::max(maxAbs(receivers.min), maxAbs(receivers.max)));
    const float grow = kBlockerGrowth * (size + maxAbs(light));
    b.min -= glm::vec3(grow);
    b.max += glm::vec3(grow);
    return b;
}

}  // namespace gnomon::detail
