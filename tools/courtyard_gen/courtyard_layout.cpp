#include "courtyard_layout.h"

#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "arch_solid.h"
#include "character.h"
#include "courtyard_dressing.h"
#include "courtyard_garden.h"
#include "lathe_solid.h"
#include "lattice_solid.h"
#include "materials.h"
#include "rng.h"
#include "scene_builder.h"

namespace gnomon::courtyard {
namespace {

// Target triangle leg lengths, metres. The paper's courtyard has 31k triangles. At 0.4 m for
// everything the 40 x 40 m ground slab alone (top and bottom, 3200 m^2) would take 40k, so the
// large flat pieces (ground, walls: 0.9 m; roof, water: 0.65 m) get larger quads than the
// detailed ones (0.4 m). Thin round pieces are finer around than that (minimum segment counts
// below), since a column with fewer than 12-16 sides no longer reads as round.
constexpr double kEdgeLarge = 0.9;
constexpr double kEdgeMedium = 0.65;
constexpr double kEdge = 0.4;

// Linear RGB albedos.
constexpr glm::vec3 kPaving{0.30f, 0.27f, 0.22f};
constexpr glm::vec3 kWallStone{0.42f, 0.36f, 0.27f};
constexpr glm::vec3 kMarble{0.62f, 0.60f, 0.55f};
constexpr glm::vec3 kTerracotta{0.50f, 0.21f, 0.11f};
constexpr glm::vec3 kRoofTile{0.33f, 0.12f, 0.07f};
constexpr glm::vec3 kBasinStone{0.52f, 0.50f, 0.45f};
constexpr glm::vec3 kWater{0.05f, 0.15f, 0.24f};
constexpr glm::vec3 kBronze{0.36f, 0.22f, 0.09f};
constexpr glm::vec3 kDaisStone{0.40f, 0.37f, 0.31f};
constexpr glm::vec3 kCrateWood{0.40f, 0.25f, 0.11f};
constexpr glm::vec3 kBarrelWood{0.27f, 0.14f, 0.06f};
constexpr glm::vec3 kBenchWood{0.33f, 0.20f, 0.09f};
constexpr glm::vec3 kPaintedGreen{0.10f, 0.22f, 0.10f};

// Ground slab and the four walls. Walls are 0.8 m thick, outer faces 0.2 m inside the slab's
// edge, sunk 0.3 m into it (no coincident faces between meshes); east and west walls reach
// 0.2 m into the north and south ones for the same reason.
void addEnclosure(SceneBuilder& b, int root) {
    b.node(
        "ground", root, {0.0, 0.0, 0.0}, 0.0,
        b.mesh("ground", boxSolid({-20.0, -0.5, -20.0}, {20.0, 0.0, 20.0}, kEdgeLarge), kPaving));
    const int walls = b.node("walls", root, {0.0, 0.0, 0.0});
    const double height = 6.0;
    const int north = b.mesh(
        "wall_north", boxSolid({-19.8, -0.3, -0.4}, {19.8, height, 0.4}, kEdgeLarge), kWallStone);
    b.node("wall_north", walls, {0.0, 0.0, -19.4}, 0.0, north);
    // The gate: a 3.5 m x 4.2 m opening through the middle of the south wall.
    const Solid gateWall =
        rectilinearSolid({-19.8, -1.75, 1.75, 19.8}, {-0.3, 4.2, height}, {-0.4, 0.4}, kEdgeLarge,
                         [](int ix, int iy, int) { return !(ix == 1 && iy == 0); });
    b.node("wall_south", walls, {0.0, 0.0, 19.4}, 180.0,
           b.mesh("wall_south", gateWall, kWallStone));
    const int side = b.mesh(
        "wall_side", boxSolid({-19.2, -0.3, -0.4}, {19.2, height, 0.4}, kEdgeLarge), kWallStone);
    b.node("wall_east", walls, {19.4, 0.0, 0.0}, 90.0, side);
    b.node("wall_west", walls, {-19.4, 0.0, 0.0}, -90.0, side);
}

// Eleven columns 3 m apart carrying ten round-headed arch blocks and a roof slab that runs
// back into the north wall: a covered walk whose openings throw arched shadows.
void addArcade(SceneBuilder& b, int root) {
    const int arcade = b.node("arcade", root, {0.0, 0.0, -15.0});
    Solid column = boxSolid({-0.4, -0.1, -0.4}, {0.4, 0.3, 0.4}, kEdge);  // plinth
    LatheProfile shaft;
    shaft.points = {{0.0, 0.25},  {0.33, 0.25}, {0.33, 0.4},  {0.26, 0.5},
                    {0.26, 3.35}, {0.31, 3.45}, {0.31, 3.55}, {0.0, 3.55}};
    column.append(latheSolid(shaft, kEdge, 16));
    column.append(boxSolid({-0.375, 3.5, -0.375}, {0.375, 3.75, 0.375}, kEdge));  // capital
    const int columnMesh = b.mesh("column", column, kMarble);
    for (int i = 0; i <= 10; ++i) {
        b.node("column_" + std::to_string(i), arcade, {-15.0 + 3.0 * i, 0.0, 0.0}, 0.0, columnMesh);
    }
    // Springing 2 cm below the capital top and 1 cm overlap with each neighbour: pieces
    // interlock rather than touch, so no ray can slip through a seam. (Neighbours' fronts are
    // coplanar over that 2 cm strip; same plane, same colour, so it cannot show.)
    const int archMesh =
        b.mesh("arch", spandrelArch(1.1, 3.02, 1.65, -0.35, 0.35, kEdge), kTerracotta);
    for (int i = 0; i < 10; ++i) {
        b.node("arch_" + std::to_string(i), arcade, {-13.5 + 3.0 * i, 3.73, 0.0}, 0.0, archMesh);
    }
    // The wall's inner face is at z = -4 here; the roof reaches 0.3 m into it.
    b.node("arcade_roof", arcade, {0.0, 0.0, 0.0}, 0.0,
           b.mesh("arcade_roof", boxSolid({-15.7, 5.35, -4.3}, {15.7, 5.75, 0.45}, kEdgeMedium),
                  kRoofTile));
}

// Basin ring, water, a pillar carrying a bowl, a ball on top.
void addFountain(SceneBuilder& b, int root) {
    const int fountain = b.node("fountain", root, {0.0, 0.0, 0.0});
    LatheProfile basin;
    basin.closedLoop = true;
    basin.points = {{3.2, -0.1}, {3.7, -0.1}, {3.7, 0.55}, {3.62, 0.7}, {3.28, 0.7}, {3.2, 0.6}};
    b.node("fountain_basin", fountain, {0.0, 0.0, 0.0}, 0.0,
           b.mesh("fountain_basin", latheSolid(basin, kEdge, 16), kBasinStone));
    b.node("fountain_water", fountain, {0.0, 0.0, 0.0}, 0.0,
           b.mesh("fountain_water", cylinderSolid(3.24, -0.05, 0.42, kEdgeMedium, 16), kWater));
    LatheProfile pillar;
    pillar.points = {{0.0, 0.3},  {0.6, 0.3},  {0.6, 0.5}, {0.35, 0.75},
                     {0.28, 2.2}, {0.28, 2.5}, {0.0, 2.5}};
    b.node("fountain_pillar", fountain, {0.0, 0.0, 0.0}, 0.0,
           b.mesh("fountain_pillar", latheSolid(pillar, kEdge, 16), kBasinStone));
    LatheProfile bowl;
    bowl.points = {{0.0, 2.05}, {0.45, 2.05}, {1.25, 2.4}, {1.55, 2.7}, {1.6, 2.8},
                   {1.5, 2.8},  {1.2, 2.55},  {0.4, 2.3},  {0.0, 2.3}};
    b.node("fountain_bowl", fountain, {0.0, 0.0, 0.0}, 0.0,
           b.mesh("fountain_bowl", latheSolid(bowl, kEdge, 24), kBasinStone));
    b.node("fountain_finial", fountain, {0.0, 2.75, 0.0}, 0.0,
           b.mesh("fountain_finial", sphereSolid(0.28, kEdge, 16), kBronze));
}

// A platform against the east wall, 1.2 m high, reached by three steps from the west, with a
// ball on a plinth. Built with its steps along local +Z and turned to face the fountain.
void addDais(SceneBuilder& b, int root) {
    const int dais = b.node("dais", root, {14.0, 0.0, 0.0}, -90.0);
    // z intervals: platform (reaching 0.2 m into the east wall), then three 0.4 m treads;
    // y intervals: 0.3 m risers above a 0.1 m footing sunk into the ground.
    const Solid stepped =
        rectilinearSolid({-4.0, 4.0}, {-0.1, 0.3, 0.6, 0.9, 1.2}, {-5.2, 0.0, 0.4, 0.8, 1.2}, kEdge,
                         [](int, int iy, int iz) { return iy < 4 - iz; });
    b.node("dais_steps", dais, {0.0, 0.0, 0.0}, 0.0, b.mesh("dais_steps", stepped, kDaisStone));
    b.node("dais_plinth", dais, {0.0, 1.18, -2.6}, 0.0,
           b.mesh("dais_plinth", boxSolid({-0.5, 0.0, -0.5}, {0.5, 1.4, 0.5}, kEdge), kMarble));
    b.node("dais_ball", dais, {0.0, 1.18 + 1.4 + 0.57, -2.6}, 0.0,
           b.mesh("dais_ball", sphereSolid(0.6, kEdge, 24), kBronze));
}

// A free-standing arch on two posts in the west half.
void addGardenArch(SceneBuilder& b, int root) {
    const int group = b.node("garden_arch", root, {-13.0, 0.0, 3.0}, 90.0);
    const int post =
        b.mesh("garden_arch_post", boxSolid({-0.25, -0.05, -0.25}, {0.25, 3.0, 0.25}, kEdge),
               kPaintedGreen);
    b.node("garden_arch_post_0", group, {-1.5, 0.0, 0.0}, 0.0, post);
    b.node("garden_arch_post_1", group, {1.5, 0.0, 0.0}, 0.0, post);
    // 0.4 m footings and 0.4 m depth on 0.5 m posts: no coplanar faces with the posts.
    b.node("garden_arch_arch", group, {0.0, 2.98, 0.0}, 0.0,
           b.mesh("garden_arch_arch", halfAnnulusArch(1.3, 1.7, -0.2, 0.2, kEdge), kPaintedGreen));
}

void addProps(SceneBuilder& b, int root, std::uint64_t seed) {
    Rng rng(mix64(seed ^ 0xC0FFEEull));
    const int props = b.node("props", root, {0.0, 0.0, 0.0});

    const int crate =
        b.mesh("crate", boxSolid({-0.5, 0.0, -0.5}, {0.5, 1.0, 0.5}, kEdge), kCrateWood);
    const glm::dvec3 crateAt[] = {{-15.0, -0.02, 14.0}, {-13.7, -0.02, 14.6}, {-14.4, 0.97, 14.3}};
    for (int i = 0; i < 3; ++i) {
        b.node("crate_" + std::to_string(i), props, crateAt[i], rng.uniform(-40.0, 40.0), crate);
    }

    LatheProfile barrelProfile;
    barrelProfile.points = {{0.0, -0.02}, {0.36, -0.02}, {0.42, 0.25}, {0.45, 0.55},
                            {0.42, 0.85}, {0.36, 1.1},   {0.0, 1.1}};
    const int barrel = b.mesh("barrel", latheSolid(barrelProfile, kEdge, 16), kBarrelWood);
    const glm::dvec3 barrelAt[] = {
        {-12.2, 0.0, 15.2}, {-16.4, 0.0, 13.2}, {16.8, 0.0, 14.5}, {16.0, 0.0, 15.8}};
    for (int i = 0; i < 4; ++i) {
        const glm::dvec3 jitter(rng.uniform(-0.15, 0.15), 0.0, rng.uniform(-0.15, 0.15));
        b.node("barrel_" + std::to_string(i), props, barrelAt[i] + jitter, rng.uniform(0.0, 360.0),
               barrel);
    }

    // Legs, seat and back of a bench as one lattice solid; the sitter faces local -Z.
    const Solid benchSolid =
        rectilinearSolid({-1.0, -0.88, 0.88, 1.0}, {-0.02, 0.42, 0.52, 1.0}, {-0.25, 0.13, 0.25},
                         kEdge, [](int ix, int iy, int iz) {
                             if (iy == 0) return ix != 1;  // legs
                             if (iy == 1) return true;     // seat
                             return iz == 1;               // back
                         });
    const int bench = b.mesh("bench", benchSolid, kBenchWood);
    b.node("bench_east", props, {6.6, 0.0, 0.0}, 90.0, bench);
    b.node("bench_west", props, {-6.6, 0.0, 0.0}, -90.0, bench);
    b.node("bench_north", props, {0.0, 0.0, -6.6}, 180.0, bench);
    // Two more in the shade of the trees by the east and west walls, facing the fountain.
    b.node("bench_tree_east", props, {12.4, 0.0, -9.3}, 90.0, bench);
    b.node("bench_tree_west", props, {-11.9, 0.0, -9.6}, -90.0, bench);

    // Balls on pedestals on the diagonals around the fountain.
    const int pedestal =
        b.mesh("pedestal", boxSolid({-0.35, -0.02, -0.35}, {0.35, 1.1, 0.35}, kEdge), kMarble);
    const int ball = b.mesh("ball", sphereSolid(0.4, kEdge, 16), kMarble);
    for (int i = 0; i < 4; ++i) {
        const double sx = (i & 1) ? 1.0 : -1.0;
        const double sz = (i & 2) ? 1.0 : -1.0;
        const glm::dvec3 at(5.4 * sx, 0.0, 5.4 * sz);
        b.node("pedestal_" + std::to_string(i), props, at, 45.0, pedestal);
        b.node("ball_" + std::to_string(i), props, at + glm::dvec3(0.0, 1.1 + 0.38, 0.0), 0.0,
               ball);
    }
}

}  // namespace

CourtyardScene buildCourtyard(std::uint64_t seed) {
    CourtyardScene scene;
    SceneBuilder b(scene, seed);
    addMaterials(scene, seed);
    const int root = b.node("courtyard", -1, {0.0, 0.0, 0.0});
    addEnclosure(b, root);
    addArcade(b, root);
    addFountain(b, root);
    addDais(b, root);
    addGardenArch(b, root);
    addProps(b, root, seed);
    addTrees(b, root, seed);
    addPlanters(b, root, seed);
    addWell(b, root);
    addDaisStores(b, root, seed);
    addBanners(b, root);
    addHangingSign(b, root);
    addWeatherVane(b, root);
    addTorchHolders(b, root);
    // Round the fountain, between its basin (3.7 m) and the benches (6.35 m).
    addWalker(b, root, {0.0, 0.0, 0.0}, 4.9);
    // Just inside the gate, a little off-centre, looking across the fountain to the arcade.
    b.camera("overview", root, {5.5, 2.4, 15.5}, {-1.0, 1.8, -12.0}, 60.0);
    return scene;
}

}  // namespace gnomon::courtyard
