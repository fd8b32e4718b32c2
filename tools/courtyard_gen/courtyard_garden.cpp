#include "courtyard_garden.h"

#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "lathe_solid.h"
#include "lattice_solid.h"
#include "materials.h"
#include "rng.h"
#include "tree.h"

namespace gnomon::courtyard {
namespace {

constexpr double kEdge = 0.4;

constexpr glm::vec3 kCurbStone{0.45f, 0.42f, 0.36f};
constexpr glm::vec3 kGrass{0.11f, 0.24f, 0.05f};
constexpr glm::vec3 kSoil{0.13f, 0.08f, 0.04f};
constexpr glm::vec3 kPlanterClay{0.46f, 0.22f, 0.12f};
constexpr glm::vec3 kWellStone{0.38f, 0.36f, 0.33f};
constexpr glm::vec3 kWellWater{0.03f, 0.09f, 0.13f};
constexpr glm::vec3 kTimber{0.25f, 0.15f, 0.07f};
constexpr glm::vec3 kShingle{0.20f, 0.12f, 0.09f};
constexpr glm::vec3 kRope{0.48f, 0.40f, 0.26f};
constexpr glm::vec3 kCrateWood{0.40f, 0.25f, 0.11f};
constexpr glm::vec3 kBarrelWood{0.27f, 0.14f, 0.06f};

struct TreeSite {
    glm::dvec3 at;
    int variant;
    double yawDegrees;
};

}  // namespace

void addTrees(SceneBuilder& b, int root, std::uint64_t seed) {
    const int group = b.node("trees", root, {0.0, 0.0, 0.0});
    // Three shapes, two or three instances each (turned differently, so they do not read as
    // copies): broad, tall and slender, small.
    TreeShape broad;
    TreeShape tall;
    tall.trunkHeight = 4.4;
    tall.trunkRadius = 0.2;
    tall.branches = 7;
    tall.crownCentre = 4.9;
    tall.crownRadius = 1.7;
    tall.crownSquash = 1.1;
    tall.leaf = {0.12f, 0.27f, 0.08f};
    TreeShape small;
    small.trunkHeight = 2.8;
    small.trunkRadius = 0.16;
    small.branches = 5;
    small.crownCentre = 3.3;
    small.crownRadius = 1.5;
    small.cardsPerCluster = 30;
    small.cardSize = 0.8;
    small.leaf = {0.20f, 0.32f, 0.07f};
    const TreeShape shapes[3] = {broad, tall, small};
    int wood[3], leaves[3];
    for (int v = 0; v < 3; ++v) {
        TreeMeshes tree = makeTree("tree_" + std::to_string(v), shapes[v], b.seedFor(0x7EE0 + v),
                                   kMaterialLeaves);
        wood[v] = b.mesh(std::move(tree.wood));
        leaves[v] = b.mesh(std::move(tree.foliage));
    }
    LatheProfile curb;
    curb.closedLoop = true;
    curb.points = {{1.2, -0.05}, {1.45, -0.05}, {1.45, 0.2}, {1.4, 0.25}, {1.25, 0.25}, {1.2, 0.2}};
    const int curbMesh = b.mesh("tree_bed_curb", latheSolid(curb, kEdge, 32), kCurbStone);
    const int grassMesh =
        b.mesh("tree_bed_grass", cylinderSolid(1.22, -0.05, 0.14, 0.65, 32), kGrass);

    const TreeSite sites[] = {
        {{-15.0, 0.0, -9.5}, 0, 20.0}, {{-15.5, 0.0, -3.0}, 1, 140.0},
        {{15.5, 0.0, -9.5}, 1, 250.0}, {{16.0, 0.0, 12.5}, 0, 200.0},
        {{10.0, 0.0, 16.7}, 2, 75.0},  {{-4.0, 0.0, 16.5}, 2, 300.0},
    };
    Rng rng(mix64(seed ^ 0x7E5Eull));
    int index = 0;
    for (const TreeSite& site : sites) {
        const std::string name = "tree_" + std::to_string(index++);
        const int t = b.node(name, group, site.at);
        b.node(name + "_bed_curb", t, {0.0, 0.0, 0.0}, 0.0, curbMesh);
        b.node(name + "_bed_grass", t, {0.0, 0.0, 0.0}, 0.0, grassMesh);
        // The tree itself, turned and scaled (uniformly: closed stays closed) a little.
        const int plant = b.node(name + "_plant", t, {0.0, 0.05, 0.0},
                                 site.yawDegrees + rng.uniform(-10.0, 10.0));
        b.scene().nodes[plant].scale = glm::dvec3(rng.uniform(0.92, 1.08));
        b.node(name + "_wood", plant, {0.0, 0.0, 0.0}, 0.0, wood[site.variant]);
        b.node(name + "_leaves", plant, {0.0, 0.0, 0.0}, 0.0, leaves[site.variant]);
    }
}

void addPlanters(SceneBuilder& b, int root, std::uint64_t seed) {
    const int group = b.node("planters", root, {0.0, 0.0, 0.0});
    // A tub: base and four walls as one lattice (the middle column of cells left empty above
    // the base), so it is hollow and still one closed surface.
    const Solid tub = rectilinearSolid(
        {-0.6, -0.52, 0.52, 0.6}, {-0.02, 0.1, 0.62}, {-0.4, -0.32, 0.32, 0.4}, kEdge,
        [](int ix, int iy, int iz) { return iy == 0 || ix != 1 || iz != 1; });
    const int tubMesh = b.mesh("planter_tub", tub, kPlanterClay);
    const int soilMesh =
        b.mesh("planter_soil", boxSolid({-0.53, 0.08, -0.33}, {0.53, 0.5, 0.33}, kEdge), kSoil);
    const int bush = b.mesh(makeBush("planter_bush", 0.5, 44, 0.45, {0.13f, 0.28f, 0.06f},
                                     b.seedFor(0xB054), kMaterialLeaves));
    Rng rng(mix64(seed ^ 0x91A7ull));
    const double xs[4] = {-10.5, -4.5, 4.5, 10.5};
    for (int i = 0; i < 4; ++i) {
        const std::string name = "planter_" + std::to_string(i);
        const int p = b.node(name, group, {xs[i], 0.0, -13.4});
        b.node(name + "_tub", p, {0.0, 0.0, 0.0}, 0.0, tubMesh);
        b.node(name + "_soil", p, {0.0, 0.0, 0.0}, 0.0, soilMesh);
        b.node(name + "_bush", p, {0.0, 0.98, 0.0}, rng.uniform(0.0, 360.0), bush);
    }
}

void addWell(SceneBuilder& b, int root) {
    const int well = b.node("well", root, {-9.0, 0.0, 15.8}, 15.0);
    LatheProfile ring;
    ring.closedLoop = true;
    ring.points = {{0.95, -0.1}, {1.25, -0.1}, {1.25, 0.8}, {1.3, 0.8},
                   {1.3, 0.92},  {0.9, 0.92},  {0.9, 0.8},  {0.95, 0.8}};
    b.node("well_ring", well, {0.0, 0.0, 0.0}, 0.0,
           b.mesh("well_ring", latheSolid(ring, kEdge, 32), kWellStone));
    b.node("well_water", well, {0.0, 0.0, 0.0}, 0.0,
           b.mesh("well_water", cylinderSolid(0.97, -0.05, 0.35, kEdge, 32), kWellWater));
    // Posts stand on the ring's wall (sunk into it), the windlass runs between them.
    const int post =
        b.mesh("well_post", boxSolid({-0.08, 0.5, -0.08}, {0.08, 2.95, 0.08}, kEdge), kTimber);
    b.node("well_post_0", well, {-1.1, 0.0, 0.0}, 0.0, post);
    b.node("well_post_1", well, {1.1, 0.0, 0.0}, 0.0, post);
    const glm::dmat4 lying = glm::rotate(glm::dmat4(1.0), glm::radians(90.0), {0.0, 0.0, 1.0});
    b.node("well_windlass", well, {0.0, 2.35, 0.0}, 0.0,
           b.mesh("well_windlass", transformed(cylinderSolid(0.07, -1.17, 1.17, kEdge, 12), lying),
                  kTimber));
    // Roof: two boards pitched at 35 degrees meeting (overlapping) over the ridge beam; the
    // north one is the south one turned half round.
    const Solid board = boxSolid({-1.45, -0.03, 0.0}, {1.45, 0.03, 1.05}, kEdge);
    for (const int side : {-1, 1}) {
        const glm::dmat4 pitch =
            glm::rotate(glm::dmat4(1.0), glm::radians(side < 0 ? 180.0 : 0.0), {0.0, 1.0, 0.0}) *
            glm::rotate(glm::dmat4(1.0), glm::radians(35.0), {1.0, 0.0, 0.0});
        const char* name = side < 0 ? "well_roof_north" : "well_roof_south";
        b.node(name, well, {0.0, 2.92, 0.0}, 0.0,
               b.mesh(name, transformed(board, pitch), kShingle));
    }
    b.node("well_ridge", well, {0.0, 0.0, 0.0}, 0.0,
           b.mesh("well_ridge", boxSolid({-1.5, 2.86, -0.07}, {1.5, 2.98, 0.07}, kEdge), kTimber));
    b.node(
        "well_rope", well, {0.0, 0.0, 0.0}, 0.0,
        b.mesh("well_rope", boxSolid({-0.012, 1.45, -0.012}, {0.012, 2.3, 0.012}, kEdge), kRope));
    LatheProfile bucket;
    bucket.points = {{0.0, 1.18}, {0.13, 1.18}, {0.16, 1.46}, {0.0, 1.46}};
    b.node("well_bucket", well, {0.0, 0.0, 0.0}, 0.0,
           b.mesh("well_bucket", latheSolid(bucket, kEdge, 12), kTimber));
}

void addDaisStores(SceneBuilder& b, int root, std::uint64_t seed) {
    Rng rng(mix64(seed ^ 0x5705ull));
    const int group = b.node("dais_stores", root, {0.0, 0.0, 0.0});
    const int crate =
        b.mesh("store_crate", boxSolid({-0.4, 0.0, -0.4}, {0.4, 0.8, 0.4}, kEdge), kCrateWood);
    const glm::dvec3 crateAt[] = {{13.6, -0.02, 6.2}, {14.5, -0.02, 6.9}, {13.9, 0.77, 6.5}};
    for (int i = 0; i < 3; ++i) {
        b.node("store_crate_" + std::to_string(i), group, crateAt[i], rng.uniform(-30.0, 30.0),
               crate);
    }
    LatheProfile barrelProfile;
    barrelProfile.points = {{0.0, -0.02}, {0.36, -0.02}, {0.42, 0.25}, {0.45, 0.55},
                            {0.42, 0.85}, {0.36, 1.1},   {0.0, 1.1}};
    const int barrel = b.mesh("store_barrel", latheSolid(barrelProfile, kEdge, 16), kBarrelWood);
    const glm::dvec3 barrelAt[] = {{17.6, 0.0, 5.6}, {17.9, 0.0, 6.7}};
    for (int i = 0; i < 2; ++i) {
        b.node("store_barrel_" + std::to_string(i), group, barrelAt[i], rng.uniform(0.0, 360.0),
               barrel);
    }
}

}  // namespace gnomon::courtyard
