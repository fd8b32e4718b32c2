#pragma once
// The geometry a frame is traced against: world-space triangles as non-owning views over the
// caller's arrays. Gnomon reads them during ShadowSystem::renderFrame and keeps no pointer.

#include <cstddef>
#include <cstdint>

#include <glm/vec3.hpp>

namespace gnomon {

/// Per-triangle flags (bit set).
enum TriangleFlags : std::uint8_t {
    /// The triangle belongs to a mesh proven closed (edge-manifold, consistently wound): it is
    /// back-face culled for eye rays and front-face culled for shadow rays (paper 5.2).
    /// Without it the triangle is two-sided for both.
    kTriangleClosed = 1u << 0,
};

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
};

}  // namespace gnomon
