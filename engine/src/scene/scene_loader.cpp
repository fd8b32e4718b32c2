#include "gnomon/engine/scene_loader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <system_error>

#include "gnomon/mesh_closure.h"
#include "scene/loader_common.h"

namespace gnomon::engine {

namespace detail {

std::vector<std::uint8_t> readFileBytes(const std::filesystem::path& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw LoadFailure{"is a directory, not a file"};
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        const int err = errno;
        throw LoadFailure{std::string("cannot open file (") +
                          (err != 0 ? std::strerror(err) : "unknown reason") + ")"};
    }
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0) throw LoadFailure{"cannot read file size"};
    if (size == 0) throw LoadFailure{"file is empty"};
    in.seekg(0, std::ios::beg);
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
    in.read(reinterpret_cast<char*>(bytes.data()), size);
    if (in.gcount() != size) throw LoadFailure{"read error (file shorter than its size)"};
    return bytes;
}

std::string singleLine(const std::string& text) {
    std::string out;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find_first_of("\r\n", start);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(start, end - start);
        while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) {
            line.pop_back();
        }
        if (!line.empty()) {
            if (!out.empty()) out += "; ";
            out += line;
        }
        start = end + 1;
    }
    return out;
}

void appendWarningLines(const std::string& text, const std::string& prefix,
                        std::vector<std::string>& warnings) {
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find_first_of("\r\n", start);
        if (end == std::string::npos) end = text.size();
        const std::string line = text.substr(start, end - start);
        if (line.find_first_not_of(" \t.") != std::string::npos) warnings.push_back(prefix + line);
        start = end + 1;
    }
}

void decideClosure(Mesh& mesh, ClosureOverride closure, std::optional<bool> assetClosed) {
    switch (closure) {
        case ClosureOverride::kForceClosed:
            mesh.closed = true;
            return;
        case ClosureOverride::kForceOpen:
            mesh.closed = false;
            return;
        case ClosureOverride::kAuto:
            break;
    }
    if (assetClosed.has_value()) {
        mesh.closed = *assetClosed;
        return;
    }
    mesh.closed = mesh.triangleCount() > 0 &&
                  gnomon::isEdgeManifold(mesh.positions.data(), mesh.positions.size(),
                                         mesh.indices.data(), mesh.triangleCount());
}

std::size_t countNonFinitePositions(const Mesh& mesh) {
    return static_cast<std::size_t>(
        std::count_if(mesh.positions.begin(), mesh.positions.end(), [](const glm::vec3& p) {
            return !(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
        }));
}

void finishScene(LoadResult& result) {
    std::size_t nonFinite = 0;
    for (const Mesh& mesh : result.scene.meshes)
        nonFinite += countNonFinitePositions(mesh);
    if (nonFinite > 0) {
        result.warnings.push_back(std::to_string(nonFinite) +
                                  " vertices have non-finite positions (NaN or infinity); "
                                  "triangles using them are skipped when rendering");
    }
    result.ok = true;
}

}  // namespace detail

namespace {

std::string lowerExtension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

}  // namespace

LoadResult loadScene(const std::filesystem::path& path, const LoadOptions& options) {
    const std::string ext = lowerExtension(path);
    if (ext == ".gltf" || ext == ".glb") return loadGltf(path, options);
    if (ext == ".obj") return loadObj(path, options);
    LoadResult result;
    result.error = path.string() +
                   (ext.empty() ? ": no file extension" : ": unsupported file type '" + ext + "'") +
                   " (expected .gltf, .glb or .obj)";
    return result;
}

}  // namespace gnomon::engine
