#pragma once
// Scenes generated in code for the shadows tests: closed blobs, open planes, interpenetrating
// boxes, a closed room lit from inside, a grazing light, and a light at the corner of its own
// cube map. Each comes with views and lights that exercise it.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "gnomon/camera.h"
#include "gnomon/light.h"
#include "gnomon/triangle_input.h"

namespace gnomon::testing {

/// An indexed triangle mesh, counter-clockwise front faces.
struct IndexedMesh {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;
    std::size_t triangleCount() const { return indices.size() / 3; }
};

/// Closed, outward-facing unit sphere: an icosahedron subdivided `level` times (20 * 4^level).
IndexedMesh icosphere(int level);
/// A closed, star-shaped bumpy sphere of mean radius 1 (still a simple closed surface).
IndexedMesh blob(int level, float bumpiness, float phase);
/// Closed, outward-facing axis-aligned box centred at the origin.
IndexedMesh box(const glm::vec3& halfExtents);
/// Open grid of nu x nv quads over origin + [0, 1] u + [0, 1] v, front face along u x v.
IndexedMesh grid(const glm::vec3& origin, const glm::vec3& u, const glm::vec3& v, int nu, int nv);
IndexedMesh transformed(IndexedMesh mesh, const glm::mat4& m);
/// Reversed winding (normals point the other way).
IndexedMesh flipped(IndexedMesh mesh);

/// Flattened triangle soup with flags, plus the views and lights a test renders it with.
struct TestScene {
    std::string name;
    std::vector<glm::vec3> positions;  ///< 3 per triangle
    std::vector<std::uint8_t> flags;
    std::vector<Camera> views;  ///< width and height are set by each test
    std::vector<Light> lights;

    void add(const IndexedMesh& mesh, bool closed);
    std::size_t triangleCount() const { return flags.size(); }
    TriangleInput input() const;
};

/// Names accepted by generatedScene().
std::vector<std::string> generatedSceneNames();
/// "blob", "open_plane", "boxes", "room", "grazing", "cube_edges".
TestScene generatedScene(const std::string& name);

Light pointLight(const glm::vec3& position);
/// A directional light travelling along `direction`.
Light sunLight(const glm::vec3& direction);
Light spotLight(const glm::vec3& position, const glm::vec3& direction, float coneDegrees);
Camera view(const glm::vec3& eye, const glm::vec3& target, float fovDegrees,
            const glm::vec3& up = {0.0f, 1.0f, 0.0f});

}  // namespace gnomon::testing
