#include "gltf_writer_extras.h"

#include <vector>

#include "png_writer.h"

namespace gnomon::courtyard {

void writeMaterials(ModelBuilder& builder, const CourtyardScene& scene) {
    tinygltf::Model& model = builder.model();
    std::vector<SceneMaterial> materials = scene.materials;
    if (materials.empty()) {
        materials.emplace_back();
        materials.back().name = "vertex_colour";
    }
    for (const SceneMaterial& m : materials) {
        tinygltf::Material material;
        material.name = m.name;
        material.pbrMetallicRoughness.baseColorFactor = {m.baseColorFactor.r, m.baseColorFactor.g,
                                                         m.baseColorFactor.b, m.baseColorFactor.a};
        material.pbrMetallicRoughness.metallicFactor = 0.0;
        material.pbrMetallicRoughness.roughnessFactor = m.roughness;
        material.pbrMetallicRoughness.baseColorTexture.index = m.baseColorTexture;
        material.alphaMode = m.alphaMode;
        material.alphaCutoff = m.alphaCutoff;
        material.doubleSided = m.doubleSided;
        model.materials.push_back(material);
    }
    if (scene.images.empty()) return;
    tinygltf::Sampler sampler;
    sampler.name = "repeat_linear";
    sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
    sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
    sampler.wrapS = TINYGLTF_TEXTURE_WRAP_REPEAT;
    sampler.wrapT = TINYGLTF_TEXTURE_WRAP_REPEAT;
    model.samplers.push_back(sampler);
    for (const SceneImage& source : scene.images) {
        const std::vector<std::uint8_t> png = encodePng(source.rgba, source.width, source.height);
        tinygltf::Image image;
        image.name = source.name;
        image.mimeType = "image/png";
        image.bufferView = builder.view(png.data(), png.size(), 0);
        model.images.push_back(image);
        tinygltf::Texture texture;
        texture.name = source.name;
        texture.sampler = 0;
        texture.source = static_cast<int>(model.images.size()) - 1;
        model.textures.push_back(texture);
    }
}

void writeSkinsAndAnimations(ModelBuilder& builder, const CourtyardScene& scene) {
    tinygltf::Model& model = builder.model();
    for (const SceneSkin& s : scene.skins) {
        tinygltf::Skin skin;
        skin.name = s.name;
        skin.skeleton = s.skeleton;
        skin.joints = s.joints;
        std::vector<glm::mat4> matrices;
        for (const glm::dmat4& m : s.inverseBindMatrices)
            matrices.push_back(glm::mat4(m));
        skin.inverseBindMatrices = builder.mat4Accessor(matrices);
        model.skins.push_back(skin);
    }
    for (const SceneAnimation& a : scene.animations) {
        tinygltf::Animation animation;
        animation.name = a.name;
        for (const AnimationChannel& c : a.channels) {
            tinygltf::AnimationSampler sampler;
            sampler.interpolation = "LINEAR";
            sampler.input = builder.timeAccessor(c.times);
            if (c.path == AnimationChannel::Path::kTranslation) {
                std::vector<glm::vec3> values;
                for (const glm::vec4& v : c.values)
                    values.push_back(glm::vec3(v));
                sampler.output = builder.vec3Accessor(values, false);
                // Animation data is no vertex attribute: no bufferView target.
                model
                    .bufferViews[static_cast<std::size_t>(
                        model.accessors[static_cast<std::size_t>(sampler.output)].bufferView)]
                    .target = 0;
            } else {
                sampler.output = builder.vec4Accessor(c.values, 0);
            }
            animation.samplers.push_back(sampler);
            tinygltf::AnimationChannel channel;
            channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
            channel.target_node = c.node;
            channel.target_path =
                c.path == AnimationChannel::Path::kTranslation ? "translation" : "rotation";
            animation.channels.push_back(channel);
        }
        model.animations.push_back(animation);
    }
}

}  // namespace gnomon::courtyard
