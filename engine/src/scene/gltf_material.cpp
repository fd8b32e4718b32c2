#include "scene/gltf_material.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

// Debian's libstb ships stb_image compiled into libstb.so: declarations only here.
#include <stb/stb_image.h>

#include "scene/gltf_accessor.h"
#include "scene/loader_common.h"

namespace gnomon::engine::detail {

namespace {

constexpr int kWrapRepeat = 10497;  // glTF sampler wrapS/wrapT REPEAT, the default

float unitFactor(double v) {
    return std::isfinite(v) ? std::clamp(static_cast<float>(v), 0.0f, 1.0f) : 0.0f;
}

/// baseColorFactor's alpha (glTF default 1).
float factorAlpha(const tinygltf::Material& material) {
    const std::vector<double>& f = material.pbrMetallicRoughness.baseColorFactor;
    return f.size() >= 4 ? unitFactor(f[3]) : 1.0f;
}

/// Scales stored alpha by the factor, rounding to nearest; exact when the factor is 1.
std::uint8_t scaledAlpha(std::uint8_t alpha, float factor) {
    if (factor == 1.0f) return alpha;
    return static_cast<std::uint8_t>(std::clamp(std::lround(alpha * factor), 0l, 255l));
}

}  // namespace

bool keepEncodedImage(tinygltf::Image* image, int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
    // For a bufferView image tinygltf passes bytes it has not bounds-checked: ignore them.
    if (image->bufferView >= 0 || bytes == nullptr || size <= 0) return true;
    image->image.assign(bytes, bytes + size);
    image->as_is = true;
    return true;
}

std::string GltfMaterials::materialLabel(int material) const {
    const std::string& name = model_.materials[static_cast<std::size_t>(material)].name;
    return "material " + std::to_string(material) + (name.empty() ? "" : " ('" + name + "')");
}

PrimitiveMaterial GltfMaterials::resolve(int material) {
    if (material < 0) return {};
    if (static_cast<std::size_t>(material) >= model_.materials.size()) {
        throw LoadFailure{"material " + std::to_string(material) + " does not exist (file has " +
                          std::to_string(model_.materials.size()) + " materials)"};
    }
    if (const auto it = resolved_.find(material); it != resolved_.end()) return it->second;
    PrimitiveMaterial resolved;
    try {
        resolved = resolveNew(material);
    } catch (const LoadFailure& failure) {
        throw LoadFailure{materialLabel(material) + ": " + failure.reason};
    }
    resolved_.emplace(material, resolved);
    return resolved;
}

PrimitiveMaterial GltfMaterials::resolveNew(int materialIndex) {
    const tinygltf::Material& material = model_.materials[static_cast<std::size_t>(materialIndex)];
    PrimitiveMaterial out;
    out.open = material.doubleSided;

    const std::string& mode = material.alphaMode;
    const bool blend = mode == "BLEND";
    if (mode != "OPAQUE" && mode != "MASK" && !blend) {
        throw LoadFailure{"alphaMode '" + mode + "' is not OPAQUE, MASK or BLEND"};
    }
    const bool alphaTested = mode != "OPAQUE";
    // glTF: alphaCutoff applies to MASK only; BLEND has no cutoff, so it gets the default.
    const double cutoff = blend ? 0.5 : material.alphaCutoff;
    if (alphaTested && !(cutoff >= 0.0 && std::isfinite(cutoff))) {
        throw LoadFailure{"alphaCutoff " + std::to_string(cutoff) + " is not a finite number >= 0"};
    }

    // Every index the base colour texture holds is checked for each material a primitive uses,
    // whether or not its image is needed.
    const tinygltf::TextureInfo& info = material.pbrMetallicRoughness.baseColorTexture;
    const tinygltf::Texture* texture = nullptr;
    if (info.index >= 0) {
        if (static_cast<std::size_t>(info.index) >= model_.textures.size()) {
            throw LoadFailure{"baseColorTexture index " + std::to_string(info.index) +
                              " does not exist (file has " +
                              std::to_string(model_.textures.size()) + " textures)"};
        }
        if (info.texCoord < 0) {
            throw LoadFailure{"baseColorTexture texCoord " + std::to_string(info.texCoord) +
                              " is negative"};
        }
        texture = &model_.textures[static_cast<std::size_t>(info.index)];
        const std::string label = "texture " + std::to_string(info.index);
        if (texture->sampler >= 0 &&
            static_cast<std::size_t>(texture->sampler) >= model_.samplers.size()) {
            throw LoadFailure{label + ": sampler " + std::to_string(texture->sampler) +
                              " does not exist (file has " +
                              std::to_string(model_.samplers.size()) + " samplers)"};
        }
        if (texture->source >= 0 &&
            static_cast<std::size_t>(texture->source) >= model_.images.size()) {
            throw LoadFailure{label + ": source image " + std::to_string(texture->source) +
                              " does not exist (file has " + std::to_string(model_.images.size()) +
                              " images)"};
        }
        out.texCoord = info.texCoord;
    }
    if (!alphaTested) {
        if (texture != nullptr) ++unusedColorTextures_;
        return out;
    }

    if (masks_.size() >= gnomon::kOpaque) {
        throw LoadFailure{"more than " + std::to_string(gnomon::kOpaque) +
                          " alpha-tested materials"};
    }
    if (blend) ++blendMaterials_;
    AlphaImage mask;
    mask.name = material.name.empty() ? "material " + std::to_string(materialIndex) : material.name;
    mask.cutoff = static_cast<float>(std::min(cutoff, 2.0));  // > 1 already cuts out all
    const float factor = factorAlpha(material);
    if (texture == nullptr) {
        // A constant alpha: one texel, which every coordinate wraps onto.
        mask.width = mask.height = 1;
        mask.alpha = {scaledAlpha(255, factor)};
    } else {
        const std::string label = "texture " + std::to_string(info.index);
        if (texture->source < 0) {
            throw LoadFailure{label +
                              " has no source image (image extensions such as "
                              "KHR_texture_basisu are not supported)"};
        }
        if (texture->sampler >= 0) {
            const tinygltf::Sampler& s =
                model_.samplers[static_cast<std::size_t>(texture->sampler)];
            if (s.wrapS != kWrapRepeat || s.wrapT != kWrapRepeat) ++nonRepeatSamplers_;
        }
        if (info.extensions.count("KHR_texture_transform") != 0) ++textureTransforms_;
        const Decoded& image = decodeImage(texture->source, label);
        mask.width = image.width;
        mask.height = image.height;
        mask.alpha.resize(image.alpha.size());
        std::transform(image.alpha.begin(), image.alpha.end(), mask.alpha.begin(),
                       [&](std::uint8_t a) { return scaledAlpha(a, factor); });
        out.uvsRequired = true;
    }
    out.alphaMask = static_cast<std::uint16_t>(masks_.size());
    out.open = true;
    masks_.push_back(std::move(mask));
    return out;
}

const GltfMaterials::Decoded& GltfMaterials::decodeImage(int imageIndex, const std::string& where) {
    if (const auto it = decoded_.find(imageIndex); it != decoded_.end()) return it->second;
    const tinygltf::Image& image = model_.images[static_cast<std::size_t>(imageIndex)];
    const std::string label = where + ": image " + std::to_string(imageIndex) +
                              (image.name.empty() ? "" : " ('" + image.name + "')");
    const std::uint8_t* bytes = nullptr;
    std::size_t size = 0;
    if (image.bufferView >= 0) {
        if (static_cast<std::size_t>(image.bufferView) >= model_.bufferViews.size()) {
            throw LoadFailure{label + ": bufferView " + std::to_string(image.bufferView) +
                              " does not exist"};
        }
        const tinygltf::BufferView& view =
            model_.bufferViews[static_cast<std::size_t>(image.bufferView)];
        if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model_.buffers.size() ||
            !rangeFits(view.byteOffset, view.byteLength,
                       model_.buffers[static_cast<std::size_t>(view.buffer)].data.size())) {
            throw LoadFailure{label + ": bufferView " + std::to_string(image.bufferView) +
                              " lies outside its buffer"};
        }
        bytes = model_.buffers[static_cast<std::size_t>(view.buffer)].data.data() + view.byteOffset;
        size = view.byteLength;
    } else if (!image.image.empty()) {
        bytes = image.image.data();
        size = image.image.size();
    } else {
        // tinygltf leaves an external image it could not read with its uri and no bytes.
        throw LoadFailure{label + ": cannot read image file '" + image.uri +
                          "' (uris are relative to the glTF file)"};
    }
    if (size == 0) throw LoadFailure{label + ": image data is empty"};
    if (size > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
        throw LoadFailure{label + ": image data is larger than 2 GiB"};
    }
    int width = 0, height = 0, channels = 0;
    stbi_uc* rgba =
        stbi_load_from_memory(bytes, static_cast<int>(size), &width, &height, &channels, 4);
    if (rgba == nullptr) {
        const char* reason = stbi_failure_reason();
        throw LoadFailure{label + ": cannot decode image (stb_image: " +
                          (reason != nullptr ? reason : "unknown reason") + ")"};
    }
    Decoded decoded;
    decoded.width = static_cast<std::uint32_t>(width);
    decoded.height = static_cast<std::uint32_t>(height);
    const std::size_t texels = std::size_t(decoded.width) * decoded.height;
    decoded.alpha.resize(texels);
    for (std::size_t i = 0; i < texels; ++i)
        decoded.alpha[i] = rgba[4 * i + 3];  // 255 for images without alpha
    stbi_image_free(rgba);
    return decoded_.emplace(imageIndex, std::move(decoded)).first->second;
}

std::vector<glm::vec2> GltfMaterials::readTexCoords(const tinygltf::Primitive& primitive,
                                                    const PrimitiveMaterial& material,
                                                    std::size_t vertexCount) {
    const std::string name = "TEXCOORD_" + std::to_string(material.texCoord);
    const auto found = primitive.attributes.find(name);
    if (found == primitive.attributes.end()) {
        if (!material.uvsRequired) return {};
        throw LoadFailure{"its alpha-tested material samples " + name +
                          ", which the primitive does not have"};
    }
    const int index = found->second;
    AccessorView view;
    try {
        view = viewAccessor(model_, index);
    } catch (const LoadFailure& failure) {
        throw LoadFailure{name + " " + failure.reason};
    }
    const std::string what = name + " accessor " + std::to_string(index);
    if (view.components != 2) {
        throw LoadFailure{what + " has type " + accessorTypeName(view.components) +
                          ", expected VEC2"};
    }
    const bool isFloat = view.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
    const bool isUnorm = (view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                          view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) &&
                         view.normalized;
    if (!isFloat && !isUnorm) {
        throw LoadFailure{what + " has " + (view.normalized ? "" : "non-normalized ") +
                          componentTypeName(view.componentType) +
                          " components, expected FLOAT or normalized UNSIGNED_BYTE/SHORT"};
    }
    if (view.count != vertexCount) {
        throw LoadFailure{what + " has " + std::to_string(view.count) + " elements, POSITION has " +
                          std::to_string(vertexCount)};
    }
    std::vector<glm::vec2> uvs(vertexCount);
    for (std::size_t i = 0; i < vertexCount; ++i) {
        for (int c = 0; c < 2; ++c) {
            const float v = readUnitComponent(view, i, c);
            if (std::isfinite(v)) {
                uvs[i][c] = v;
            } else {
                uvs[i][c] = 0.0f;
                ++nonFiniteUvs_;
            }
        }
    }
    return uvs;
}

void GltfMaterials::appendPrimitive(Mesh& mesh, const std::vector<glm::vec2>& uvs,
                                    std::size_t vertexCount, std::size_t triangleCount,
                                    const PrimitiveMaterial& material, bool meshHasUvs) {
    if (meshHasUvs) {
        if (uvs.empty())
            mesh.uvs.insert(mesh.uvs.end(), vertexCount, glm::vec2(0.0f));
        else
            mesh.uvs.insert(mesh.uvs.end(), uvs.begin(), uvs.end());
    }
    // Mask indices start with the first alpha-tested primitive; earlier ones were opaque.
    if (material.alphaMask == gnomon::kOpaque && mesh.alphaMask.empty()) return;
    const std::size_t trianglesBefore = mesh.indices.size() / 3 - triangleCount;
    mesh.alphaMask.resize(trianglesBefore, gnomon::kOpaque);
    mesh.alphaMask.insert(mesh.alphaMask.end(), triangleCount, material.alphaMask);
}

void GltfMaterials::reportCounts(std::vector<std::string>& warnings) const {
    if (blendMaterials_ > 0) {
        warnings.push_back(std::to_string(blendMaterials_) +
                           " materials with alphaMode BLEND are alpha-tested at cutoff 0.5 "
                           "(no blending)");
    }
    if (nonRepeatSamplers_ > 0) {
        warnings.push_back(std::to_string(nonRepeatSamplers_) +
                           " alpha textures have CLAMP_TO_EDGE or MIRRORED_REPEAT samplers; "
                           "the alpha test wraps (REPEAT)");
    }
    if (textureTransforms_ > 0) {
        warnings.push_back(std::to_string(textureTransforms_) +
                           " alpha textures have KHR_texture_transform, which is ignored");
    }
    if (unusedColorTextures_ > 0) {
        warnings.push_back(std::to_string(unusedColorTextures_) +
                           " opaque materials have a base colour texture, which is not applied "
                           "(the engine shades vertex colours times baseColorFactor)");
    }
    if (nonFiniteUvs_ > 0) {
        warnings.push_back(std::to_string(nonFiniteUvs_) +
                           " texture coordinates are not finite; set to 0");
    }
}

}  // namespace gnomon::engine::detail
