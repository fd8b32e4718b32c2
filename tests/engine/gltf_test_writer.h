#pragma once
// Writes small glTF test assets at test time, so every expected value sits beside the data it
// came from: one builder, three containers (embedded base64 .gltf, .gltf + external .bin, .glb).
// Written independently of the loader (nlohmann::json, not tinygltf).

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

namespace gnomon::engine::testing {

// glTF component types and primitive modes (glTF 2.0 sections 3.6.2.2 and 3.7.2.1).
inline constexpr int kUnsignedByte = 5121;
inline constexpr int kUnsignedShort = 5123;
inline constexpr int kUnsignedInt = 5125;
inline constexpr int kFloat = 5126;
inline constexpr int kModeLines = 1;
inline constexpr int kModeTriangleStrip = 5;
inline constexpr int kModeTriangleFan = 6;

inline std::string base64(const std::vector<std::uint8_t>& data) {
    static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < data.size(); i += 3) {
        const std::uint32_t v = data[i] << 16 | data[i + 1] << 8 | data[i + 2];
        for (int s = 18; s >= 0; s -= 6)
            out += kDigits[(v >> s) & 63];
    }
    if (i + 1 == data.size()) {
        const std::uint32_t v = data[i] << 16;
        out += kDigits[(v >> 18) & 63];
        out += kDigits[(v >> 12) & 63];
        out += "==";
    } else if (i + 2 == data.size()) {
        const std::uint32_t v = data[i] << 16 | data[i + 1] << 8;
        out += kDigits[(v >> 18) & 63];
        out += kDigits[(v >> 12) & 63];
        out += kDigits[(v >> 6) & 63];
        out += '=';
    }
    return out;
}

inline void writeBytes(const std::filesystem::path& path, const void* data, std::size_t size) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
    writeBytes(path, text.data(), text.size());
}

/// CRC-32 (ISO 3309, as PNG uses it), bitwise: small and obviously right beats fast here.
inline std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0) {
    crc = ~crc;
    for (std::size_t i = 0; i < size; ++i) {
        crc ^= data[i];
        for (int k = 0; k < 8; ++k)
            crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

/// An 8-bit RGBA PNG of `rgba` (width * height * 4 bytes, row 0 at the top), written with
/// stored (uncompressed) deflate blocks: independent of the decoder the loader uses.
inline std::vector<std::uint8_t> encodePng(const std::vector<std::uint8_t>& rgba,
                                           std::uint32_t width, std::uint32_t height) {
    std::vector<std::uint8_t> raw;  // filter byte 0 (None) before each row
    for (std::uint32_t y = 0; y < height; ++y) {
        raw.push_back(0);
        raw.insert(raw.end(), rgba.begin() + 4 * std::size_t(y) * width,
                   rgba.begin() + 4 * std::size_t(y + 1) * width);
    }
    std::vector<std::uint8_t> z = {0x78, 0x01};
    for (std::size_t at = 0; at == 0 || at < raw.size(); at += 65535) {
        const std::size_t n = std::min<std::size_t>(65535, raw.size() - at);
        z.push_back(at + n == raw.size() ? 1 : 0);  // BFINAL, BTYPE 00
        z.push_back(n & 0xff);
        z.push_back(n >> 8);
        z.push_back(~n & 0xff);
        z.push_back((~n >> 8) & 0xff);
        z.insert(z.end(), raw.begin() + at, raw.begin() + at + n);
    }
    std::uint32_t a = 1, b = 0;  // Adler-32
    for (std::uint8_t v : raw) {
        a = (a + v) % 65521;
        b = (b + a) % 65521;
    }
    for (int s = 24; s >= 0; s -= 8)
        z.push_back(((b << 16 | a) >> s) & 0xff);

    std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    auto chunk = [&](const char* type, const std::vector<std::uint8_t>& data) {
        for (int s = 24; s >= 0; s -= 8)
            png.push_back((data.size() >> s) & 0xff);
        const std::size_t start = png.size();
        png.insert(png.end(), type, type + 4);
        png.insert(png.end(), data.begin(), data.end());
        const std::uint32_t crc = crc32(png.data() + start, png.size() - start);
        for (int s = 24; s >= 0; s -= 8)
            png.push_back((crc >> s) & 0xff);
    };
    std::vector<std::uint8_t> header;
    for (std::uint32_t v : {width, height})
        for (int s = 24; s >= 0; s -= 8)
            header.push_back((v >> s) & 0xff);
    header.insert(header.end(), {8, 6, 0, 0, 0});  // 8 bit, RGBA, deflate, no filter, no interlace
    chunk("IHDR", header);
    chunk("IDAT", z);
    chunk("IEND", {});
    return png;
}

/// Builds one glTF document with a single buffer. Add data, then meshes and nodes as JSON.
class GltfBuilder {
public:
    nlohmann::json doc;
    std::vector<std::uint8_t> bin;

    GltfBuilder() {
        doc["asset"] = {{"version", "2.0"}};
        for (const char* array : {"bufferViews", "accessors", "meshes", "nodes"}) {
            doc[array] = nlohmann::json::array();
        }
    }

    /// Appends raw bytes (4-byte aligned) as a new bufferView; returns its index.
    int addView(const void* data, std::size_t bytes, std::size_t stride = 0) {
        while (bin.size() % 4 != 0)
            bin.push_back(0);
        const std::size_t offset = bin.size();
        bin.resize(offset + bytes);
        std::memcpy(bin.data() + offset, data, bytes);
        nlohmann::json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
        if (stride != 0) view["byteStride"] = stride;
        doc["bufferViews"].push_back(view);
        return static_cast<int>(doc["bufferViews"].size()) - 1;
    }

    int addAccessor(int view, int componentType, std::size_t count, const std::string& type,
                    bool normalized = false, std::size_t byteOffset = 0) {
        nlohmann::json a = {{"bufferView", view},
                            {"componentType", componentType},
                            {"count", count},
                            {"type", type}};
        if (normalized) a["normalized"] = true;
        if (byteOffset != 0) a["byteOffset"] = byteOffset;
        doc["accessors"].push_back(a);
        return static_cast<int>(doc["accessors"].size()) - 1;
    }

    int addVec3(const std::vector<glm::vec3>& v) {
        return addAccessor(addView(v.data(), v.size() * sizeof(glm::vec3)), kFloat, v.size(),
                           "VEC3");
    }

    int addVec2(const std::vector<glm::vec2>& v) {
        return addAccessor(addView(v.data(), v.size() * sizeof(glm::vec2)), kFloat, v.size(),
                           "VEC2");
    }

    /// Appends `item` to the top-level array `name` (created on first use); returns its index.
    int addTo(const char* name, const nlohmann::json& item) {
        if (!doc.contains(name)) doc[name] = nlohmann::json::array();
        doc[name].push_back(item);
        return static_cast<int>(doc[name].size()) - 1;
    }

    /// An image stored in the buffer (bufferView + mimeType).
    int addImageInBuffer(const std::vector<std::uint8_t>& encoded,
                         const std::string& mimeType = "image/png") {
        const int view = addView(encoded.data(), encoded.size());
        return addTo("images", {{"bufferView", view}, {"mimeType", mimeType}});
    }

    /// An image referenced by uri (a file relative to the .gltf, or a data uri).
    int addImageUri(const std::string& uri) { return addTo("images", {{"uri", uri}}); }

    int addTexture(int source, int sampler = -1) {
        nlohmann::json t = {{"source", source}};
        if (sampler >= 0) t["sampler"] = sampler;
        return addTo("textures", t);
    }

    /// A material; `pbr` becomes pbrMetallicRoughness when not null.
    int addMaterial(nlohmann::json material, const nlohmann::json& pbr = nullptr) {
        if (!pbr.is_null()) material["pbrMetallicRoughness"] = pbr;
        return addTo("materials", material);
    }

    template <class Index>
    int addIndices(const std::vector<Index>& indices) {
        static_assert(sizeof(Index) == 1 || sizeof(Index) == 2 || sizeof(Index) == 4);
        const int type = sizeof(Index) == 1   ? kUnsignedByte
                         : sizeof(Index) == 2 ? kUnsignedShort
                                              : kUnsignedInt;
        return addAccessor(addView(indices.data(), indices.size() * sizeof(Index)), type,
                           indices.size(), "SCALAR");
    }

    int addMesh(const std::string& name, const nlohmann::json& primitives,
                const nlohmann::json& extras = nullptr) {
        nlohmann::json mesh = {{"name", name}, {"primitives", primitives}};
        if (!extras.is_null()) mesh["extras"] = extras;
        doc["meshes"].push_back(mesh);
        return static_cast<int>(doc["meshes"].size()) - 1;
    }

    int addNode(const nlohmann::json& node) {
        doc["nodes"].push_back(node);
        return static_cast<int>(doc["nodes"].size()) - 1;
    }

    /// Sets scene 0 (the default) to the given root nodes.
    void setScene(const std::vector<int>& roots) {
        doc["scenes"] = nlohmann::json::array({{{"nodes", roots}}});
        doc["scene"] = 0;
    }

    /// A copy of the document whose buffer has `uri` (or no uri, for a GLB BIN chunk).
    nlohmann::json withBuffer(const std::string& uri) const {
        nlohmann::json d = doc;
        nlohmann::json buffer = {{"byteLength", bin.size()}};
        if (!uri.empty()) buffer["uri"] = uri;
        d["buffers"] = nlohmann::json::array({buffer});
        return d;
    }

    void writeEmbedded(const std::filesystem::path& path) const {
        writeText(path, withBuffer("data:application/octet-stream;base64," + base64(bin)).dump());
    }

    /// .gltf plus `<stem>.bin` beside it; returns the .bin path.
    std::filesystem::path writeExternal(const std::filesystem::path& path) const {
        const std::filesystem::path binPath = path.parent_path() / (path.stem().string() + ".bin");
        writeText(path, withBuffer(binPath.filename().string()).dump());
        writeBytes(binPath, bin.data(), bin.size());
        return binPath;
    }

    std::vector<std::uint8_t> glb() const {
        std::string json = withBuffer("").dump();
        while (json.size() % 4 != 0)
            json += ' ';
        std::vector<std::uint8_t> payload = bin;
        while (payload.size() % 4 != 0)
            payload.push_back(0);
        std::vector<std::uint8_t> out;
        auto put32 = [&](std::uint32_t v) {
            for (int i = 0; i < 4; ++i)
                out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
        };
        put32(0x46546C67);  // "glTF"
        put32(2);
        put32(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + payload.size()));
        put32(static_cast<std::uint32_t>(json.size()));
        put32(0x4E4F534A);  // "JSON"
        out.insert(out.end(), json.begin(), json.end());
        put32(static_cast<std::uint32_t>(payload.size()));
        put32(0x004E4942);  // "BIN\0"
        out.insert(out.end(), payload.begin(), payload.end());
        return out;
    }

    void writeGlb(const std::filesystem::path& path) const {
        const std::vector<std::uint8_t> bytes = glb();
        writeBytes(path, bytes.data(), bytes.size());
    }
};

/// A fresh directory for one test, removed by the caller's TearDown.
inline std::filesystem::path makeTestDir(const std::string& suite, const std::string& test) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() /
        ("gnomon_" + suite + "_" + std::to_string(::getpid()) + "_" + test);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace gnomon::engine::testing
