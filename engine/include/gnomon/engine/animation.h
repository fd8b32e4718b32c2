#pragma once
// glTF 2.0 node animations (section 3.11): keyframe samplers that drive node translation,
// rotation and scale, sampled at a time in seconds and written into the scene's nodes.

#include <cstddef>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace gnomon::engine {

struct Scene;

/// glTF sampler interpolation (section 3.11.3 and Appendix C).
enum class Interpolation {
    kLinear,       ///< lerp; rotations: spherical, along the shorter arc
    kStep,         ///< the value of the keyframe at or before t
    kCubicSpline,  ///< cubic Hermite with per-keyframe in- and out-tangents
};

/// The node property a channel drives.
enum class AnimatedProperty { kTranslation, kRotation, kScale };

/// Keyframes of one property. Invariants (the glTF loader checks them; hand-built samplers must
/// keep them, or sampling returns the zero vector): `times` is non-empty, finite and strictly
/// increasing; `values` has one element per keyframe (kLinear, kStep) or three (kCubicSpline:
/// in-tangent, value, out-tangent, in glTF's order). A value is x, y, z (w unused) for
/// translation and scale, and the quaternion x, y, z, w (glTF's order) for rotation.
struct AnimationSampler {
    std::vector<float> times;  ///< seconds
    std::vector<glm::vec4> values;
    Interpolation interpolation = Interpolation::kLinear;
};

struct AnimationChannel {
    int sampler = -1;  ///< index into Animation::samplers
    int node = -1;     ///< index into Scene::nodes
    AnimatedProperty property = AnimatedProperty::kTranslation;
};

struct Animation {
    std::string name;
    std::vector<AnimationSampler> samplers;
    std::vector<AnimationChannel> channels;
    /// Seconds: the latest last-keyframe time of its samplers (0 for none), one loop's length.
    float duration() const;
};

/// The sampler's translation or scale at time t (seconds). Before the first keyframe and
/// after the last the end value holds. kCubicSpline follows glTF 2.0 Appendix C: the
/// tangents are scaled by the keyframe interval t[k+1] - t[k].
glm::vec3 sampleVec3(const AnimationSampler& sampler, float t);

/// The sampler's rotation at time t, a unit quaternion: kLinear slerps along the shorter arc
/// (q and -q are the same rotation), kCubicSpline normalises the interpolated value.
glm::quat sampleRotation(const AnimationSampler& sampler, float t);

/// How scene time maps to an animation's time.
enum class AnimationWrap {
    kClamp,  ///< t = seconds: the first pose before 0, the last after the duration
    kLoop,   ///< t = seconds wrapped into [0, duration)
};

/// The animation's own time for scene time `seconds`.
float animationTime(const Animation& animation, double seconds, AnimationWrap wrap);

/// Poses every channel target of `animation` at `seconds`; properties no channel drives keep
/// their values. Channels whose node or sampler does not exist, or whose sampler breaks the
/// invariants above, are skipped (the loader never makes them). Allocation-free.
void applyAnimation(const Animation& animation, double seconds, AnimationWrap wrap, Scene& scene);

/// applyAnimation for every animation in scene.animations, each looping (or clamping) on its
/// own duration, in order (a later animation wins where two drive the same property).
void applyAnimations(Scene& scene, double seconds, AnimationWrap wrap = AnimationWrap::kLoop);

}  // namespace gnomon::engine
