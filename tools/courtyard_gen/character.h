#pragma once
// The walker: a low-poly figure of rigid closed segments, skinned (glTF skin: joint nodes,
// inverse bind matrices, JOINTS_0 / WEIGHTS_0) and animated by a looping walk.

#include <cstdint>

#include <glm/vec3.hpp>

#include "scene_builder.h"

namespace gnomon::courtyard {

/// Seconds for one lap of the walk (the "walk" animation's duration).
inline constexpr double kWalkLapSeconds = 24.0;

/// Adds the walker's joints under `parent` (whose world transform must be the identity), its
/// mesh node as a scene root (glTF: a skinned mesh's own node transform is unused; at the
/// identity, viewers without skinning show the bind pose in place), skin 0 and the animation
/// "walk": the root joint travels a circle of `radius` about `centre` on y = 0 anticlockwise
/// seen from above, facing along it (+Z is the figure's front), while hips, legs and arms swing
/// through a whole number of gait cycles per lap. LINEAR interpolation throughout; the last
/// keyframe equals the first, so the animation loops seamlessly. Returns the mesh node.
int addWalker(SceneBuilder& b, int parent, const glm::dvec3& centre, double radius);

}  // namespace gnomon::courtyard
