#pragma once
// What a frame does for each light (issue 4, many lights): trace its shadows through its
// grid, shade it without shadows (over the frame's light budget), or nothing at all because
// its volume (range, cone) reaches no visible receiver. Culling is exact: a culled light would
// have lit no visible pixel.

#include <cstdint>
#include <span>
#include <vector>

#include "gnomon/light.h"
#include "grid/receiver_bounds.h"

namespace gnomon::detail {

enum class LightCost : std::uint8_t {
    kTraced,      ///< hard shadows through the light's grid
    kUnshadowed,  ///< lit wherever it faces and reaches (over budget, or shadows off)
    kCulled,      ///< reaches no visible receiver: every mask value is "shadowed"
};

struct LightPlan {
    LightCost cost = LightCost::kTraced;
    std::uint32_t grid = 0;  ///< index into the frame's grids of the light's kind
    /// Soft shadows through the light's 3D grid (frame/soft_frame.h); grid indexes those.
    bool soft = false;
};

/// True when no point of `box` is lit by `light` whatever the occluders (outside its range or
/// its cone). Conservative: false when unsure.
bool reachesNothing(const Light& light, const Box& box);

/// Plans every light: culled when it reaches nothing, then the `budget` brightest of the rest
/// (the largest colour component; ties in light order) traced when `shadows` is on, the others
/// unshadowed. budget 0: no limit. `order` is scratch, reused across frames.
void planLights(std::span<const Light> lights, const Box& receivers, bool shadows,
                std::uint32_t budget, std::vector<LightPlan>& plans,
                std::vector<std::uint32_t>& order);

}  // namespace gnomon::detail
