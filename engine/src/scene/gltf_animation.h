#pragma once
// glTF animations for the loader: every channel and the sampler it uses, checked before any
// keyframe is read.

#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "gnomon/engine/scene.h"

namespace gnomon::engine::detail {

/// model.animations -> scene.animations (after the nodes are converted). Channels that drive
/// translation, rotation or scale are kept; channels on morph target weights or on other paths,
/// and channels without a target node, are skipped and counted in `warnings`, as are samplers
/// no channel uses. Throws LoadFailure naming the animation, channel and sampler for a broken
/// one: a missing sampler or node, an unknown interpolation, times that are not finite, not
/// >= 0 or not strictly increasing, an output of the wrong type or element count, two channels
/// driving the same property of the same node.
void convertAnimations(const tinygltf::Model& model, Scene& scene,
                       std::vector<std::string>& warnings);

}  // namespace gnomon::engine::detail
