#include "gltf_writer.h"

#include <cstring>
#include <filesystem>
#include <limits>
#include <system_error>

#include <tiny_gltf.h>

namespace gnomon::courtyard {
namespace {

class ModelBuilder {
public:
    ModelBuilder() { model_.buffers.emplace_back(); }

    /// Appends raw data as a buffer view; returns the view index. Every view starts 4-aligned.
    int view(const void* data, std::size_t bytes, int target) {
        auto& buffer = model_.buffers[0].data;
        const std::size_t offset = buffer.size();
        buffer.resize(offset + bytes);
        std::memcpy(buffer.data() + offset, data, bytes);
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = offset;
        v.byteLength = bytes;
        v.target = target;
        model_.bufferViews.push_back(v);
        return static_cast<int>(model_.bufferViews.size()) - 1;
    }

    int vec3Accessor(const std::vector<glm::vec3>& values, bool withBounds) {
        tinygltf::Accessor a;
        a.bufferView =
            view(values.data(), values.size() * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER);
        a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        a.type = TINYGLTF_TYPE_VEC3;
        a.count = values.size();
        if (withBounds) {
            glm::vec3 lo(std::numeric_limits<float>::infinity());
            glm::vec3 hi(-std::numeric_limits<float>::infinity());
            for (const auto& p : values) {
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
            a.minValues = {lo.x, lo.y, lo.z};
            a.maxValues = {hi.x, hi.y, hi.z};
        }
        model_.accessors.push_back(a);
        return static_cast<int>(model_.accessors.size()) - 1;
    }

    int indexAccessor(const std::vector<std::uint32_t>& indices) {
        tinygltf::Accessor a;
        a.bufferView = view(indices.data(), indices.size() * sizeof(std::uint32_t),
                            TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        a.type = TINYGLTF_TYPE_SCALAR;
        a.count = indices.size();
        model_.accessors.push_back(a);
        return static_cast<int>(model_.accessors.size()) - 1;
    }

    tinygltf::Model& model() { return model_; }

private:
    tinygltf::Model model_;
};

}  // namespace

std::string writeGlb(const CourtyardScene& scene, const std::string& path) {
    ModelBuilder builder;
    tinygltf::Model& model = builder.model();
    model.asset.version = "2.0";
    model.asset.generator = "gnomon courtyard-gen";

    tinygltf::Material material;
    material.name = "vertex_colour";
    material.pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 0.9;
    model.materials.push_back(material);

    for (const RenderMesh& m : scene.meshes) {
        tinygltf::Primitive prim;
        prim.mode = TINYGLTF_MODE_TRIANGLES;
        prim.material = 0;
        prim.attributes["POSITION"] = builder.vec3Accessor(m.positions, true);
        prim.attributes["NORMAL"] = builder.vec3Accessor(m.normals, false);
        prim.attributes["COLOR_0"] = builder.vec3Accessor(m.colors, false);
        prim.indices = builder.indexAccessor(m.indices);
        tinygltf::Mesh mesh;
        mesh.name = m.name;
        mesh.primitives.push_back(prim);
        model.meshes.push_back(mesh);
    }
    for (const SceneCamera& c : scene.cameras) {
        tinygltf::Camera cam;
        cam.name = c.name;
        cam.type = "perspective";
        cam.perspective.yfov = c.yfovRadians;
        cam.perspective.aspectRatio = c.aspectRatio;
        cam.perspective.znear = c.znear;
        cam.perspective.zfar = c.zfar;
        model.cameras.push_back(cam);
    }
    for (const SceneNode& n : scene.nodes) {
        tinygltf::Node node;
        node.name = n.name;
        node.mesh = n.mesh;
        node.camera = n.camera;
        node.children = n.children;
        if (n.translation != glm::dvec3(0.0)) {
            node.translation = {n.translation.x, n.translation.y, n.translation.z};
        }
        if (n.rotation != glm::dquat(1.0, 0.0, 0.0, 0.0)) {
            // glTF stores quaternions x, y, z, w.
            node.rotation = {n.rotation.x, n.rotation.y, n.rotation.z, n.rotation.w};
        }
        model.nodes.push_back(node);
    }
    tinygltf::Scene s;
    s.name = "courtyard";
    s.nodes = scene.roots;
    model.scenes.push_back(s);
    model.defaultScene = 0;

    // tinygltf reports success even when the stream fails, so check the file it leaves.
    std::error_code ec;
    std::filesystem::remove(path, ec);
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToFile(&model, path, /*embedImages=*/false, /*embedBuffers=*/false,
                                     /*prettyPrint=*/false, /*writeBinary=*/true)) {
        return path + ": tinygltf could not write the file";
    }
    const auto size = std::filesystem::file_size(path, ec);
    if (ec || size < model.buffers[0].data.size()) {
        return path + ": could not write the file (missing or truncated after writing)";
    }
    return {};
}

}  // namespace gnomon::courtyard
