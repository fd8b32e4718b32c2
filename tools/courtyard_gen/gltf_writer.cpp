#include "gltf_writer.h"

#include <cstring>
#include <filesystem>
#include <limits>
#include <system_error>

#include <tiny_gltf.h>

#include "gltf_writer_extras.h"
#include "model_builder.h"

namespace gnomon::courtyard {

std::string writeGlb(const CourtyardScene& scene, const std::string& path) {
    ModelBuilder builder;
    tinygltf::Model& model = builder.model();
    model.asset.version = "2.0";
    model.asset.generator = "gnomon courtyard-gen";

    for (const RenderMesh& m : scene.meshes) {
        tinygltf::Primitive prim;
        prim.mode = TINYGLTF_MODE_TRIANGLES;
        prim.material = m.material;
        prim.attributes["POSITION"] = builder.vec3Accessor(m.positions, true);
        prim.attributes["NORMAL"] = builder.vec3Accessor(m.normals, false);
        prim.attributes["COLOR_0"] = builder.vec3Accessor(m.colors, false);
        prim.indices = builder.indexAccessor(m.indices);
        if (!m.uvs.empty()) prim.attributes["TEXCOORD_0"] = builder.vec2Accessor(m.uvs);
        if (!m.joints.empty()) {
            prim.attributes["JOINTS_0"] = builder.u8vec4Accessor(m.joints);
            prim.attributes["WEIGHTS_0"] =
                builder.vec4Accessor(m.weights, TINYGLTF_TARGET_ARRAY_BUFFER);
        }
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
        node.skin = n.skin;
        node.children = n.children;
        if (n.translation != glm::dvec3(0.0)) {
            node.translation = {n.translation.x, n.translation.y, n.translation.z};
        }
        if (n.rotation != glm::dquat(1.0, 0.0, 0.0, 0.0)) {
            // glTF stores quaternions x, y, z, w.
            node.rotation = {n.rotation.x, n.rotation.y, n.rotation.z, n.rotation.w};
        }
        if (n.scale != glm::dvec3(1.0)) node.scale = {n.scale.x, n.scale.y, n.scale.z};
        model.nodes.push_back(node);
    }
    writeMaterials(builder, scene);
    writeSkinsAndAnimations(builder, scene);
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
