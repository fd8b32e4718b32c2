#pragma once
// The walkthrough's lights: two flickering torches, a swaying lamp (spot) and a main light
// circling high above, standing in for the sun until directional lights exist. Every value is
// a function of time only, so a headless run is the same frame for frame.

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

    std::vector<RigLight>& lights() { return lights_; }
    const std::vector<RigLight>& lights() const { return lights_; }

    static constexpr double kSunPeriod = 120.0;  ///< seconds per circle of the main light
    static constexpr float kSunRadius = 14.0f;   ///< metres from the courtyard's vertical axis
    static constexpr float kSunHeight = 30.0f;

private:
    std::vector<RigLight> lights_;
    std::vector<gnomon::Light> enabled_;
};

const char* kindName(RigLightKind kind);

}  // namespace gnomon::walkthrough
