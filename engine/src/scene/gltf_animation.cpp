#include "scene/gltf_animation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include <glm/geometric.hpp>

#include "scene/gltf_accessor.h"
#include "scene/loader_common.h"

namespace gnomon::engine::detail {

namespace {

std::string animationLabel(const tinygltf::Animation& animation, int index) {
    return animation.name.empty()
               ? "animation " + std::to_string(index)
               : "animation " + std::to_string(index) + " '" + animation.name + "'";
}

const char* propertyName(AnimatedProperty property) {
    switch (property) {
        case AnimatedProperty::kTranslation:
            return "translation";
        case AnimatedProperty::kRotation:
            return "rotation";
        case AnimatedProperty::kScale:
            return "scale";
    }
    return "unknown";
}

std::optional<AnimatedProperty> propertyOf(const std::string& path) {
    if (path == "translation") return AnimatedProperty::kTranslation;
    if (path == "rotation") return AnimatedProperty::kRotation;
    if (path == "scale") return AnimatedProperty::kScale;
    return std::nullopt;
}

Interpolation interpolationOf(const std::string& name) {
    if (name.empty() || name == "LINEAR") return Interpolation::kLinear;  // the glTF default
    if (name == "STEP") return Interpolation::kStep;
    if (name == "CUBICSPLINE") return Interpolation::kCubicSpline;
    throw LoadFailure{"interpolation '" + name + "' is not LINEAR, STEP or CUBICSPLINE"};
}

AccessorView namedView(const tinygltf::Model& model, int index, const char* what) {
    try {
        return viewAccessor(model, index);
    } catch (const LoadFailure& failure) {
        throw LoadFailure{std::string(what) + " " + failure.reason};
    }
}

/// Component c of element i; normalized integers as glTF 2.0 section 3.11 decodes them for
/// rotations (signed: max(c / (2^(n-1) - 1), -1)).
float readComponent(const AccessorView& view, std::size_t i, int c) {
    if (view.data == nullptr) return 0.0f;
    const std::uint8_t* p = view.data + i * view.stride;
    switch (view.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float f;
            std::memcpy(&f, p + 4 * c, sizeof f);
            return f;
        }
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            std::int8_t s;
            std::memcpy(&s, p + c, sizeof s);
            return std::max(s / 127.0f, -1.0f);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return p[c] / 255.0f;
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t s;
            std::memcpy(&s, p + 2 * c, sizeof s);
            return std::max(s / 32767.0f, -1.0f);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t u;
            std::memcpy(&u, p + 2 * c, sizeof u);
            return u / 65535.0f;
        }
        default:
            return 0.0f;
    }
}

std::vector<float> readTimes(const tinygltf::Model& model, int index) {
    const AccessorView view = namedView(model, index, "input");
    const std::string name = "input accessor " + std::to_string(index);
    if (view.components != 1) {
        throw LoadFailure{name + " has type " + accessorTypeName(view.components) +
                          ", expected SCALAR"};
    }
    if (view.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
        throw LoadFailure{name + " has " + componentTypeName(view.componentType) +
                          " components, expected FLOAT"};
    }
    if (view.count == 0) throw LoadFailure{name + " has no keyframes"};
    std::vector<float> times(view.count);
    for (std::size_t i = 0; i < view.count; ++i) {
        const float t = readComponent(view, i, 0);
        if (!std::isfinite(t)) {
            throw LoadFailure{name + ": time " + std::to_string(i) + " is not finite"};
        }
        if (i == 0 && t < 0.0f) {
            throw LoadFailure{name + ": the first time is " + std::to_string(t) +
                              " s, expected >= 0"};
        }
        if (i > 0 && !(t > times[i - 1])) {
            throw LoadFailure{name + ": times are not strictly increasing (time " +
                              std::to_string(i) + " is " + std::to_string(t) + " s, time " +
                              std::to_string(i - 1) + " is " + std::to_string(times[i - 1]) +
                              " s)"};
        }
        times[i] = t;
    }
    return times;
}

AnimationSampler readSampler(const tinygltf::Model& model, const tinygltf::AnimationSampler& source,
                             AnimatedProperty property) {
    AnimationSampler sampler;
    sampler.interpolation = interpolationOf(source.interpolation);
    sampler.times = readTimes(model, source.input);

    const bool rotation = property == AnimatedProperty::kRotation;
    const int components = rotation ? 4 : 3;
    const AccessorView view = namedView(model, source.output, "output");
    const std::string name = "output accessor " + std::to_string(source.output);
    if (view.components != components) {
        throw LoadFailure{name + " has type " + accessorTypeName(view.components) + ", expected " +
                          accessorTypeName(components) + " for " + propertyName(property)};
    }
    const bool isFloat = view.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
    // Rotations may also be normalized integers (glTF 2.0 section 3.11, animation samplers).
    const bool isNormalizedInteger = view.normalized && view.componentType != 0 &&
                                     view.componentType != TINYGLTF_COMPONENT_TYPE_INT &&
                                     view.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT &&
                                     view.componentType != TINYGLTF_COMPONENT_TYPE_DOUBLE &&
                                     !isFloat;
    if (!isFloat && !(rotation && isNormalizedInteger)) {
        throw LoadFailure{
            name + " has " + (view.normalized ? "normalized " : "") +
            componentTypeName(view.componentType) + " components, expected FLOAT" +
            (rotation ? " or normalized BYTE/UNSIGNED_BYTE/SHORT/UNSIGNED_SHORT" : "")};
    }
    const bool cubic = sampler.interpolation == Interpolation::kCubicSpline;
    const std::size_t expected = (cubic ? 3 : 1) * sampler.times.size();
    if (view.count != expected) {
        throw LoadFailure{
            name + " has " + std::to_string(view.count) + " elements, expected " +
            std::to_string(expected) + " (" +
            (cubic ? "in-tangent, value and out-tangent for each of " : "one for each of ") +
            std::to_string(sampler.times.size()) + " keyframes)"};
    }
    sampler.values.resize(expected);
    for (std::size_t i = 0; i < expected; ++i) {
        glm::vec4 v(0.0f);
        for (int c = 0; c < components; ++c) {
            v[c] = readComponent(view, i, c);
            if (!std::isfinite(v[c])) {
                throw LoadFailure{name + ": element " + std::to_string(i) + " is not finite"};
            }
        }
        // Keyframe rotations are unit quaternions; tangents (cubic) are not normalised.
        if (rotation && (!cubic || i % 3 == 1)) {
            const float len = glm::length(v);
            if (!(len > 0.0f)) {
                throw LoadFailure{name + ": rotation " + std::to_string(cubic ? i / 3 : i) +
                                  " is a zero quaternion"};
            }
            if (!cubic) v /= len;
        }
        sampler.values[i] = v;
    }
    return sampler;
}

}  // namespace

void convertAnimations(const tinygltf::Model& model, Scene& scene,
                       std::vector<std::string>& warnings) {
    std::size_t morphChannels = 0, untargeted = 0, unusedSamplers = 0;
    std::map<std::string, std::size_t> otherPaths;
    scene.animations.reserve(model.animations.size());
    for (std::size_t a = 0; a < model.animations.size(); ++a) {
        const tinygltf::Animation& source = model.animations[a];
        const std::string label = animationLabel(source, static_cast<int>(a));
        Animation animation;
        animation.name = source.name;
        std::vector<int> remap(source.samplers.size(), -1);  // file sampler -> ours
        std::set<std::pair<int, AnimatedProperty>> driven;
        for (std::size_t c = 0; c < source.channels.size(); ++c) {
            const tinygltf::AnimationChannel& channel = source.channels[c];
            const std::string where = label + " channel " + std::to_string(c) + ": ";
            const int s = channel.sampler;
            if (s < 0 || static_cast<std::size_t>(s) >= source.samplers.size()) {
                throw LoadFailure{where + "sampler " + std::to_string(s) +
                                  " does not exist (the animation has " +
                                  std::to_string(source.samplers.size()) + " samplers)"};
            }
            const std::optional<AnimatedProperty> property = propertyOf(channel.target_path);
            if (!property) {
                if (channel.target_path == "weights")
                    ++morphChannels;
                else
                    ++otherPaths[channel.target_path];
                continue;
            }
            const int node = channel.target_node;
            if (node < 0) {  // allowed when an extension names the target instead
                ++untargeted;
                continue;
            }
            if (static_cast<std::size_t>(node) >= scene.nodes.size()) {
                throw LoadFailure{where + "target node " + std::to_string(node) +
                                  " does not exist (file has " +
                                  std::to_string(scene.nodes.size()) + " nodes)"};
            }
            if (!driven.insert({node, *property}).second) {
                throw LoadFailure{where + "node " + std::to_string(node) + "'s " +
                                  propertyName(*property) +
                                  " is already driven by another channel of this animation"};
            }
            const std::string samplerWhere = where + "sampler " + std::to_string(s) + ": ";
            if (remap[s] < 0) {
                try {
                    animation.samplers.push_back(readSampler(model, source.samplers[s], *property));
                } catch (const LoadFailure& failure) {
                    throw LoadFailure{samplerWhere + failure.reason};
                }
                remap[s] = static_cast<int>(animation.samplers.size()) - 1;
            } else {
                // A shared sampler was read for the first channel's property: its values must
                // have the shape this one needs (VEC4 for rotation, VEC3 otherwise).
                const bool wasRotation =
                    std::any_of(animation.channels.begin(), animation.channels.end(),
                                [&](const AnimationChannel& other) {
                                    return other.sampler == remap[s] &&
                                           other.property == AnimatedProperty::kRotation;
                                });
                if (wasRotation != (*property == AnimatedProperty::kRotation)) {
                    throw LoadFailure{
                        samplerWhere + "drives both rotation and " +
                        (wasRotation ? propertyName(*property) : "translation/scale") +
                        ", which need different output types"};
                }
            }
            animation.channels.push_back({remap[s], node, *property});
        }
        unusedSamplers += static_cast<std::size_t>(std::count(remap.begin(), remap.end(), -1));
        scene.animations.push_back(std::move(animation));
    }

    if (morphChannels > 0) {
        warnings.push_back("skipped " + std::to_string(morphChannels) +
                           " animation channels that drive morph target weights (not supported)");
    }
    for (const auto& [path, count] : otherPaths) {
        warnings.push_back("skipped " + std::to_string(count) +
                           " animation channels with unsupported target path '" + path + "'");
    }
    if (untargeted > 0) {
        warnings.push_back("skipped " + std::to_string(untargeted) +
                           " animation channels without a target node");
    }
    if (unusedSamplers > 0) {
        warnings.push_back("ignored " + std::to_string(unusedSamplers) +
                           " animation samplers that no kept channel uses");
    }
}

}  // namespace gnomon::engine::detail
