#pragma once
// The walkthrough's lights: two flickering torches (sphere area lights: soft shadows with
// --shadows soft, the hard shadow of their centre otherwise), a swaying lamp (spot) and the
// sun (directional) circling high above. Every value is a function of time only, so a
// headless run is the same frame for frame.

#include <string>
#include <vector>

#include "gnomon/light.h"

namespace gnomon::walkthrough {

enum class RigLightKind { kTorch, kLamp, kSun };

struct RigLight {
    std::string name;
    RigLightKind kind = RigLightKind::kTorch;
    gnomon::Light base;     ///< at rest
    gnomon::Light current;  ///< after animate()
    bool enabled = true;
    float phase = 0.0f;  ///< decorrelates the torches' flicker
};

class LightRig {
public:
    /// The courtyard's four lights (see light_rig.cpp for where and why).
    static LightRig courtyard();

    /// Sets every light's `current` for time `seconds`.
    void animate(double seconds);
    /// The enabled lights' current values, in list order (what the module traces).
    const std::vector<gnomon::Light>& enabledLights();
    /// The index in lights() of each of enabledLights(), after that call.
    const std::vector<std::size_t>& enabledIndices() const { return enabledIndex_; }

    /// The torches' flame movement (kFlameMovement metres at 1) is multiplied by this: a scene
    /// loaded while running moves the rig into its own size (scene_switch.h).
    void setFlameScale(float scale) { flameScale_ = scale; }
    float flameScale() const { return flameScale_; }

    std::vector<RigLight>& lights() { return lights_; }
    const std::vector<RigLight>& lights() const { return lights_; }

    static constexpr double kSunPeriod = 120.0;  ///< seconds per circle of the main light
    static constexpr float kSunRadius = 14.0f;   ///< metres from the courtyard's vertical axis
    static constexpr float kSunHeight = 30.0f;
    static constexpr float kTorchRadius = 0.15f;    ///< metres: the flame and its bowl
    static constexpr float kFlameMovement = 0.03f;  ///< metres each way

private:
    std::vector<RigLight> lights_;
    float flameScale_ = 1.0f;
    std::vector<gnomon::Light> enabled_;
    std::vector<std::size_t> enabledIndex_;
};

const char* kindName(RigLightKind kind);

}  // namespace gnomon::walkthrough
