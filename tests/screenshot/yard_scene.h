#pragma once
// Small scenes whose shadows can be worked out on paper: an open ground square with a closed
// box floating above it, or an open tent roof. Every case that uses them names a few world
// points and says, from the geometry alone, whether each is lit.
//
// Geometry (metres, y up):
//   ground  open grid over [-4, 4] x [-4, 4] at y = 0, front face +y
//   box     closed cube [-0.5, 0.5] x [1, 2] x [-0.5, 0.5]
//   tent    open roof, front faces down: ridge y = 2 along x at z = 0, eaves y = 1.2 at
//           z = +-1, x in [-1, 1]
// A light at height 5 projects a point at height y onto the ground scaled by 5 / (5 - y)
// about the light's foot: the box's top corners by 5/3, its bottom corners by 5/4.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "brute_force_tracer.h"
#include "gnomon/camera.h"
#include "gnomon/engine/scene.h"
#include "test_scenes.h"

namespace gnomon::screenshot {

struct YardPart {
    std::string name;
    testing::IndexedMesh mesh;
    bool closed = false;
    glm::vec3 albedo{0.7f};
};

struct Yard {
    std::vector<YardPart> parts;
    /// One root node per part, in order, identity transforms, one colour per part.
    engine::Scene scene() const;
    /// The same triangles in the order FrameLoop flattens them (node order, then index order),
    /// built here from the parts, not through the engine, so triangle ids can be compared.
    reference::Triangles triangles() const;
};

Yard boxYard();
Yard tentYard();

/// The view of every yard case: from (0, 6, 7) towards (0, 0.5, 0), 50 degrees vertical. The
/// far half of the image shows the ground's far edge and background above it.
Camera yardCamera(std::uint32_t width, std::uint32_t height);

struct Pixel {
    std::uint32_t x = 0, y = 0;
};
/// The pixel whose centre ray passes nearest to `p` (inverse of CONTRACT.md's pixel rays), or
/// nothing if p is behind the eye or outside the image.
std::optional<Pixel> pixelOf(const Camera& camera, const glm::vec3& p);

}  // namespace gnomon::screenshot
