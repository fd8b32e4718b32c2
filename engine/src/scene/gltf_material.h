#pragma once
// glTF materials as the engine uses them: the alpha test (alphaMode, alphaCutoff, the base
// colour texture's alpha times baseColorFactor's), doubleSided, and the texture coordinates
// the alpha test samples. Images are decoded with stb_image, and only those an alpha-tested
// material samples: the engine shades vertex colours times baseColorFactor, nothing else.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <tiny_gltf.h>
#include <glm/vec2.hpp>

#include "gnomon/engine/scene.h"

namespace gnomon::engine::detail {

/// tinygltf image callback. Keeps the encoded bytes of a uri image (external file or data uri)
/// in Image::image and decodes nothing, so parsing never fails on an image no material needs;
/// bufferView images are read later, from a bufferView this loader has bounds-checked.
bool keepEncodedImage(tinygltf::Image* image, int index, std::string* err, std::string* warn,
                      int requestedWidth, int requestedHeight, const unsigned char* bytes, int size,
                      void* user);

/// What one primitive's material means for the engine.
struct PrimitiveMaterial {
    std::uint16_t alphaMask = gnomon::kOpaque;  ///< index into Scene::alphaMasks
    int texCoord = 0;          ///< the TEXCOORD_n set Mesh::uvs holds for this primitive
    bool uvsRequired = false;  ///< the alpha mask samples a texture at those coordinates
    bool open = false;         ///< alpha-tested or doubleSided: the mesh is never closed
};

/// Resolves materials once each (validating every index they hold) and owns the alpha masks
/// made from them. Errors are LoadFailure naming the material, texture or image.
class GltfMaterials {
public:
    explicit GltfMaterials(const tinygltf::Model& model) : model_(model) {}

    /// The material of a primitive (-1: the glTF default material, opaque and single-sided).
    PrimitiveMaterial resolve(int material);

    /// TEXCOORD_<material.texCoord> of `primitive` (FLOAT, or normalised UNSIGNED_BYTE/SHORT,
    /// VEC2, one per vertex), or empty when the primitive has none and the material needs none.
    std::vector<glm::vec2> readTexCoords(const tinygltf::Primitive& primitive,
                                         const PrimitiveMaterial& material,
                                         std::size_t vertexCount);

    /// Appends one primitive's coordinates and per-triangle mask indices to `mesh`; call right
    /// after appending its positions and indices. `meshHasUvs`: some primitive of the mesh has
    /// coordinates (the others get zeros: Mesh::uvs is all or nothing).
    static void appendPrimitive(Mesh& mesh, const std::vector<glm::vec2>& uvs,
                                std::size_t vertexCount, std::size_t triangleCount,
                                const PrimitiveMaterial& material, bool meshHasUvs);

    /// The masks made so far, in index order (moved out: call once, at the end).
    std::vector<AlphaImage> takeMasks() { return std::move(masks_); }

    /// Appends one counted note per kind of thing loaded approximately or not at all.
    void reportCounts(std::vector<std::string>& warnings) const;

private:
    struct Decoded {
        std::vector<std::uint8_t> alpha;
        std::uint32_t width = 0, height = 0;
    };
    PrimitiveMaterial resolveNew(int material);
    const Decoded& decodeImage(int image, const std::string& where);
    std::string materialLabel(int material) const;

    const tinygltf::Model& model_;
    std::map<int, PrimitiveMaterial> resolved_;
    std::map<int, Decoded> decoded_;
    std::vector<AlphaImage> masks_;
    std::size_t blendMaterials_ = 0;
    std::size_t nonRepeatSamplers_ = 0;
    std::size_t textureTransforms_ = 0;
    std::size_t unusedColorTextures_ = 0;
    std::size_t nonFiniteUvs_ = 0;
};

}  // namespace gnomon::engine::detail
