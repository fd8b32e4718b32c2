#include "glb_readback.h"

#include <cstring>

#include <tiny_gltf.h>

namespace gnomon::courtyard {
namespace {

// Pointer to element i of an accessor with tight or strided packing, or nullptr if the accessor
// does not fit its buffer.
const unsigned char* element(const tinygltf::Model& model, const tinygltf::Accessor& a,
                             std::size_t elementBytes, std::size_t i) {
    if (a.bufferView < 0 || a.bufferView >= static_cast<int>(model.bufferViews.size())) {
        return nullptr;
    }
    const tinygltf::BufferView& v = model.bufferViews[a.bufferView];
    const std::size_t stride = v.byteStride ? v.byteStride : elementBytes;
    const std::size_t at = v.byteOffset + a.byteOffset + i * stride;
    const auto& data = model.buffers.at(v.buffer).data;
    if (at + elementBytes > data.size() ||
        a.byteOffset + i * stride + elementBytes > v.byteLength) {
        return nullptr;
    }
    return data.data() + at;
}

}  // namespace

Readback readGlb(const std::string& path) {
    Readback out;
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    if (!loader.LoadBinaryFromFile(&model, &err, &warn, path)) {
        out.error = path + ": tinygltf could not read it back: " + err;
        return out;
    }
    out.nodes = model.nodes.size();
    out.cameras = model.cameras.size();
    out.skins = model.skins.size();
    out.animations = model.animations.size();
    for (const tinygltf::Image& image : model.images) {
        if (image.component != 4 || image.bits != 8) {
            out.error = path + ": image " + image.name + " did not decode to 8-bit RGBA";
            return out;
        }
        out.images.push_back(image.image);
    }
    for (const tinygltf::Mesh& mesh : model.meshes) {
        RenderMesh m;
        m.name = mesh.name;
        for (const tinygltf::Primitive& prim : mesh.primitives) {
            const auto pos = prim.attributes.find("POSITION");
            if (pos == prim.attributes.end() || prim.indices < 0) {
                out.error = path + ": mesh " + mesh.name + " lacks POSITION or indices";
                return out;
            }
            const tinygltf::Accessor& pa = model.accessors.at(pos->second);
            const tinygltf::Accessor& ia = model.accessors.at(prim.indices);
            if (pa.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT ||
                ia.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
                out.error = path + ": mesh " + mesh.name + " has unexpected component types";
                return out;
            }
            const auto base = static_cast<std::uint32_t>(m.positions.size());
            for (std::size_t i = 0; i < pa.count; ++i) {
                const unsigned char* p = element(model, pa, sizeof(glm::vec3), i);
                if (!p) {
                    out.error = path + ": mesh " + mesh.name + " POSITION overruns its buffer";
                    return out;
                }
                glm::vec3 v;
                std::memcpy(&v, p, sizeof v);
                m.positions.push_back(v);
            }
            for (std::size_t i = 0; i < ia.count; ++i) {
                const unsigned char* p = element(model, ia, sizeof(std::uint32_t), i);
                if (!p) {
                    out.error = path + ": mesh " + mesh.name + " indices overrun their buffer";
                    return out;
                }
                std::uint32_t index;
                std::memcpy(&index, p, sizeof index);
                m.indices.push_back(base + index);
            }
        }
        out.meshes.push_back(std::move(m));
    }
    return out;
}

}  // namespace gnomon::courtyard
