#include "gnomon/engine/animation.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "gnomon/engine/scene.h"

namespace gnomon::engine {

namespace {

bool isWellFormed(const AnimationSampler& s) {
    const std::size_t keys = s.times.size();
    const std::size_t perKey = s.interpolation == Interpolation::kCubicSpline ? 3 : 1;
    return keys > 0 && s.values.size() == perKey * keys;
}

/// The value (not a tangent) of keyframe k.
glm::vec4 keyValue(const AnimationSampler& s, std::size_t k) {
    return s.interpolation == Interpolation::kCubicSpline ? s.values[3 * k + 1] : s.values[k];
}

/// Where t falls: keyframe k and the fraction u in [0, 1) towards keyframe k + 1, or `held`
/// with k the first or last keyframe when t is outside the keyframes (or NaN: the first).
struct Position {
    std::size_t k = 0;
    float u = 0.0f;
    bool held = true;
};

Position locate(const std::vector<float>& times, float t) {
    if (!(t > times.front())) return {0, 0.0f, true};
    if (t >= times.back()) return {times.size() - 1, 0.0f, true};
    // times[k] <= t < times[k + 1]; the checks above make both neighbours exist.
    const std::size_t k =
        static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) -
        1;
    const float u = (t - times[k]) / (times[k + 1] - times[k]);
    return {k, std::clamp(u, 0.0f, 1.0f), false};
}

/// glTF 2.0 Appendix C: with td = t[k+1] - t[k] and u in [0, 1],
///   p(u) = (2u^3 - 3u^2 + 1) v_k + td (u^3 - 2u^2 + u) b_k + (-2u^3 + 3u^2) v_k+1
///          + td (u^3 - u^2) a_k+1,
/// b_k the out-tangent of keyframe k and a_k+1 the in-tangent of keyframe k + 1.
glm::vec4 hermite(const AnimationSampler& s, std::size_t k, float u) {
    const float td = s.times[k + 1] - s.times[k];
    const glm::vec4& v0 = s.values[3 * k + 1];
    const glm::vec4& b0 = s.values[3 * k + 2];
    const glm::vec4& a1 = s.values[3 * k + 3];
    const glm::vec4& v1 = s.values[3 * k + 4];
    const float u2 = u * u, u3 = u2 * u;
    return (2.0f * u3 - 3.0f * u2 + 1.0f) * v0 + td * (u3 - 2.0f * u2 + u) * b0 +
           (-2.0f * u3 + 3.0f * u2) * v1 + td * (u3 - u2) * a1;
}

glm::vec4 sampleRaw(const AnimationSampler& s, float t) {
    const Position p = locate(s.times, t);
    if (p.held || s.interpolation == Interpolation::kStep) return keyValue(s, p.k);
    if (s.interpolation == Interpolation::kCubicSpline) return hermite(s, p.k, p.u);
    return glm::mix(s.values[p.k], s.values[p.k + 1], p.u);
}

/// x, y, z, w (glTF) -> unit glm::quat; a zero or non-finite vector becomes the identity.
glm::quat unitQuat(const glm::vec4& v) {
    const float len = glm::length(v);
    if (!(len > 0.0f) || !std::isfinite(len)) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    const glm::vec4 n = v / len;
    return glm::quat(n.w, n.x, n.y, n.z);
}

glm::quat slerpShorter(glm::quat a, glm::quat b, float u) {
    float cosAngle = glm::dot(a, b);
    if (cosAngle < 0.0f) {  // -b is the same rotation, an arc shorter than half a turn away
        b = -b;
        cosAngle = -cosAngle;
    }
    // Nearly equal: sin(angle) -> 0 makes the slerp weights ill-conditioned; the chord and the
    // arc agree to float precision there, so lerp and renormalise.
    constexpr float kNearlyParallel = 0.9995f;
    glm::quat q;
    if (cosAngle > kNearlyParallel) {
        q = a * (1.0f - u) + b * u;
    } else {
        const float angle = std::acos(cosAngle);
        const float sinAngle = std::sin(angle);
        q = a * (std::sin((1.0f - u) * angle) / sinAngle) + b * (std::sin(u * angle) / sinAngle);
    }
    return glm::normalize(q);
}

}  // namespace

float Animation::duration() const {
    float end = 0.0f;
    for (const AnimationSampler& s : samplers) {
        if (!s.times.empty()) end = std::max(end, s.times.back());
    }
    return end;
}

glm::vec3 sampleVec3(const AnimationSampler& sampler, float t) {
    if (!isWellFormed(sampler)) return glm::vec3(0.0f);
    return glm::vec3(sampleRaw(sampler, t));
}

glm::quat sampleRotation(const AnimationSampler& sampler, float t) {
    if (!isWellFormed(sampler)) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    if (sampler.interpolation != Interpolation::kLinear) return unitQuat(sampleRaw(sampler, t));
    const Position p = locate(sampler.times, t);
    if (p.held) return unitQuat(sampler.values[p.k]);
    return slerpShorter(unitQuat(sampler.values[p.k]), unitQuat(sampler.values[p.k + 1]), p.u);
}

float animationTime(const Animation& animation, double seconds, AnimationWrap wrap) {
    if (wrap == AnimationWrap::kClamp) return static_cast<float>(seconds);
    const double length = animation.duration();
    if (!(length > 0.0) || !std::isfinite(seconds)) return 0.0f;
    double t = std::fmod(seconds, length);
    if (t < 0.0) t += length;
    return static_cast<float>(t);
}

void applyAnimation(const Animation& animation, double seconds, AnimationWrap wrap, Scene& scene) {
    const float t = animationTime(animation, seconds, wrap);
    for (const AnimationChannel& channel : animation.channels) {
        if (channel.sampler < 0 ||
            static_cast<std::size_t>(channel.sampler) >= animation.samplers.size() ||
            channel.node < 0 || static_cast<std::size_t>(channel.node) >= scene.nodes.size()) {
            continue;
        }
        const AnimationSampler& sampler = animation.samplers[channel.sampler];
        if (!isWellFormed(sampler)) continue;  // keep the pose rather than write a zero scale
        Node& node = scene.nodes[channel.node];
        switch (channel.property) {
            case AnimatedProperty::kTranslation:
                node.translation = sampleVec3(sampler, t);
                break;
            case AnimatedProperty::kRotation:
                node.rotation = sampleRotation(sampler, t);
                break;
            case AnimatedProperty::kScale:
                node.scale = sampleVec3(sampler, t);
                break;
        }
    }
}

void applyAnimations(Scene& scene, double seconds, AnimationWrap wrap) {
    for (const Animation& animation : scene.animations)
        applyAnimation(animation, seconds, wrap, scene);
}

}  // namespace gnomon::engine
