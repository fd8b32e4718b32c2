#pragma once
// Writing the courtyard as binary glTF 2.0 (.glb) through tinygltf.

#include <string>

#include "courtyard_scene.h"

namespace gnomon::courtyard {

/// One buffer (the GLB binary chunk); per mesh one triangle primitive with POSITION (with
/// min/max), NORMAL, COLOR_0 (float VEC3, linear) and UNSIGNED_INT indices, TEXCOORD_0 (float)
/// where the mesh has uvs, JOINTS_0 (UNSIGNED_BYTE) and WEIGHTS_0 (float) where it is skinned;
/// the scene's materials (non-metallic, white or tinted factors, so viewers show the vertex
/// colours), its images as PNG in buffer views, skins and LINEAR animations. Returns an empty
/// string on success, else one line naming the file and the reason.
std::string writeGlb(const CourtyardScene& scene, const std::string& path);

}  // namespace gnomon::courtyard
