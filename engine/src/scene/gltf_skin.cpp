#include "scene/gltf_skin.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_set>

#include <glm/gtc/type_ptr.hpp>

#include "scene/gltf_accessor.h"
#include "scene/loader_common.h"

namespace gnomon::engine::detail {

namespace {

/// Weights this far from summing to 1 are reported when renormalised; closer ones are the
/// rounding of quantised (8- or 16-bit) weights and are renormalised without a note.
constexpr float kWeightSumTolerance = 0.01f;

AccessorView attributeView(const tinygltf::Model& model, int index, const char* what) {
    try {
        return viewAccessor(model, index);
    } catch (const LoadFailure& failure) {
        throw LoadFailure{std::string(what) + " " + failure.reason};
    }
}

std::string accessorName(const char* what, int index) {
    return std::string(what) + " accessor " + std::to_string(index);
}

std::uint16_t readJointComponent(const AccessorView& view, std::size_t i, int c) {
    if (view.data == nullptr) return 0;
    const std::uint8_t* p = view.data + i * view.stride;
    if (view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) return p[c];
    std::uint16_t u;
    std::memcpy(&u, p + 2 * c, sizeof u);
    return u;
}

std::string skinLabel(const tinygltf::Skin& skin, int index) {
    return skin.name.empty() ? "skin " + std::to_string(index)
                             : "skin " + std::to_string(index) + " '" + skin.name + "'";
}

Skin convertSkin(const tinygltf::Model& model, int index) {
    const tinygltf::Skin& source = model.skins[index];
    const std::string where = skinLabel(source, index) + ": ";
    Skin skin;
    skin.name = source.name;
    if (source.joints.empty()) throw LoadFailure{where + "has no joints"};
    std::unordered_set<int> seen;
    for (std::size_t j = 0; j < source.joints.size(); ++j) {
        const int node = source.joints[j];
        if (node < 0 || static_cast<std::size_t>(node) >= model.nodes.size()) {
            throw LoadFailure{where + "joint " + std::to_string(j) + " is node " +
                              std::to_string(node) + ", which does not exist (file has " +
                              std::to_string(model.nodes.size()) + " nodes)"};
        }
        if (!seen.insert(node).second) {
            throw LoadFailure{where + "node " + std::to_string(node) +
                              " is listed as a joint twice"};
        }
    }
    skin.joints = source.joints;
    if (source.skeleton >= 0 && static_cast<std::size_t>(source.skeleton) >= model.nodes.size()) {
        throw LoadFailure{where + "skeleton node " + std::to_string(source.skeleton) +
                          " does not exist"};
    }
    const std::size_t jointCount = skin.joints.size();
    // Without inverseBindMatrices every one is the identity (glTF 2.0 section 5.28.1).
    skin.inverseBindMatrices.assign(jointCount, glm::mat4(1.0f));
    if (source.inverseBindMatrices < 0) return skin;

    const int accessor = source.inverseBindMatrices;
    const AccessorView view = attributeView(model, accessor, "inverseBindMatrices");
    const std::string name = accessorName("inverseBindMatrices", accessor);
    if (view.components != 16) {
        throw LoadFailure{where + name + " has type " + accessorTypeName(view.components) +
                          ", expected MAT4"};
    }
    if (view.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
        throw LoadFailure{where + name + " has " + componentTypeName(view.componentType) +
                          " components, expected FLOAT"};
    }
    if (view.count < jointCount) {
        throw LoadFailure{where + name + " has " + std::to_string(view.count) +
                          " matrices, fewer than the skin's " + std::to_string(jointCount) +
                          " joints"};
    }
    for (std::size_t j = 0; j < jointCount; ++j) {
        glm::mat4& m = skin.inverseBindMatrices[j];
        if (view.data == nullptr) {
            m = glm::mat4(0.0f);
            continue;
        }
        // Column-major in glTF as in glm.
        std::memcpy(glm::value_ptr(m), view.data + j * view.stride, sizeof(float) * 16);
        for (int k = 0; k < 16; ++k) {
            if (!std::isfinite(glm::value_ptr(m)[k])) {
                throw LoadFailure{where + name + ": matrix " + std::to_string(j) +
                                  " is not finite"};
            }
        }
    }
    return skin;
}

std::string meshLabel(const tinygltf::Model& model, int mesh) {
    const std::string& name = model.meshes[mesh].name;
    return name.empty() ? "mesh " + std::to_string(mesh)
                        : "mesh " + std::to_string(mesh) + " '" + name + "'";
}

}  // namespace

PrimitiveSkin readPrimitiveSkin(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                std::size_t vertexCount) {
    const auto joints = primitive.attributes.find("JOINTS_0");
    const auto weights = primitive.attributes.find("WEIGHTS_0");
    const bool hasJoints = joints != primitive.attributes.end();
    const bool hasWeights = weights != primitive.attributes.end();
    if (!hasJoints && !hasWeights) return {};
    if (!hasWeights) throw LoadFailure{"JOINTS_0 without WEIGHTS_0"};
    if (!hasJoints) throw LoadFailure{"WEIGHTS_0 without JOINTS_0"};

    const AccessorView j = attributeView(model, joints->second, "JOINTS_0");
    const std::string jName = accessorName("JOINTS_0", joints->second);
    if (j.components != 4) {
        throw LoadFailure{jName + " has type " + accessorTypeName(j.components) +
                          ", expected VEC4"};
    }
    if ((j.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
         j.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) ||
        j.normalized) {
        throw LoadFailure{jName + " has " + (j.normalized ? "normalized " : "") +
                          componentTypeName(j.componentType) +
                          " components, expected UNSIGNED_BYTE or UNSIGNED_SHORT"};
    }
    const AccessorView w = attributeView(model, weights->second, "WEIGHTS_0");
    const std::string wName = accessorName("WEIGHTS_0", weights->second);
    if (w.components != 4) {
        throw LoadFailure{wName + " has type " + accessorTypeName(w.components) +
                          ", expected VEC4"};
    }
    const bool isFloat = w.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
    const bool isUnorm = (w.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                          w.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) &&
                         w.normalized;
    if (!isFloat && !isUnorm) {
        throw LoadFailure{wName + " has " + (w.normalized ? "" : "non-normalized ") +
                          componentTypeName(w.componentType) +
                          " components, expected FLOAT or normalized UNSIGNED_BYTE/SHORT"};
    }
    for (const auto& [view, name] : {std::pair{&j, &jName}, std::pair{&w, &wName}}) {
        if (view->count != vertexCount) {
            throw LoadFailure{*name + " has " + std::to_string(view->count) +
                              " elements, POSITION has " + std::to_string(vertexCount)};
        }
    }

    PrimitiveSkin skin;
    skin.joints.resize(vertexCount);
    skin.weights.resize(vertexCount);
    for (std::size_t i = 0; i < vertexCount; ++i) {
        for (int c = 0; c < 4; ++c) {
            skin.joints[i][c] = readJointComponent(j, i, c);
            const float weight = readUnitComponent(w, i, c);
            if (!std::isfinite(weight) || weight < 0.0f) {
                throw LoadFailure{wName + ": element " + std::to_string(i) + " has weight " +
                                  std::to_string(weight) + ", expected a finite value >= 0"};
            }
            skin.weights[i][c] = weight;
        }
    }
    return skin;
}

void appendPrimitiveSkin(Mesh& mesh, const PrimitiveSkin& skin, std::size_t vertexCount) {
    const std::size_t base = mesh.positions.size();
    if (skin.empty() && mesh.joints.empty()) return;
    // Earlier primitives had none: they join with zero weights.
    mesh.joints.resize(base, glm::u16vec4(0));
    mesh.weights.resize(base, glm::vec4(0.0f));
    if (skin.empty()) {
        mesh.joints.resize(base + vertexCount, glm::u16vec4(0));
        mesh.weights.resize(base + vertexCount, glm::vec4(0.0f));
        return;
    }
    mesh.joints.insert(mesh.joints.end(), skin.joints.begin(), skin.joints.end());
    mesh.weights.insert(mesh.weights.end(), skin.weights.begin(), skin.weights.end());
}

void convertSkins(const tinygltf::Model& model, Scene& scene, std::vector<std::string>& warnings) {
    scene.skins.reserve(model.skins.size());
    for (std::size_t s = 0; s < model.skins.size(); ++s)
        scene.skins.push_back(convertSkin(model, static_cast<int>(s)));

    std::size_t withoutMesh = 0, withoutInfluences = 0;
    for (std::size_t n = 0; n < model.nodes.size() && n < scene.nodes.size(); ++n) {
        const tinygltf::Node& source = model.nodes[n];
        if (source.skin < 0) continue;
        const std::string where = "node " + std::to_string(n) + ": ";
        if (static_cast<std::size_t>(source.skin) >= scene.skins.size()) {
            throw LoadFailure{where + "skin " + std::to_string(source.skin) +
                              " does not exist (file has " + std::to_string(scene.skins.size()) +
                              " skins)"};
        }
        const int meshIndex = scene.nodes[n].mesh;
        if (meshIndex < 0) {
            ++withoutMesh;
            continue;
        }
        const Mesh& mesh = scene.meshes[meshIndex];
        if (mesh.joints.empty()) {
            ++withoutInfluences;
            continue;
        }
        const Skin& skin = scene.skins[source.skin];
        for (std::size_t v = 0; v < mesh.joints.size(); ++v) {
            for (int c = 0; c < 4; ++c) {
                if (mesh.joints[v][c] < skin.joints.size()) continue;
                throw LoadFailure{where + meshLabel(model, meshIndex) + " vertex " +
                                  std::to_string(v) + ": JOINTS_0 index " +
                                  std::to_string(mesh.joints[v][c]) + " is out of range (" +
                                  skinLabel(model.skins[source.skin], source.skin) + " has " +
                                  std::to_string(skin.joints.size()) + " joints)"};
            }
        }
        scene.nodes[n].skin = source.skin;
    }

    std::size_t renormalised = 0, unweighted = 0, extraSets = 0;
    for (Mesh& mesh : scene.meshes) {
        for (glm::vec4& w : mesh.weights) {
            const float sum = w.x + w.y + w.z + w.w;
            if (sum == 0.0f) {
                ++unweighted;
                continue;
            }
            if (std::abs(sum - 1.0f) > kWeightSumTolerance) ++renormalised;
            w /= sum;
        }
    }
    for (const tinygltf::Mesh& mesh : model.meshes) {
        for (const tinygltf::Primitive& p : mesh.primitives) {
            if (p.attributes.count("JOINTS_1") != 0 || p.attributes.count("WEIGHTS_1") != 0)
                ++extraSets;
        }
    }
    if (withoutMesh > 0) {
        warnings.push_back(std::to_string(withoutMesh) + " nodes have a skin but no mesh; ignored");
    }
    if (withoutInfluences > 0) {
        warnings.push_back(std::to_string(withoutInfluences) +
                           " skinned nodes' meshes have no JOINTS_0/WEIGHTS_0; drawn unskinned "
                           "with their node's transform");
    }
    if (renormalised > 0) {
        warnings.push_back(std::to_string(renormalised) +
                           " vertices have skin weights that do not sum to 1; renormalised");
    }
    if (unweighted > 0) {
        warnings.push_back(std::to_string(unweighted) +
                           " vertices of skinned meshes have no joint weight; they follow their "
                           "node's transform");
    }
    if (extraSets > 0) {
        warnings.push_back(std::to_string(extraSets) +
                           " primitives have JOINTS_1/WEIGHTS_1; only the first four influences "
                           "(JOINTS_0/WEIGHTS_0) are used");
    }
}

}  // namespace gnomon::engine::detail
