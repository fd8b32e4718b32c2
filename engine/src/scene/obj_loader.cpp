// Wavefront .obj -> Scene: one Mesh and one root Node per shape (group/object), polygons
// triangulated by tinyobjloader, every index validated here.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <tiny_obj_loader.h>

#include "gnomon/engine/scene_loader.h"
#include "scene/loader_common.h"

namespace gnomon::engine {

namespace {

using detail::LoadFailure;

/// A corner of an OBJ face as the engine sees it: a position, a normal and the material that
/// colours it (when colours come from materials). Equal corners share one engine vertex.
struct CornerKey {
    int position;
    int normal;
    int material;
    bool operator==(const CornerKey&) const = default;
};

struct CornerHash {
    std::size_t operator()(const CornerKey& k) const noexcept {
        std::uint64_t h = static_cast<std::uint32_t>(k.position);
        h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.normal);
        h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.material);
        return static_cast<std::size_t>(h ^ (h >> 29));
    }
};

std::string shapeLabel(const tinyobj::shape_t& shape, std::size_t index) {
    return shape.name.empty() ? "shape " + std::to_string(index) : "shape '" + shape.name + "'";
}

/// Fails on a tinyobjloader warning that contains `marker`: an out-of-range index is an error
/// here, never a silently missing face.
void rejectWarning(const std::string& warning, const char* marker) {
    const std::size_t at = warning.find(marker);
    if (at == std::string::npos) return;
    const std::size_t lineStart = warning.rfind('\n', at);
    const std::size_t start = lineStart == std::string::npos ? 0 : lineStart + 1;
    const std::size_t end = warning.find('\n', at);
    throw LoadFailure{"face index out of range: " + warning.substr(start, end == std::string::npos
                                                                              ? std::string::npos
                                                                              : end - start)};
}

class ObjConverter {
public:
    ObjConverter(const tinyobj::ObjReader& reader, const LoadOptions& options,
                 std::vector<std::string>& warnings)
        : attrib_(reader.GetAttrib()),
          shapes_(reader.GetShapes()),
          materials_(reader.GetMaterials()),
          options_(options),
          warnings_(warnings) {}

    void run(Scene& scene) {
        positionCount_ = attrib_.vertices.size() / 3;
        normalCount_ = attrib_.normals.size() / 3;
        // tinyobjloader keeps colours only when every `v` line has them (vertex_color = false).
        hasVertexColors_ =
            attrib_.colors.size() == attrib_.vertices.size() && !attrib_.colors.empty();
        for (std::size_t s = 0; s < shapes_.size(); ++s) {
            const tinyobj::shape_t& shape = shapes_[s];
            if (!shape.lines.indices.empty() || !shape.points.indices.empty()) ++shapesWithLines_;
            if (shape.mesh.indices.empty()) continue;
            try {
                Mesh mesh = convertShape(shape);
                Node node;
                node.name = mesh.name;
                node.mesh = static_cast<int>(scene.meshes.size());
                scene.roots.push_back(static_cast<int>(scene.nodes.size()));
                scene.nodes.push_back(node);
                scene.meshes.push_back(std::move(mesh));
            } catch (const LoadFailure& failure) {
                throw LoadFailure{shapeLabel(shape, s) + ": " + failure.reason};
            }
        }
        if (scene.meshes.empty()) throw LoadFailure{"no faces (nothing to render)"};
        if (shapesWithLines_ > 0) {
            warnings_.push_back("skipped the lines and points of " +
                                std::to_string(shapesWithLines_) +
                                " shapes (only faces are rendered)");
        }
        if (shapesWithoutNormals_ > 0) {
            warnings_.push_back(std::to_string(shapesWithoutNormals_) +
                                " shapes give normals for only some corners; they use "
                                "geometric normals instead");
        }
    }

private:
    Mesh convertShape(const tinyobj::shape_t& shape) {
        const tinyobj::mesh_t& source = shape.mesh;
        Mesh mesh;
        mesh.name = shape.name;

        bool allNormals = true, anyNormals = false;
        for (std::size_t c = 0; c < source.indices.size(); ++c) {
            const tinyobj::index_t& corner = source.indices[c];
            if (corner.vertex_index < 0 ||
                static_cast<std::size_t>(corner.vertex_index) >= positionCount_) {
                throw LoadFailure{"face corner " + std::to_string(c) + ": vertex index " +
                                  std::to_string(corner.vertex_index + 1) +
                                  " out of range (file has " + std::to_string(positionCount_) +
                                  " vertices)"};
            }
            if (corner.normal_index >= 0 &&
                static_cast<std::size_t>(corner.normal_index) >= normalCount_) {
                throw LoadFailure{"face corner " + std::to_string(c) + ": normal index " +
                                  std::to_string(corner.normal_index + 1) +
                                  " out of range (file has " + std::to_string(normalCount_) +
                                  " normals)"};
            }
            anyNormals = anyNormals || corner.normal_index >= 0;
            allNormals = allNormals && corner.normal_index >= 0;
        }
        const bool useNormals = allNormals && normalCount_ > 0;
        if (anyNormals && !allNormals) ++shapesWithoutNormals_;

        std::unordered_map<CornerKey, std::uint32_t, CornerHash> vertexOf;
        std::vector<std::uint32_t> face;
        std::size_t corner = 0;
        for (std::size_t f = 0; f < source.num_face_vertices.size(); ++f) {
            const std::size_t n = source.num_face_vertices[f];
            if (corner + n > source.indices.size()) throw LoadFailure{"face list is inconsistent"};
            const int material = f < source.material_ids.size() ? source.material_ids[f] : -1;
            face.clear();
            for (std::size_t k = 0; k < n; ++k) {
                const tinyobj::index_t& c = source.indices[corner + k];
                const CornerKey key{c.vertex_index, useNormals ? c.normal_index : -1,
                                    hasVertexColors_ ? -1 : material};
                auto [it, inserted] =
                    vertexOf.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
                if (inserted) appendVertex(mesh, key, useNormals);
                face.push_back(it->second);
            }
            corner += n;
            // tinyobjloader has already triangulated; a fan covers anything it left.
            for (std::size_t k = 1; k + 1 < face.size(); ++k) {
                mesh.indices.insert(mesh.indices.end(), {face[0], face[k], face[k + 1]});
            }
        }
        if (std::all_of(mesh.colors.begin(), mesh.colors.end(),
                        [](const glm::vec3& c) { return c == glm::vec3(1.0f); })) {
            mesh.colors.clear();
        }
        detail::decideClosure(mesh, options_.closure, std::nullopt);
        return mesh;
    }

    void appendVertex(Mesh& mesh, const CornerKey& key, bool useNormals) const {
        const std::size_t p = 3 * static_cast<std::size_t>(key.position);
        mesh.positions.emplace_back(attrib_.vertices[p], attrib_.vertices[p + 1],
                                    attrib_.vertices[p + 2]);
        if (useNormals) {
            const std::size_t q = 3 * static_cast<std::size_t>(key.normal);
            mesh.normals.emplace_back(attrib_.normals[q], attrib_.normals[q + 1],
                                      attrib_.normals[q + 2]);
        }
        glm::vec3 color(1.0f);
        if (hasVertexColors_) {
            color = glm::vec3(attrib_.colors[p], attrib_.colors[p + 1], attrib_.colors[p + 2]);
        } else if (key.material >= 0 &&
                   static_cast<std::size_t>(key.material) < materials_.size()) {
            const tinyobj::real_t* kd = materials_[key.material].diffuse;
            color = glm::vec3(kd[0], kd[1], kd[2]);
        }
        for (int c = 0; c < 3; ++c) {
            color[c] = std::isfinite(color[c]) ? std::clamp(color[c], 0.0f, 1.0f) : 0.0f;
        }
        mesh.colors.push_back(color);
    }

    const tinyobj::attrib_t& attrib_;
    const std::vector<tinyobj::shape_t>& shapes_;
    const std::vector<tinyobj::material_t>& materials_;
    const LoadOptions& options_;
    std::vector<std::string>& warnings_;
    std::size_t positionCount_ = 0;
    std::size_t normalCount_ = 0;
    bool hasVertexColors_ = false;
    std::size_t shapesWithLines_ = 0;
    std::size_t shapesWithoutNormals_ = 0;
};

}  // namespace

LoadResult loadObj(const std::filesystem::path& path, const LoadOptions& options) {
    return detail::runLoader(path, [&](LoadResult& result) {
        // Read first so a missing or empty file gets the same message as for glTF.
        detail::readFileBytes(path);
        tinyobj::ObjReaderConfig config;
        config.triangulate = true;
        // false: colours only when every vertex has them (otherwise tinyobjloader pads white).
        config.vertex_color = false;
        config.mtl_search_path = path.parent_path().string();
        tinyobj::ObjReader reader;
        if (!reader.ParseFromFile(path.string(), config)) {
            throw LoadFailure{reader.Error().empty()
                                  ? std::string("not a valid OBJ file")
                                  : "invalid OBJ: " + detail::singleLine(reader.Error())};
        }
        // Faces tinyobjloader dropped for a bad index are gone from the shapes: catch them here.
        rejectWarning(reader.Warning(), "invalid vertex index");
        ObjConverter converter(reader, options, result.warnings);
        converter.run(result.scene);  // validates every index it keeps
        rejectWarning(reader.Warning(), "out of bounds");
        detail::appendWarningLines(reader.Warning(), "tinyobjloader: ", result.warnings);
        if (!reader.Error().empty()) {
            detail::appendWarningLines(reader.Error(), "tinyobjloader: ", result.warnings);
        }
    });
}

}  // namespace gnomon::engine
