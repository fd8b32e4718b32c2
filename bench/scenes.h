#pragma once
// The benchmark's scenes, flattened once into world-space triangles that every side renders:
// the courtyard asset, Dabrovic Sponza and the Stanford bunny (decimated to 16k, 4k and 1k
// triangles) on a ground quad. The shared scenes come from ../shared/scenes beside the
// repository and are skipped, with a note, when that folder is absent.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "gnomon/camera.h"
#include "gnomon/light.h"
#include "gnomon/triangle_input.h"

namespace gnomon::bench {

/// Every scene key the bench knows, in report order.
const std::vector<std::string>& knownSceneKeys();

struct BenchScene {
    std::string key;                 ///< command-line name, e.g. "bunny-16k"
    std::string label;               ///< report name, e.g. "Bunny-16k"
    std::string source;              ///< the file it was loaded from
    std::vector<std::string> notes;  ///< decimation result, added ground, loader warnings
    // World-space triangle soup, three vertices per triangle (gnomon::TriangleInput layout).
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;   ///< empty: shade with the geometric normal
    std::vector<glm::vec3> colors;    ///< empty: white
    std::vector<std::uint8_t> flags;  ///< gnomon::TriangleFlags per triangle
    /// The alpha test, as the scene file gives it (the courtyard's leaf cards): every side
    /// renders the same holes. Both empty when every triangle is opaque.
    std::vector<glm::vec2> uvs;            ///< 3 per triangle
    std::vector<std::uint16_t> alphaMask;  ///< per triangle: index into masks, or kOpaque
    /// The masks alphaMask indexes, each owning its texels (AlphaMask::alpha points into
    /// them, so a copy would point into the original: moves only).
    struct Masks {
        std::vector<std::vector<std::uint8_t>> texels;
        std::vector<gnomon::AlphaMask> masks;
        Masks() = default;
        Masks(Masks&&) noexcept = default;
        Masks& operator=(Masks&&) noexcept = default;
        Masks(const Masks&) = delete;
        Masks& operator=(const Masks&) = delete;
    } alpha;
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};
    gnomon::Camera camera;     ///< width and height set to the run's resolution
    gnomon::Light light;       ///< one omni point light
    std::string cameraSource;  ///< where the camera and light come from

    std::size_t triangleCount() const { return flags.size(); }
    std::size_t closedTriangleCount() const;
    std::size_t alphaTestedTriangleCount() const;
    bool alphaTested(std::size_t t) const {
        return !alphaMask.empty() && alphaMask[t] != gnomon::kOpaque;
    }
    float diagonal() const;  ///< length of the bounds' diagonal, world units
    gnomon::TriangleInput input() const;
};

struct SceneSet {
    std::vector<BenchScene> scenes;
    std::vector<std::string> skipped;  ///< one line per scene left out, with the reason
    std::string error;                 ///< a fatal problem (unknown key, unloadable file)
};

/// Loads the scenes named by `keys` (each one of knownSceneKeys()). `repoRoot` holds
/// assets/courtyard.glb; the shared scenes are looked up in repoRoot/../shared/scenes.
SceneSet loadBenchScenes(const std::vector<std::string>& keys,
                         const std::filesystem::path& repoRoot, std::uint32_t width,
                         std::uint32_t height);

}  // namespace gnomon::bench
