#pragma once
// Writing the courtyard as binary glTF 2.0 (.glb) through tinygltf.

#include <string>

#include "courtyard_scene.h"

namespace gnomon::courtyard {

/// One buffer (the GLB binary chunk); per mesh one triangle primitive with POSITION (with
/// min/max), NORMAL, COLOR_0 (float VEC3, linear) and UNSIGNED_INT indices, and a shared
/// non-metallic white material so that viewers show the vertex colours. Returns an empty string
/// on success, else one line naming the file and the reason.
std::string writeGlb(const CourtyardScene& scene, const std::string& path);

}  // namespace gnomon::courtyard
