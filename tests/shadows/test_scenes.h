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
/// An alpha mask's texels, owned by the scene.
struct MaskImage {
    std::vector<std::uint8_t> alpha;
    std::uint32_t width = 0, height = 0;
    float cutoff = 0.5f;
};

struct TestScene {
    std::string name;
    std::vector<glm::vec3> positions;  ///< 3 per triangle
    std::vector<std::uint8_t> flags;
    std::vector<Camera> views;  ///< width and height are set by each test
    std::vector<Light> lights;
    /// Alpha-tested scenes only (else empty): 3 uvs and one mask index per triangle.
    std::vector<glm::vec2> uvs;
    std::vector<std::uint16_t> alphaIndex;
    std::vector<MaskImage> masks;

    void add(const IndexedMesh& mesh, bool closed);
    /// An open mesh cut out by masks[mask], with uvs(position) as its texture coordinates.
    template <class Uv>
    void addAlpha(const IndexedMesh& mesh, std::uint16_t mask, Uv&& uv);
    std::size_t triangleCount() const { return flags.size(); }
    /// Views into the scene (valid while it lives and is not changed).
    TriangleInput input() const;

private:
    mutable std::vector<AlphaMask> maskViews_;
    void padAlpha();
};

template <class Uv>
void TestScene::addAlpha(const IndexedMesh& mesh, std::uint16_t mask, Uv&& uv) {
    padAlpha();
    for (std::uint32_t i : mesh.indices) {
        positions.push_back(mesh.positions[i]);
        uvs.push_back(uv(mesh.positions[i]));
    }
    flags.insert(flags.end(), mesh.triangleCount(), 0);
    alphaIndex.insert(alphaIndex.end(), mesh.triangleCount(), mask);
}

/// Names accepted by generatedScene().
std::vector<std::string> generatedSceneNames();
/// "blob", "open_plane", "boxes", "room", "grazing", "cube_edges", "foliage".
TestScene generatedScene(const std::string& name);

Light pointLight(const glm::vec3& position);
/// A directional light travelling along `direction`.
Light sunLight(const glm::vec3& direction);
Light spotLight(const glm::vec3& position, const glm::vec3& direction, float coneDegrees);
Camera view(const glm::vec3& eye, const glm::vec3& target, float fovDegrees,
            const glm::vec3& up = {0.0f, 1.0f, 0.0f});

}  // namespace gnomon::testing
