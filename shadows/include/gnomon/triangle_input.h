#pragma once
// The geometry a frame is traced against: world-space triangles as non-owning views over the
// caller's arrays. Gnomon reads them during ShadowSystem::renderFrame and keeps no pointer.

#include <cstddef>
#include <cstdint>
#include <span>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace gnomon {

/// Per-triangle flags (bit set).
enum TriangleFlags : std::uint8_t {
    /// The triangle belongs to a mesh proven closed (edge-manifold, consistently wound): it is
    /// back-face culled for eye rays and front-face culled for shadow rays (paper 5.2).
    /// Without it the triangle is two-sided for both. Ignored on alpha-tested triangles, which
    /// are always two-sided (a cut-out surface has no inside).
    kTriangleClosed = 1u << 0,
};

/// An alpha-test mask (glTF `alphaMode: MASK`): where the texel's alpha is below the cutoff
/// the surface is a hole, for eye rays and shadow rays alike. Sampled at the nearest texel
/// with wrap-around addressing (texel (floor(u * width) mod width, floor(v * height) mod
/// height)), the CONTRACT's reference filter, so every ray decides exactly.
struct AlphaMask {
    /// width * height alpha values, row-major, row 0 at v = 0 (glTF: the image's top row).
    const std::uint8_t* alpha = nullptr;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    /// A texel is opaque when alpha >= cutoff * 255 (glTF `alphaCutoff`, default 0.5).
    float cutoff = 0.5f;
};

/// Index of "no alpha mask" in TriangleInput::alphaMask.
inline constexpr std::uint16_t kOpaque = 0xffffu;

/// World-space triangles, three vertices per triangle, counter-clockwise front faces.
struct TriangleInput {
    /// 3 * count positions (v0, v1, v2 of triangle 0, then triangle 1, ...). Required.
    const glm::vec3* positions = nullptr;
    /// 3 * count shading normals, or nullptr to shade with the geometric normal.
    const glm::vec3* normals = nullptr;
    /// 3 * count linear RGB vertex colours in [0, 1], or nullptr for white.
    const glm::vec3* colors = nullptr;
    /// count flags (TriangleFlags), or nullptr for "not closed" (two-sided) everywhere.
    const std::uint8_t* flags = nullptr;
    /// Number of triangles.
    std::size_t count = 0;

    /// 3 * count texture coordinates (glTF convention: (0, 0) is the image's top-left), or
    /// nullptr. Required when any triangle has an alpha mask.
    const glm::vec2* uvs = nullptr;
    /// count indices into alphaMasks (kOpaque for an opaque triangle), or nullptr: all opaque.
    const std::uint16_t* alphaMask = nullptr;
    /// The masks alphaMask indexes.
    std::span<const AlphaMask> alphaMasks;
};

}  // namespace gnomon
