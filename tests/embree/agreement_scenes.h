#pragma once
// The scenes Gnomon is compared with Embree on: the courtyard asset, the Stanford bunny, the
// generated scenes of tests/shadows (open sheets, alpha-cut leaf cards and a lattice fence,
// interpenetrating boxes, a closed room lit from inside, a grazing light, a light at the corner
// of its cube), and two shells around a light: a lantern with holes and a sealed, finely
// subdivided box. Every scene carries one light of each
// type: point, spot and directional.

#include <optional>
#include <string>
#include <vector>

#include "test_scenes.h"

namespace gnomon::testing {

/// Report order.
std::vector<std::string> agreementSceneNames();

/// The named scene, or empty with `why` set when its file is missing or does not load.
std::optional<TestScene> agreementScene(const std::string& name, std::string& why);

/// Six faces of the axis-aligned cube centre +- half, each split into n x n quads (two
/// triangles each), counter-clockwise seen from outside, with the quads (face, i, j) listed in
/// `holes` left out. Dyadic centre, half and n give shared edges bit-identical vertices.
struct ShellHole {
    int face, i, j;  ///< face 0..5: +x, -x, +y, -y, +z, -z
};
IndexedMesh cubeShell(const glm::vec3& centre, float half, int n,
                      const std::vector<ShellHole>& holes = {});

}  // namespace gnomon::testing
