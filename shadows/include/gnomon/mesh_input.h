#pragma once
// Geometry as the engine already holds it: per mesh, strided views over its own vertex and
// index buffers plus an object-to-world transform, so nothing needs to be flattened or copied
// on the engine's side. Gnomon gathers the meshes into its own per-frame triangle buffers
// (reused across frames) during ShadowSystem::renderFrame and keeps no pointer afterwards.

#include <cstddef>
#include <cstdint>
#include <cstring>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "gnomon/triangle_input.h"

namespace gnomon {

/// A strided array: element i is the sizeof(T) bytes at (const std::byte*)data + i * stride,
/// with no alignment asked of them (an interleaved vertex buffer: stride = vertex size).
template <class T>
struct Strided {
    const void* data = nullptr;
    std::size_t stride = sizeof(T);
    /// Element i, read with memcpy (the engine's buffer need not be aligned for T).
    T operator[](std::size_t i) const {
        T v;
        std::memcpy(&v, static_cast<const std::byte*>(data) + i * stride, sizeof(T));
        return v;
    }
    explicit operator bool() const { return data != nullptr; }
};

enum class IndexType : std::uint8_t {
    kNone,    ///< no index buffer: vertices 3k, 3k + 1, 3k + 2 form triangle k
    kUint16,  ///< 16-bit indices
    kUint32,  ///< 32-bit indices
};

/// One mesh instance: triangles from an (optionally indexed) vertex buffer, transformed to
/// world space by `transform` (normals by its inverse transpose; a mirroring transform keeps
/// front faces counter-clockwise by swapping two corners, as a rasterizer's culling would).
struct MeshInput {
    Strided<glm::vec3> positions;  ///< object space; required
    std::size_t vertexCount = 0;
    const void* indices = nullptr;  ///< 3 per triangle, each < vertexCount
    IndexType indexType = IndexType::kNone;
    std::size_t indexCount = 0;
    Strided<glm::vec3> normals;  ///< optional shading normals (object space)
    Strided<glm::vec3> colors;   ///< optional linear RGB vertex colours
    Strided<glm::vec2> uvs;      ///< texture coordinates; required when alphaMask is set
    glm::mat4 transform{1.0f};   ///< object to world
    /// The mesh is edge-manifold and consistently wound (gnomon::isEdgeManifold): front-face
    /// culled for shadow rays, back-face culled for eye rays. Ignored with an alpha mask.
    bool closed = false;
    /// Index into the frame's TriangleInput::alphaMasks, or kOpaque.
    std::uint16_t alphaMask = kOpaque;

    std::size_t triangleCount() const {
        return (indexType == IndexType::kNone ? vertexCount : indexCount) / 3;
    }
};

}  // namespace gnomon
