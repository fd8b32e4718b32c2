#pragma once
// Props that move, so every frame's grids are built over moving geometry: the balls on the
// pedestals and the dais float up and down, the fountain's finial spins and bobs, the top crate
// turns. Applied through FrameLoop::onUpdate, from time alone. A prop the scene's own glTF
// animations already drive is left to them (the asset's motion wins over the demo's).

#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "gnomon/engine/scene.h"

namespace gnomon::walkthrough {

struct PropMotion {
    std::string node;                   ///< node name in the scene
    float bobHeight = 0.0f;             ///< metres: rises from rest to this height and back
    float bobPeriod = 1.0f;             ///< seconds
    float bobPhase = 0.0f;              ///< radians
    float spinDegreesPerSecond = 0.0f;  ///< about the node's local +Y
};

/// The motions of the default courtyard (node names of assets/courtyard.glb).
std::vector<PropMotion> courtyardMotions();

class PropAnimator {
public:
    /// Finds each motion's node by name; motions whose node is missing are skipped and named
    /// in missing() (a scene other than the courtyard simply has fewer moving props), motions
    /// whose node a channel of scene.animations drives are skipped and named in superseded().
    PropAnimator(const engine::Scene& scene, std::vector<PropMotion> motions);

    /// Poses the found nodes for time `seconds` (rest pose plus motion).
    void apply(engine::Scene& scene, double seconds) const;

    std::size_t animatedCount() const { return bound_.size(); }
    const std::vector<std::string>& missing() const { return missing_; }
    const std::vector<std::string>& superseded() const { return superseded_; }

private:
    struct Bound {
        PropMotion motion;
        int node;
        glm::vec3 restTranslation;
        glm::quat restRotation;
    };
    std::vector<Bound> bound_;
    std::vector<std::string> missing_, superseded_;
};

}  // namespace gnomon::walkthrough
