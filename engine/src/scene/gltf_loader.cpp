// glTF 2.0 (.gltf, .glb) -> Scene. tinygltf parses the JSON and resolves buffers; everything
// this loader reads afterwards (indices, bufferViews, accessors, hierarchy) is validated here
// first, because tinygltf 2.7 leaves most of it unchecked.

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "gnomon/engine/scene_loader.h"
#include "scene/gltf_accessor.h"
#include "scene/gltf_animation.h"
#include "scene/gltf_material.h"
#include "scene/gltf_skin.h"
#include "scene/loader_common.h"
#include "scene/scene_traversal.h"

namespace gnomon::engine {

namespace {

using detail::AccessorView;
using detail::LoadFailure;

constexpr std::uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kGlbChunkJson = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kGlbChunkBin = 0x004E4942;   // "BIN\0"

std::uint32_t readLe32(const std::uint8_t* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
           std::uint32_t(p[3]) << 24;
}

/// Checks the GLB container (glTF 2.0 section 4.4) completely before tinygltf sees it:
/// tinygltf 2.7 lets a BIN chunk end up to 8 bytes past the data it was given. Returns the
/// byte count the header declares (trailing bytes beyond it are ignored).
std::size_t checkGlbContainer(const std::vector<std::uint8_t>& bytes) {
    if (bytes.size() < 12) {
        throw LoadFailure{"truncated glTF binary: " + std::to_string(bytes.size()) +
                          " bytes, the header alone needs 12"};
    }
    const std::uint32_t version = readLe32(&bytes[4]);
    const std::uint32_t length = readLe32(&bytes[8]);
    if (version != 2) {
        throw LoadFailure{"unsupported glTF binary version " + std::to_string(version) +
                          " (expected 2)"};
    }
    if (length > bytes.size()) {
        throw LoadFailure{"truncated glTF binary: header declares " + std::to_string(length) +
                          " bytes, file has " + std::to_string(bytes.size())};
    }
    std::size_t offset = 12;
    int chunk = 0;
    while (offset < length) {
        if (length - offset < 8) {
            throw LoadFailure{"truncated glTF binary: chunk " + std::to_string(chunk) +
                              " header cut off at byte " + std::to_string(offset)};
        }
        const std::uint32_t chunkLength = readLe32(&bytes[offset]);
        const std::uint32_t chunkType = readLe32(&bytes[offset + 4]);
        if (chunkLength > length - offset - 8) {
            throw LoadFailure{"truncated glTF binary: chunk " + std::to_string(chunk) +
                              " declares " + std::to_string(chunkLength) + " bytes, only " +
                              std::to_string(length - offset - 8) + " remain"};
        }
        if (chunk == 0 && chunkType != kGlbChunkJson) {
            throw LoadFailure{"invalid glTF binary: first chunk is not JSON"};
        }
        if (chunk == 0 && chunkLength == 0)
            throw LoadFailure{"invalid glTF binary: empty JSON chunk"};
        if (chunk == 1 && chunkType != kGlbChunkBin) {
            throw LoadFailure{"invalid glTF binary: second chunk is not BIN"};
        }
        offset += 8 + std::size_t(chunkLength);
        ++chunk;
    }
    if (chunk == 0) throw LoadFailure{"invalid glTF binary: no JSON chunk"};
    return length;
}

/// Rejects JSON nested deeper than any glTF needs before tinygltf sees it: tinygltf converts
/// JSON to its values recursively, so a file of 100,000 nested arrays overflowed the stack
/// (tests/robust/loader_bad_input_test.cpp). Brackets inside strings do not count.
void checkJsonDepth(const std::uint8_t* text, std::size_t size) {
    constexpr int kMaxDepth = 512;
    int depth = 0;
    bool inString = false;
    for (std::size_t i = 0; i < size; ++i) {
        const std::uint8_t c = text[i];
        if (inString) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '{' || c == '[') {
            if (++depth > kMaxDepth) {
                throw LoadFailure{"invalid glTF: JSON nested deeper than " +
                                  std::to_string(kMaxDepth) + " levels at byte " +
                                  std::to_string(i)};
            }
        } else if (c == '}' || c == ']') {
            --depth;
        }
    }
}

tinygltf::Model parseModel(const std::filesystem::path& path, std::vector<std::string>& warnings) {
    std::vector<std::uint8_t> bytes = detail::readFileBytes(path);
    if (bytes.size() > std::numeric_limits<unsigned int>::max()) {
        throw LoadFailure{"file is larger than 4 GiB"};
    }
    tinygltf::TinyGLTF parser;
    parser.SetImageLoader(&detail::keepEncodedImage, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const std::string baseDir = path.parent_path().string();
    bool parsed = false;
    // Sniff the content, not the extension: a .gltf that is really a GLB still loads.
    if (bytes.size() >= 4 && readLe32(bytes.data()) == kGlbMagic) {
        const std::size_t length = checkGlbContainer(bytes);
        checkJsonDepth(bytes.data() + 20, readLe32(&bytes[12]));
        parsed = parser.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                             static_cast<unsigned int>(length), baseDir);
    } else {
        // A UTF-8 byte order mark is allowed before glTF JSON; nlohmann::json rejects it.
        std::size_t start = 0;
        if (bytes.size() >= 3 && bytes[0] == 0xEF && bytes[1] == 0xBB && bytes[2] == 0xBF)
            start = 3;
        std::size_t first = start;
        while (first < bytes.size() && std::isspace(bytes[first]))
            ++first;
        if (first == bytes.size() || bytes[first] != '{') {
            throw LoadFailure{
                "not a glTF file: it starts neither with the GLB magic 'glTF' nor "
                "with a JSON object"};
        }
        checkJsonDepth(bytes.data() + start, bytes.size() - start);
        parsed = parser.LoadASCIIFromString(
            &model, &err, &warn, reinterpret_cast<const char*>(bytes.data() + start),
            static_cast<unsigned int>(bytes.size() - start), baseDir);
    }
    detail::appendWarningLines(warn, "tinygltf: ", warnings);
    if (!parsed) {
        throw LoadFailure{err.empty() ? std::string("not a valid glTF file")
                                      : "invalid glTF: " + detail::singleLine(err)};
    }
    return model;
}

/// Extensions that change how geometry is stored; without support the file cannot be used.
bool isGeometryExtension(const std::string& name) {
    return name == "KHR_draco_mesh_compression" || name == "EXT_meshopt_compression" ||
           name == "KHR_meshopt_compression" || name == "KHR_mesh_quantization" ||
           name == "EXT_mesh_gpu_instancing";
}

const char* modeName(int mode) {
    switch (mode) {
        case TINYGLTF_MODE_POINTS:
            return "POINTS";
        case TINYGLTF_MODE_LINE:
            return "LINES";
        case TINYGLTF_MODE_LINE_LOOP:
            return "LINE_LOOP";
        case 3:
            return "LINE_STRIP";
        default:
            return "unknown";
    }
}

bool allFinite(const std::vector<double>& values) {
    return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

float unitColor(float c) {
    return std::isfinite(c) ? std::clamp(c, 0.0f, 1.0f) : 0.0f;
}

/// One triangle primitive, read and validated, before it joins its mesh.
struct PrimitiveData {
    std::vector<glm::vec3> positions, normals, colors;
    std::vector<std::uint32_t> indices;  ///< triangle list, local to this primitive
    detail::PrimitiveSkin skin;          ///< JOINTS_0 / WEIGHTS_0, if any
    std::vector<glm::vec2> uvs;          ///< empty, or one per position
    detail::PrimitiveMaterial material;
};

/// Area-weighted vertex normals, for a primitive without NORMAL in a mesh whose other
/// primitives have them (Mesh::normals is all or nothing).
std::vector<glm::vec3> smoothNormals(const PrimitiveData& p) {
    std::vector<glm::vec3> sum(p.positions.size(), glm::vec3(0.0f));
    for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
        const glm::vec3 a = p.positions[p.indices[t]];
        const glm::vec3 b = p.positions[p.indices[t + 1]];
        const glm::vec3 c = p.positions[p.indices[t + 2]];
        const glm::vec3 n = glm::cross(b - a, c - a);  // length = twice the area
        for (int k = 0; k < 3; ++k)
            sum[p.indices[t + k]] += n;
    }
    for (glm::vec3& n : sum) {
        const float len = glm::length(n);
        n = (len > 0.0f && std::isfinite(len)) ? n / len : glm::vec3(0.0f);
    }
    return sum;
}

/// Converts a tinygltf::Model into a Scene, validating as it goes; warnings are counted per
/// kind and reported once at the end.
class GltfConverter {
public:
    GltfConverter(const tinygltf::Model& model, const LoadOptions& options,
                  std::vector<std::string>& warnings)
        : model_(model), options_(options), warnings_(warnings) {}

    void run(Scene& scene) {
        checkExtensions();
        scene.meshes.reserve(model_.meshes.size());
        for (std::size_t m = 0; m < model_.meshes.size(); ++m) {
            scene.meshes.push_back(convertMesh(static_cast<int>(m)));
        }
        convertNodes(scene);
        chooseRoots(scene);
        convertCameras(scene);
        detail::convertSkins(model_, scene, warnings_);
        detail::convertAnimations(model_, scene, warnings_);
        scene.alphaMasks = materials_.takeMasks();
        materials_.reportCounts(warnings_);
        reportCounts();
    }

private:
    void checkExtensions() {
        for (const std::string& name : model_.extensionsRequired) {
            if (isGeometryExtension(name)) {
                throw LoadFailure{"requires glTF extension " + name + ", which is not supported"};
            }
            warnings_.push_back("ignoring required glTF extension " + name +
                                " (it does not affect geometry)");
        }
    }

    static std::string meshLabel(const tinygltf::Mesh& mesh, int index) {
        return mesh.name.empty() ? "mesh " + std::to_string(index) : "mesh '" + mesh.name + "'";
    }

    Mesh convertMesh(int meshIndex) {
        const tinygltf::Mesh& source = model_.meshes[meshIndex];
        std::vector<PrimitiveData> primitives;
        bool anyNormals = false, anyUvs = false, open = false;
        for (std::size_t p = 0; p < source.primitives.size(); ++p) {
            const std::string where =
                meshLabel(source, meshIndex) + " primitive " + std::to_string(p) + ": ";
            try {
                std::optional<PrimitiveData> data = readPrimitive(source.primitives[p]);
                if (!data) continue;
                anyNormals = anyNormals || !data->normals.empty();
                anyUvs = anyUvs || !data->uvs.empty();
                open = open || data->material.open;
                primitives.push_back(std::move(*data));
            } catch (const LoadFailure& failure) {
                throw LoadFailure{where + failure.reason};
            }
        }

        Mesh mesh;
        mesh.name = source.name;
        std::size_t vertexTotal = 0, indexTotal = 0;
        for (const PrimitiveData& p : primitives) {
            vertexTotal += p.positions.size();
            indexTotal += p.indices.size();
        }
        if (vertexTotal > std::numeric_limits<std::uint32_t>::max()) {
            throw LoadFailure{meshLabel(source, meshIndex) + ": more than 2^32 vertices"};
        }
        mesh.positions.reserve(vertexTotal);
        mesh.colors.reserve(vertexTotal);
        mesh.indices.reserve(indexTotal);
        if (anyNormals) mesh.normals.reserve(vertexTotal);
        for (PrimitiveData& p : primitives) {
            const auto base = static_cast<std::uint32_t>(mesh.positions.size());
            if (anyNormals && p.normals.empty()) p.normals = smoothNormals(p);
            detail::appendPrimitiveSkin(mesh, p.skin, p.positions.size());
            mesh.positions.insert(mesh.positions.end(), p.positions.begin(), p.positions.end());
            mesh.colors.insert(mesh.colors.end(), p.colors.begin(), p.colors.end());
            if (anyNormals)
                mesh.normals.insert(mesh.normals.end(), p.normals.begin(), p.normals.end());
            for (std::uint32_t i : p.indices)
                mesh.indices.push_back(base + i);
            detail::GltfMaterials::appendPrimitive(mesh, p.uvs, p.positions.size(),
                                                   p.indices.size() / 3, p.material, anyUvs);
        }
        // White everywhere is what "no colours" means downstream; do not carry the array.
        if (std::all_of(mesh.colors.begin(), mesh.colors.end(),
                        [](const glm::vec3& c) { return c == glm::vec3(1.0f); })) {
            mesh.colors.clear();
        }
        detail::decideClosure(mesh, options_.closure, closedHint(source, meshIndex));
        if (open) mesh.closed = false;  // cut-out or two-sided by the material's word
        return mesh;
    }

    std::optional<bool> closedHint(const tinygltf::Mesh& mesh, int meshIndex) {
        if (!mesh.extras.IsObject() || !mesh.extras.Has("gnomon_closed")) return std::nullopt;
        const tinygltf::Value& value = mesh.extras.Get("gnomon_closed");
        if (!value.IsBool()) {
            warnings_.push_back(meshLabel(mesh, meshIndex) +
                                ": extras.gnomon_closed is not a boolean; ignored");
            return std::nullopt;
        }
        return value.Get<bool>();
    }

    /// Reads one primitive, or returns nullopt for a non-triangle mode (counted).
    std::optional<PrimitiveData> readPrimitive(const tinygltf::Primitive& primitive) {
        const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            ++skippedModes_[mode];
            return std::nullopt;
        }
        if (!primitive.targets.empty()) ++morphedPrimitives_;

        PrimitiveData data;
        const auto position = primitive.attributes.find("POSITION");
        if (position == primitive.attributes.end()) throw LoadFailure{"no POSITION attribute"};
        const AccessorView positions = attribute(position->second, "POSITION", {3});
        requireFloat(positions, position->second, "POSITION");
        const std::size_t vertexCount = positions.count;
        if (vertexCount > std::numeric_limits<std::uint32_t>::max()) {
            throw LoadFailure{"more than 2^32 vertices"};
        }
        data.positions.resize(vertexCount);
        for (std::size_t i = 0; i < vertexCount; ++i)
            data.positions[i] = detail::readFloat3(positions, i);
        data.skin = detail::readPrimitiveSkin(model_, primitive, vertexCount);

        if (const auto normal = primitive.attributes.find("NORMAL");
            normal != primitive.attributes.end()) {
            const AccessorView normals = attribute(normal->second, "NORMAL", {3});
            requireFloat(normals, normal->second, "NORMAL");
            requireCount(normals, normal->second, "NORMAL", vertexCount);
            data.normals.resize(vertexCount);
            for (std::size_t i = 0; i < vertexCount; ++i)
                data.normals[i] = detail::readFloat3(normals, i);
        }

        data.material = materials_.resolve(primitive.material);
        data.uvs = materials_.readTexCoords(primitive, data.material, vertexCount);

        const glm::vec3 factor = baseColorFactor(primitive.material);
        data.colors.assign(vertexCount, factor);
        if (const auto color = primitive.attributes.find("COLOR_0");
            color != primitive.attributes.end()) {
            const AccessorView colors = attribute(color->second, "COLOR_0", {3, 4});
            requireCount(colors, color->second, "COLOR_0", vertexCount);
            const bool isFloat = colors.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
            const bool isUnorm = (colors.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                  colors.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) &&
                                 colors.normalized;
            if (!isFloat && !isUnorm) {
                throw LoadFailure{"COLOR_0 accessor " + std::to_string(color->second) + " has " +
                                  (colors.normalized ? "" : "non-normalized ") +
                                  detail::componentTypeName(colors.componentType) +
                                  " components, expected FLOAT or normalized UNSIGNED_BYTE/SHORT"};
            }
            // glTF vertex colours are linear and multiply the material's base colour (3.9.2).
            for (std::size_t i = 0; i < vertexCount; ++i) {
                for (int c = 0; c < 3; ++c) {
                    data.colors[i][c] =
                        unitColor(detail::readUnitComponent(colors, i, c) * factor[c]);
                }
            }
        }

        std::vector<std::uint32_t> order;
        if (primitive.indices >= 0) {
            const AccessorView indices = detail::viewAccessor(model_, primitive.indices);
            if (indices.components != 1) {
                throw LoadFailure{"indices accessor " + std::to_string(primitive.indices) +
                                  " has type " + detail::accessorTypeName(indices.components) +
                                  ", expected SCALAR"};
            }
            if (indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
                throw LoadFailure{"indices accessor " + std::to_string(primitive.indices) +
                                  " has " + detail::componentTypeName(indices.componentType) +
                                  " components, expected an unsigned integer type"};
            }
            order.resize(indices.count);
            for (std::size_t i = 0; i < indices.count; ++i) {
                const std::uint32_t index = detail::readIndex(indices, i);
                if (index >= vertexCount) {
                    throw LoadFailure{"accessor " + std::to_string(primitive.indices) + ": index " +
                                      std::to_string(index) + " (element " + std::to_string(i) +
                                      ") out of range (primitive has " +
                                      std::to_string(vertexCount) + " vertices)"};
                }
                order[i] = index;
            }
        } else {
            order.resize(vertexCount);
            for (std::size_t i = 0; i < vertexCount; ++i)
                order[i] = static_cast<std::uint32_t>(i);
        }
        data.indices = triangleList(order, mode);
        return data;
    }

    /// Strips and fans become lists (glTF 2.0 section 3.7.2.1); their stitching triangles with
    /// a repeated index carry no surface and would break the closed-mesh check, so they go.
    std::vector<std::uint32_t> triangleList(const std::vector<std::uint32_t>& v, int mode) {
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            if (v.size() % 3 != 0) {
                throw LoadFailure{std::to_string(v.size()) +
                                  " vertex indices is not a multiple of 3 (mode TRIANGLES)"};
            }
            return v;
        }
        std::vector<std::uint32_t> out;
        if (v.size() < 3) return out;
        out.reserve(3 * (v.size() - 2));
        for (std::size_t i = 0; i + 2 < v.size(); ++i) {
            std::array<std::uint32_t, 3> t;
            if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                // Every other triangle of a strip is flipped back to the strip's winding.
                t = (i % 2 == 0) ? std::array{v[i], v[i + 1], v[i + 2]}
                                 : std::array{v[i], v[i + 2], v[i + 1]};
            } else {
                t = {v[i + 1], v[i + 2], v[0]};
            }
            if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
                ++droppedStripTriangles_;
                continue;
            }
            out.insert(out.end(), t.begin(), t.end());
        }
        return out;
    }

    AccessorView attribute(int index, const char* what, std::initializer_list<int> components) {
        AccessorView view;
        try {
            view = detail::viewAccessor(model_, index);
        } catch (const LoadFailure& failure) {
            throw LoadFailure{std::string(what) + " " + failure.reason};
        }
        if (std::find(components.begin(), components.end(), view.components) == components.end()) {
            std::string expected;
            for (int c : components) {
                expected +=
                    (expected.empty() ? "" : " or ") + std::string(detail::accessorTypeName(c));
            }
            throw LoadFailure{std::string(what) + " accessor " + std::to_string(index) +
                              " has type " + detail::accessorTypeName(view.components) +
                              ", expected " + expected};
        }
        return view;
    }

    static void requireFloat(const AccessorView& view, int index, const char* what) {
        if (view.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
            throw LoadFailure{std::string(what) + " accessor " + std::to_string(index) + " has " +
                              detail::componentTypeName(view.componentType) +
                              " components, expected FLOAT"};
        }
    }

    static void requireCount(const AccessorView& view, int index, const char* what,
                             std::size_t vertexCount) {
        if (view.count != vertexCount) {
            throw LoadFailure{std::string(what) + " accessor " + std::to_string(index) + " has " +
                              std::to_string(view.count) + " elements, POSITION has " +
                              std::to_string(vertexCount)};
        }
    }

    glm::vec3 baseColorFactor(int material) const {
        if (material < 0) return glm::vec3(1.0f);
        if (static_cast<std::size_t>(material) >= model_.materials.size()) {
            throw LoadFailure{"material " + std::to_string(material) +
                              " does not exist (file has " +
                              std::to_string(model_.materials.size()) + " materials)"};
        }
        const std::vector<double>& f =
            model_.materials[material].pbrMetallicRoughness.baseColorFactor;
        if (f.size() < 3) return glm::vec3(1.0f);
        return {unitColor(static_cast<float>(f[0])), unitColor(static_cast<float>(f[1])),
                unitColor(static_cast<float>(f[2]))};
    }

    void convertNodes(Scene& scene) {
        const std::size_t count = model_.nodes.size();
        scene.nodes.resize(count);
        parent_.assign(count, -1);
        for (std::size_t n = 0; n < count; ++n) {
            const tinygltf::Node& source = model_.nodes[n];
            Node& node = scene.nodes[n];
            const std::string where = "node " + std::to_string(n) + ": ";
            node.name = source.name;
            if (source.mesh >= 0) {
                if (static_cast<std::size_t>(source.mesh) >= model_.meshes.size()) {
                    throw LoadFailure{where + "mesh " + std::to_string(source.mesh) +
                                      " does not exist (file has " +
                                      std::to_string(model_.meshes.size()) + " meshes)"};
                }
                node.mesh = source.mesh;
            }
            if (source.camera >= 0 &&
                static_cast<std::size_t>(source.camera) >= model_.cameras.size()) {
                throw LoadFailure{where + "camera " + std::to_string(source.camera) +
                                  " does not exist (file has " +
                                  std::to_string(model_.cameras.size()) + " cameras)"};
            }
            for (int child : source.children) {
                if (child < 0 || static_cast<std::size_t>(child) >= count) {
                    throw LoadFailure{where + "child " + std::to_string(child) + " does not exist"};
                }
                if (static_cast<std::size_t>(child) == n)
                    throw LoadFailure{where + "is its own child"};
                if (parent_[child] >= 0) {
                    throw LoadFailure{where + "child " + std::to_string(child) +
                                      " already has parent node " + std::to_string(parent_[child])};
                }
                parent_[child] = static_cast<int>(n);
                node.children.push_back(child);
            }
            setTransform(source, node, where);
        }
        // With one parent per node, a node never reached from a parentless one sits on a cycle.
        std::vector<int> stack;
        std::vector<bool> reached(count, false);
        for (std::size_t n = 0; n < count; ++n) {
            if (parent_[n] < 0) stack.push_back(static_cast<int>(n));
        }
        while (!stack.empty()) {
            const int n = stack.back();
            stack.pop_back();
            reached[n] = true;
            for (int child : scene.nodes[n].children)
                stack.push_back(child);
        }
        for (std::size_t n = 0; n < count; ++n) {
            if (!reached[n]) {
                throw LoadFailure{"node hierarchy has a cycle through node " + std::to_string(n)};
            }
        }
    }

    void setTransform(const tinygltf::Node& source, Node& node, const std::string& where) {
        if (!source.matrix.empty()) {
            if (source.matrix.size() != 16) {
                throw LoadFailure{where + "matrix has " + std::to_string(source.matrix.size()) +
                                  " values, expected 16"};
            }
            if (!allFinite(source.matrix)) throw LoadFailure{where + "matrix is not finite"};
            glm::mat4 m;
            for (int i = 0; i < 16; ++i)
                glm::value_ptr(m)[i] = static_cast<float>(source.matrix[i]);
            decompose(m, node);
            return;
        }
        if (!source.translation.empty()) {
            if (source.translation.size() != 3 || !allFinite(source.translation)) {
                throw LoadFailure{where + "translation must be 3 finite numbers"};
            }
            node.translation =
                glm::vec3(source.translation[0], source.translation[1], source.translation[2]);
        }
        if (!source.scale.empty()) {
            if (source.scale.size() != 3 || !allFinite(source.scale)) {
                throw LoadFailure{where + "scale must be 3 finite numbers"};
            }
            node.scale = glm::vec3(source.scale[0], source.scale[1], source.scale[2]);
        }
        if (!source.rotation.empty()) {
            if (source.rotation.size() != 4 || !allFinite(source.rotation)) {
                throw LoadFailure{where + "rotation must be 4 finite numbers"};
            }
            // glTF stores x, y, z, w; glm::quat's constructor takes w first.
            const glm::quat q(
                static_cast<float>(source.rotation[3]), static_cast<float>(source.rotation[0]),
                static_cast<float>(source.rotation[1]), static_cast<float>(source.rotation[2]));
            const float len = glm::length(q);
            if (!(len > 0.0f)) throw LoadFailure{where + "rotation quaternion has zero length"};
            node.rotation = q / len;
        }
    }

    /// matrix -> T, R, S. Exact for any product T * R * S (including mirroring, folded into a
    /// negative x scale); shear and projective parts cannot be expressed and are dropped, counted.
    void decompose(const glm::mat4& m, Node& node) {
        node.translation = glm::vec3(m[3]);
        std::array<glm::vec3, 3> axis = {glm::vec3(m[0]), glm::vec3(m[1]), glm::vec3(m[2])};
        glm::vec3 scale(glm::length(axis[0]), glm::length(axis[1]), glm::length(axis[2]));
        int zeroAxes = 0;
        for (int i = 0; i < 3; ++i) {
            if (scale[i] > 0.0f)
                axis[i] /= scale[i];
            else
                ++zeroAxes;
        }
        // A zero-scale axis still needs a direction for the rotation: complete the basis.
        for (int i = 0; i < 3 && zeroAxes == 1; ++i) {
            if (scale[i] != 0.0f) continue;
            const glm::vec3 completed = glm::cross(axis[(i + 1) % 3], axis[(i + 2) % 3]);
            const float len = glm::length(completed);
            if (len > 0.0f)
                axis[i] = completed / len;
            else
                zeroAxes = 3;  // the other two are parallel: no rotation to recover
        }
        if (zeroAxes > 1) axis = {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)};
        glm::mat3 rotation(axis[0], axis[1], axis[2]);
        if (glm::determinant(rotation) < 0.0f) {
            scale.x = -scale.x;
            rotation[0] = -rotation[0];
        }
        constexpr float kTolerance = 1e-4f;
        const bool sheared = std::abs(glm::dot(rotation[0], rotation[1])) > kTolerance ||
                             std::abs(glm::dot(rotation[1], rotation[2])) > kTolerance ||
                             std::abs(glm::dot(rotation[0], rotation[2])) > kTolerance;
        const bool projective =
            m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f;
        if (sheared || projective) ++shearedMatrices_;
        node.rotation = glm::normalize(glm::quat_cast(rotation));
        node.scale = scale;
    }

    void chooseRoots(Scene& scene) {
        if (model_.scenes.empty()) {
            for (std::size_t n = 0; n < scene.nodes.size(); ++n) {
                if (parent_[n] < 0) scene.roots.push_back(static_cast<int>(n));
            }
            return;
        }
        int chosen = model_.defaultScene;
        if (chosen < 0 || static_cast<std::size_t>(chosen) >= model_.scenes.size()) {
            if (chosen >= 0) {
                warnings_.push_back("default scene " + std::to_string(chosen) +
                                    " does not exist; using scene 0");
            }
            chosen = 0;
        }
        if (model_.scenes.size() > 1) {
            warnings_.push_back("file has " + std::to_string(model_.scenes.size()) +
                                " scenes; loaded scene " + std::to_string(chosen) + " only");
        }
        std::vector<bool> listed(scene.nodes.size(), false);
        std::size_t skipped = 0;
        for (int n : model_.scenes[chosen].nodes) {
            if (n < 0 || static_cast<std::size_t>(n) >= scene.nodes.size()) {
                throw LoadFailure{"scene " + std::to_string(chosen) + ": node " +
                                  std::to_string(n) + " does not exist"};
            }
            // A scene's nodes must be roots (glTF 2.0 section 3.5.2); listing a child again
            // would draw it twice.
            if (parent_[n] >= 0 || listed[n]) {
                ++skipped;
                continue;
            }
            listed[n] = true;
            scene.roots.push_back(n);
        }
        if (skipped > 0) {
            warnings_.push_back("scene " + std::to_string(chosen) + ": skipped " +
                                std::to_string(skipped) +
                                " node references that are not roots or are repeated");
        }
    }

    /// One SceneCamera per node that carries a perspective camera, in node order (so "the first
    /// camera" is the first one met walking the scene).
    void convertCameras(Scene& scene) {
        std::size_t orthographic = 0, placed = 0;
        detail::visitNodesDepthFirst(scene, [&](int n, int /*parent*/) {
            const int c = model_.nodes[n].camera;
            if (c < 0) return;
            ++placed;
            const tinygltf::Camera& source = model_.cameras[c];
            if (source.type != "perspective") {
                ++orthographic;
                return;
            }
            const double yfov = source.perspective.yfov;
            if (!(yfov > 0.0 && yfov < 3.14159)) {
                throw LoadFailure{"camera " + std::to_string(c) + ": yfov " + std::to_string(yfov) +
                                  " is not in (0, pi) radians"};
            }
            SceneCamera camera;
            camera.name = source.name;
            camera.fovYDegrees = static_cast<float>(yfov * 180.0 / 3.14159265358979323846);
            camera.node = n;
            scene.nodes[n].camera = static_cast<int>(scene.cameras.size());
            scene.cameras.push_back(camera);
        });
        if (orthographic > 0) {
            warnings_.push_back("skipped " + std::to_string(orthographic) +
                                " camera placements that are not perspective");
        }
        std::size_t unplaced = 0;
        for (std::size_t n = 0; n < model_.nodes.size(); ++n) {
            if (model_.nodes[n].camera >= 0) ++unplaced;
        }
        unplaced -= placed;
        if (unplaced > 0) {
            warnings_.push_back("skipped " + std::to_string(unplaced) +
                                " camera placements on nodes outside the loaded scene");
        }
    }

    void reportCounts() {
        for (const auto& [mode, count] : skippedModes_) {
            warnings_.push_back("skipped " + std::to_string(count) + " primitives with mode " +
                                modeName(mode) + " (" + std::to_string(mode) + ")");
        }
        if (droppedStripTriangles_ > 0) {
            warnings_.push_back("dropped " + std::to_string(droppedStripTriangles_) +
                                " degenerate triangles of strips and fans");
        }
        if (shearedMatrices_ > 0) {
            warnings_.push_back(std::to_string(shearedMatrices_) +
                                " node matrices have shear or a projective part, which was "
                                "dropped (nodes keep translation, rotation and scale)");
        }
        if (morphedPrimitives_ > 0) {
            warnings_.push_back(std::to_string(morphedPrimitives_) +
                                " primitives have morph targets; drawn without them");
        }
    }

    const tinygltf::Model& model_;
    const LoadOptions& options_;
    std::vector<std::string>& warnings_;
    detail::GltfMaterials materials_{model_};
    std::vector<int> parent_;
    std::map<int, std::size_t> skippedModes_;
    std::size_t droppedStripTriangles_ = 0;
    std::size_t shearedMatrices_ = 0;
    std::size_t morphedPrimitives_ = 0;
};

}  // namespace

LoadResult loadGltf(const std::filesystem::path& path, const LoadOptions& options) {
    return detail::runLoader(path, [&](LoadResult& result) {
        const tinygltf::Model model = parseModel(path, result.warnings);
        GltfConverter(model, options, result.warnings).run(result.scene);
    });
}

}  // namespace gnomon::engine
