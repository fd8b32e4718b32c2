#include "agreement_scenes.h"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

#include "asset_scenes.h"

namespace gnomon::testing {
namespace {

glm::mat4 place(const glm::vec3& at, float yawDegrees = 0.0f, const glm::vec3& scale = {1, 1, 1}) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), at);
    m = glm::rotate(m, glm::radians(yawDegrees), {0.0f, 1.0f, 0.0f});
    return glm::scale(m, scale);
}

// The ground of the shell scenes: y = 0, 12 x 12, facing up, two-sided.
IndexedMesh ground() {
    return grid({-6.0f, 0.0f, -6.0f}, {0, 0, 12}, {12, 0, 0}, 6, 6);
}

// An open shell (two-sided, so not closed) with a light inside: what leaves the holes lights
// the ground, a closed box and blob outside and a screen; a sphere inside shadows part of it.
TestScene lanternScene() {
    TestScene s;
    s.name = "lantern";
    s.add(ground(), false);
    s.add(cubeShell({0.0f, 1.5f, 0.0f}, 0.75f, 4,
                    {{0, 1, 2},
                     {0, 2, 1},
                     {1, 1, 1},
                     {1, 2, 2},
                     {2, 1, 1},
                     {3, 2, 1},
                     {3, 1, 2},
                     {4, 0, 0},
                     {4, 3, 2},
                     {5, 1, 1},
                     {5, 2, 2}}),
          false);
    s.add(transformed(icosphere(2), place({0.25f, 1.2f, -0.2f}, 0.0f, glm::vec3(0.2f))), true);
    s.add(transformed(box({0.5f, 0.5f, 0.5f}), place({2.5f, 0.5f, 0.8f}, 25.0f)), true);
    s.add(transformed(blob(2, 0.15f, 0.7f), place({-2.2f, 0.6f, -1.5f}, 0.0f, glm::vec3(0.6f))),
          true);
    s.add(grid({-3.0f, 0.0f, -3.0f}, {0, 0, 6}, {0, 3, 0}, 6, 3), false);
    s.views = {view({4.5f, 4.0f, 5.5f}, {0.0f, 0.8f, 0.0f}, 50.0f),
               view({-1.0f, 1.3f, 4.0f}, {-1.5f, 0.8f, -1.0f}, 65.0f)};
    s.lights = {pointLight({0.1f, 1.55f, 0.05f}),
                spotLight({0.0f, 2.0f, 0.1f}, {0.2f, -1.0f, 0.1f}, 100.0f),
                sunLight({0.3f, -1.0f, 0.2f})};
    return s;
}

// A closed box of 6 x 8 x 8 quads around a light (watertightness: everything outside is dark
// for the lights inside), standing above the ground; the sun casts its shadow.
TestScene sealedScene() {
    TestScene s;
    s.name = "sealed";
    s.add(ground(), false);
    s.add(cubeShell({0.0f, 1.25f, 0.0f}, 1.0f, 8), true);
    s.add(transformed(box({0.4f, 0.4f, 0.4f}), place({2.2f, 0.4f, -1.0f}, 30.0f)), true);
    s.add(transformed(blob(2, 0.2f, 1.3f), place({-2.0f, 0.5f, 1.5f}, 0.0f, glm::vec3(0.5f))),
          true);
    s.views = {view({3.5f, 3.0f, 4.5f}, {0.0f, 0.8f, 0.0f}, 55.0f),
               view({-4.5f, 0.8f, -3.0f}, {0.0f, 0.6f, 0.0f}, 60.0f)};
    s.lights = {pointLight({0.13f, 1.3f, -0.07f}),
                spotLight({0.2f, 1.0f, 0.1f}, {1.0f, -0.3f, 0.2f}, 120.0f),
                sunLight({-0.4f, -1.0f, -0.25f})};
    return s;
}

}  // namespace

IndexedMesh cubeShell(const glm::vec3& c, float h, int n, const std::vector<ShellHole>& holes) {
    // Corner and edge vectors of each face, u x v pointing out.
    const float s = 2.0f * h;
    const glm::vec3 lo = c - glm::vec3(h);
    const struct {
        glm::vec3 origin, u, v;
    } faces[6] = {
        {{c.x + h, lo.y, lo.z}, {0, s, 0}, {0, 0, s}}, {lo, {0, 0, s}, {0, s, 0}},
        {{lo.x, c.y + h, lo.z}, {0, 0, s}, {s, 0, 0}}, {lo, {s, 0, 0}, {0, 0, s}},
        {{lo.x, lo.y, c.z + h}, {s, 0, 0}, {0, s, 0}}, {lo, {0, s, 0}, {s, 0, 0}},
    };
    IndexedMesh m;
    for (int f = 0; f < 6; ++f) {
        const auto base = std::uint32_t(m.positions.size());
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i)
                m.positions.push_back(faces[f].origin + (float(i) / float(n)) * faces[f].u +
                                      (float(j) / float(n)) * faces[f].v);
        auto at = [&](int i, int j) { return base + std::uint32_t(j * (n + 1) + i); };
        for (int j = 0; j < n; ++j) {
            for (int i = 0; i < n; ++i) {
                const bool hole = std::any_of(holes.begin(), holes.end(), [&](const ShellHole& o) {
                    return o.face == f && o.i == i && o.j == j;
                });
                if (hole) continue;
                m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1),
                                                   at(i, j), at(i + 1, j + 1), at(i, j + 1)});
            }
        }
    }
    return m;
}

std::vector<std::string> agreementSceneNames() {
    return {"courtyard", "stanford_bunny", "open_plane", "foliage", "lantern",
            "sealed",    "boxes",          "room",       "grazing", "cube_edges"};
}

std::optional<TestScene> agreementScene(const std::string& name, std::string& why) {
    if (name == "courtyard") return courtyardScene(why);
    if (name == "stanford_bunny") return bunnyScene(why);
    if (name == "lantern") return lanternScene();
    if (name == "sealed") return sealedScene();
    return generatedScene(name);
}

}  // namespace gnomon::testing
