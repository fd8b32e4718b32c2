#pragma once
// The parts of the file beyond meshes and nodes: materials with their textures (PNG images in
// the binary chunk), skins and animations.

#include "courtyard_scene.h"
#include "model_builder.h"

namespace gnomon::courtyard {

/// scene.materials (or, if there are none, one white vertex-colour material), scene.images as
/// PNG in buffer views, one texture per image, all sampled by one REPEAT / LINEAR sampler.
void writeMaterials(ModelBuilder& builder, const CourtyardScene& scene);

/// scene.skins (inverse bind matrices as a MAT4 accessor) and scene.animations (one sampler
/// per channel, LINEAR; inputs with min/max as glTF requires).
void writeSkinsAndAnimations(ModelBuilder& builder, const CourtyardScene& scene);

}  // namespace gnomon::courtyard
