#include "grid/receiver_bounds.h"

#include <glm/common.hpp>

namespace gnomon::detail {
namespace {
// The clip runs in float on camera-relative coordinates; the box grows by this much relative
// to its size and to the coordinates' magnitude, far above the clip's rounding (a few ulps),
// so no hit point computed from barycentrics can fall outside it.
constexpr float kGrowth = 1e-4f;
}  // namespace

void ReceiverBounds::build(const EyeGrid& eyeGrid, const EyeView& view) {
    box_ = eyeGrid.listedBox();
    if (box_.empty()) return;
    const glm::vec3 grow =
        kGrowth * (box_.max - box_.min + glm::max(glm::abs(box_.min), glm::abs(box_.max)) +
                   glm::abs(view.eye));
    box_.min -= grow;
    box_.max += grow;
}

}  // namespace gnomon::detail
