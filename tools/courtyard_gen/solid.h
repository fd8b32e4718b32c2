#pragma once
// A closed solid under construction: the shared currency of the mesh-building primitives.

#include <array>
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace gnomon::courtyard {

/// One closed surface (or several disjoint ones), indexed by topological vertex. Every corner
/// shared by two faces is stored once, so after the single rounding to float the copies that
/// the writer splits for flat normals stay bitwise identical — which is how the engine welds
/// meshes to test closure (gnomon::isEdgeManifold). Built in double so that rounding happens
/// exactly once.
struct Solid {
    std::vector<glm::dvec3> points;
    std::vector<std::array<std::uint32_t, 3>> triangles;

    std::uint32_t addPoint(const glm::dvec3& p);
    void addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);
    /// a, b, c, d run counter-clockwise seen from the side the quad faces.
    void addQuad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d);
    /// Appends `other` as a further component (its vertices are not merged with ours).
    void append(const Solid& other);
};

/// Signed volume enclosed by the triangles (positive when they face outward).
double signedVolume(const Solid& solid);

/// Reverses every triangle when the signed volume is negative. The primitives build with one
/// consistent winding and let this pick the outward one; closure_check.h verifies the result.
void orientOutward(Solid& solid);

/// The solid with every point mapped through `m` (an affine, orientation-preserving map).
Solid transformed(const Solid& solid, const glm::dmat4& m);

}  // namespace gnomon::courtyard
