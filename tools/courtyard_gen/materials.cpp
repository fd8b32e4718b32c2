#include "materials.h"

#include "leaf_texture.h"

namespace gnomon::courtyard {

void addMaterials(CourtyardScene& scene, std::uint64_t seed) {
    scene.images = {makeLeafTexture(256, seed)};
    SceneMaterial solid;
    solid.name = "vertex_colour";
    SceneMaterial leaves;
    leaves.name = "leaves";
    leaves.baseColorTexture = 0;
    leaves.alphaMode = "MASK";
    leaves.alphaCutoff = 0.5;
    leaves.doubleSided = true;
    leaves.roughness = 0.8;
    SceneMaterial cloth;
    cloth.name = "cloth";
    cloth.doubleSided = true;
    cloth.roughness = 1.0;
    scene.materials = {solid, leaves, cloth};
}

}  // namespace gnomon::courtyard
