#include "test_scenes.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace gnomon::testing {

namespace {

glm::mat4 place(const glm::vec3& at, const glm::vec3& eulerDegrees = glm::vec3(0.0f),
                const glm::vec3& scale = glm::vec3(1.0f)) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), at);
    m = glm::rotate(m, glm::radians(eulerDegrees.y), {0.0f, 1.0f, 0.0f});
    m = glm::rotate(m, glm::radians(eulerDegrees.x), {1.0f, 0.0f, 0.0f});
    m = glm::rotate(m, glm::radians(eulerDegrees.z), {0.0f, 0.0f, 1.0f});
    return glm::scale(m, scale);
}

// Every vertex of a grid moved along `normal` by f(position).
template <class F>
IndexedMesh displaced(IndexedMesh mesh, const glm::vec3& normal, F&& f) {
    for (glm::vec3& p : mesh.positions)
        p += f(p) * normal;
    return mesh;
}

TestScene blobScene() {
    TestScene s;
    s.name = "blob";
    s.add(blob(3, 0.2f, 0.0f), true);
    s.add(transformed(blob(2, 0.15f, 1.7f),
                      place({0.4f, 0.9f, 0.1f}, {0, 0, 20}, {0.35f, 0.6f, 0.35f})),
          true);
    s.add(grid({-4.0f, -1.25f, -4.0f}, {0, 0, 8}, {8, 0, 0}, 6, 6), false);
    s.views = {view({2.6f, 1.6f, 3.4f}, {0.0f, -0.3f, 0.0f}, 45.0f),
               view({-3.0f, -0.6f, 2.5f}, {0.0f, 0.0f, 0.0f}, 50.0f)};
    s.lights = {pointLight({2.5f, 4.0f, 1.5f}),
                spotLight({-2.5f, 3.0f, 2.0f}, {2.5f, -3.5f, -2.0f}, 50.0f),
                sunLight({-0.4f, -1.0f, -0.3f})};
    return s;
}

TestScene openPlaneScene() {
    TestScene s;
    s.name = "open_plane";
    s.add(displaced(grid({-2.0f, -1.5f, 0.0f}, {4, 0, 0}, {0, 3, 0}, 12, 10), {0, 0, 1},
                    [](const glm::vec3& p) {
                        return 0.15f * std::sin(1.5f * p.x) * std::cos(2.0f * p.y);
                    }),
          false);
    s.add(transformed(icosphere(2), place({0.3f, 0.2f, 0.9f}, {}, glm::vec3(0.4f))), true);
    s.add(transformed(box({0.4f, 0.3f, 0.3f}), place({-0.5f, -0.3f, -0.9f}, {20, 35, 10})), true);
    s.views = {view({0.8f, 0.6f, 4.5f}, {0, 0, 0}, 50.0f),
               view({-0.6f, -0.5f, -4.5f}, {0, 0, 0}, 50.0f)};
    s.lights = {pointLight({1.2f, 1.5f, 3.0f}),
                spotLight({-1.0f, 1.0f, -3.0f}, {1.0f, -1.0f, 3.0f}, 60.0f),
                sunLight({-0.3f, -0.4f, -1.0f})};
    return s;
}

TestScene boxesScene() {
    TestScene s;
    s.name = "boxes";
    s.add(transformed(box({1.0f, 0.5f, 0.7f}), place({0, 0, 0}, {0, 20, 0})), true);
    s.add(transformed(box({0.4f, 1.2f, 0.4f}), place({0.5f, 0.3f, 0.2f}, {10, 0, 15})), true);
    s.add(transformed(box({0.8f, 0.8f, 0.8f}), place({-1.2f, 0.3f, -0.5f}, {30, 45, 0})), true);
    s.add(transformed(box({1.5f, 0.1f, 0.3f}), place({0.2f, 0.7f, -0.3f}, {0, 60, 5})), true);
    s.add(transformed(box({0.3f, 0.3f, 0.3f}), place({1.5f, -0.2f, 1.0f}, {45, 0, 0})), true);
    s.add(grid({-4.0f, -0.45f, -4.0f}, {0, 0, 8}, {8, 0, 0}, 6, 6), false);
    s.views = {view({3.5f, 2.5f, 4.0f}, {0.0f, 0.2f, 0.0f}, 45.0f),
               view({-3.0f, 1.0f, -3.5f}, {0.0f, 0.2f, 0.0f}, 50.0f)};
    s.lights = {pointLight({2.0f, 3.5f, 1.0f}),
                spotLight({-3.0f, 4.0f, 2.0f}, {3.0f, -4.0f, -2.0f}, 45.0f),
                sunLight({-0.5f, -1.0f, 0.2f})};
    return s;
}

TestScene roomScene() {
    TestScene s;
    s.name = "room";
    // Closed with inward winding: from inside, the walls show their front faces.
    s.add(transformed(flipped(box({5.0f, 2.0f, 5.0f})), place({0.0f, 2.0f, 0.0f})), true);
    s.add(transformed(box(glm::vec3(0.6f)), place({1.0f, 0.6f, -1.0f}, {0, 30, 0})), true);
    s.add(transformed(blob(2, 0.2f, 0.5f), place({-1.5f, 0.8f, 0.5f}, {}, glm::vec3(0.5f))), true);
    s.add(grid({-0.5f, 1.0f, 0.5f}, {0, 0, 1.5f}, {2, 0, 0}, 2, 2),
          false);  // a two-sided table top
    s.add(transformed(icosphere(2), place({0.5f, 2.8f, 0.5f}, {}, glm::vec3(0.3f))), true);
    s.views = {view({-4.0f, 3.0f, 4.0f}, {1.0f, 0.5f, -1.0f}, 70.0f),
               view({4.2f, 1.0f, -4.0f}, {-1.0f, 1.5f, 1.0f}, 80.0f)};
    s.lights = {pointLight({0.2f, 3.5f, 0.1f}),
                spotLight({3.0f, 3.8f, -3.0f}, {-0.5f, -1.0f, 0.5f}, 80.0f),
                sunLight({0.2f, -1.0f, 0.1f})};
    return s;
}

TestScene grazingScene() {
    TestScene s;
    s.name = "grazing";
    s.add(grid({-20.0f, 0.0f, -20.0f}, {0, 0, 40}, {40, 0, 0}, 10, 10), false);
    s.add(transformed(box({0.5f, 0.25f, 0.5f}), place({-5.0f, 0.25f, 2.0f}, {0, 10, 0})), true);
    s.add(transformed(box({0.5f, 0.25f, 0.5f}), place({3.0f, 0.25f, -4.0f}, {0, 40, 0})), true);
    s.add(transformed(box({1.0f, 0.25f, 0.3f}), place({8.0f, 0.25f, 6.0f}, {0, -25, 0})), true);
    s.add(transformed(box({0.4f, 0.25f, 0.4f}), place({0.0f, 0.25f, 0.0f}, {0, 5, 0})), true);
    s.add(transformed(blob(2, 0.15f, 2.0f), place({-2.0f, 0.5f, -3.0f}, {}, glm::vec3(0.6f))),
          true);
    // A light 0.3 above the ground, 25 away, and a spot 0.15 above it aimed along the ground.
    s.lights = {pointLight({-25.0f, 0.3f, 0.4f}),
                spotLight({22.0f, 0.15f, -3.0f}, {-1.0f, -0.004f, 0.1f}, 30.0f),
                sunLight({1.0f, -0.02f, 0.1f})};
    s.views = {view({0.0f, 8.0f, 14.0f}, {0, 0, 0}, 60.0f),
               view({1.0f, 0.35f, 19.0f}, {0.0f, 0.1f, 0.0f}, 40.0f)};
    return s;
}

// The light sits at the origin, so the edges and corners of its cube map are the directions
// with |dx| == |dy|, |dx| == |dz| or |dy| == |dz|: on the ground y = -1 those are the square
// |x| = 1, |z| = 1 and the diagonals beyond it. Occluders sit exactly on edge and corner
// directions so their shadows straddle the face boundaries.
TestScene cubeEdgeScene() {
    TestScene s;
    s.name = "cube_edges";
    // 7 x 7 quads: no grid line falls on x = +-1 or z = +-1 (ground edges would be eye ties).
    s.add(grid({-4.0f, -1.0f, -4.0f}, {0, 0, 8}, {8, 0, 0}, 7, 7), false);
    s.add(grid({2.5f, -1.0f, -4.0f}, {0, 3, 0}, {0, 0, 8}, 3, 5), false);
    s.add(grid({-4.0f, -1.0f, -2.5f}, {8, 0, 0}, {0, 3, 0}, 5, 3), false);
    const glm::vec3 onEdges[] = {{1, -1, 0},     {-1, -1, 0},   {0, -1, 1},  {0, -1, -1},
                                 {1, -1, 1},     {-1, -1, 1},   {1, -1, -1}, {-1, -1, -1},
                                 {1, -0.5f, -1}, {-1, -0.5f, 1}};
    int k = 0;
    for (const glm::vec3& d : onEdges) {
        const glm::vec3 at = 0.55f * glm::normalize(d);
        if (k % 2 == 0) {
            s.add(transformed(icosphere(1), place(at, {}, glm::vec3(0.09f))), true);
        } else {
            // A small open quad across the edge, tilted so no side lines up with the edge.
            s.add(transformed(grid({-0.08f, -0.08f, 0.0f}, {0.16f, 0, 0}, {0, 0.16f, 0}, 1, 1),
                              place(at, {35.0f + 10.0f * float(k), 20.0f * float(k), 17.0f})),
                  false);
        }
        ++k;
    }
    s.views = {view({0.3f, 2.0f, 4.5f}, {0.0f, -1.0f, 0.0f}, 60.0f),
               view({-2.0f, 0.8f, 3.6f}, {0.5f, -0.6f, -0.5f}, 70.0f)};
    // A spot of 90 degrees around -y: its cone boundary passes through the cube's edge
    // directions (1, -1, 0) and friends.
    s.lights = {pointLight({0.0f, 0.0f, 0.0f}),
                spotLight({0.0f, 0.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, 90.0f),
                sunLight({0.3f, -1.0f, 0.2f})};
    return s;
}

// Leaf cards and a fence: open quads cut out by alpha masks (issue 4), tilted so the shadows
// of their holes fall on the ground, on each other and on a closed trunk. A 16 x 16 mask of
// round leaves and a 8 x 8 lattice, wrapped over several repeats (uv beyond [0, 1]).
MaskImage leafMask() {
    MaskImage m;
    m.width = m.height = 16;
    m.alpha.resize(256);
    for (std::uint32_t y = 0; y < 16; ++y)
        for (std::uint32_t x = 0; x < 16; ++x) {
            const float dx = (float(x) + 0.5f) / 8.0f - 1.0f, dy = (float(y) + 0.5f) / 8.0f - 1.0f;
            const float r = std::sqrt(dx * dx + dy * dy);
            // A soft-edged disc: alpha falls through the cutoff across a few texels.
            m.alpha[y * 16 + x] =
                std::uint8_t(std::clamp(255.0f * (1.3f - r * 1.2f), 0.0f, 255.0f));
        }
    m.cutoff = 0.5f;
    return m;
}

MaskImage latticeMask() {
    MaskImage m;
    m.width = m.height = 8;
    m.alpha.resize(64);
    for (std::uint32_t y = 0; y < 8; ++y)
        for (std::uint32_t x = 0; x < 8; ++x)
            m.alpha[y * 8 + x] = (x < 2 || y < 2) ? 255 : 0;
    m.cutoff = 0.3f;
    return m;
}

// Not a power of two on either side: the alpha kernel (trace/alpha_lanes.inl) takes its scalar
// path for such masks, so the scene checks both paths against the reference.
MaskImage slatMask() {
    MaskImage m;
    m.width = 12;
    m.height = 5;
    m.alpha.resize(60);
    for (std::uint32_t y = 0; y < 5; ++y)
        for (std::uint32_t x = 0; x < 12; ++x)
            m.alpha[y * 12 + x] = (x % 4 < 3 && y != 2) ? 200 : 40;
    m.cutoff = 0.5f;
    return m;
}

// Four texels in one row, solid and open in turn: the SIMD alpha test reads a power-of-two
// mask's bytes with a 32-bit gather, each lane the four bytes ending at its texel, and below
// texel 3 the table's first four (Simd::gatherBytes). Every texel here is one of those, and
// each differs from its neighbours, so a byte taken from the wrong place of the word changes
// the picture.
MaskImage stripeMask() {
    MaskImage m;
    m.width = 4;
    m.height = 1;
    m.alpha = {255, 0, 255, 0};
    m.cutoff = 0.5f;
    return m;
}

TestScene foliageScene() {
    TestScene s;
    s.name = "foliage";
    s.masks = {leafMask(), latticeMask(), slatMask(), stripeMask()};
    s.add(grid({-3.0f, 0.0f, -3.0f}, {0, 0, 6}, {6, 0, 0}, 4, 4), false);
    s.add(transformed(box({0.12f, 0.8f, 0.12f}), place({0.0f, 0.8f, 0.0f})), true);
    for (int k = 0; k < 5; ++k) {
        const float a = 1.2566f * float(k);
        const IndexedMesh card =
            transformed(grid({-0.6f, -0.4f, 0.0f}, {1.2f, 0, 0}, {0, 0.8f, 0}, 2, 2),
                        place({0.45f * std::cos(a), 1.5f + 0.12f * float(k), 0.45f * std::sin(a)},
                              {35.0f + 8.0f * float(k), 72.0f * float(k), 10.0f}));
        s.addAlpha(card, 0, [&](const glm::vec3& p) {
            return glm::vec2(1.7f * (p.x + p.y) + 0.3f * float(k), 2.1f * (p.z - p.y));
        });
    }
    const IndexedMesh fence = grid({-2.0f, 0.0f, -1.5f}, {4.0f, 0, 0}, {0, 1.2f, 0}, 3, 1);
    s.addAlpha(fence, 1, [](const glm::vec3& p) { return glm::vec2(p.x * 1.5f, -p.y * 2.5f); });
    const IndexedMesh slats =
        transformed(grid({-0.8f, -0.5f, 0.0f}, {1.6f, 0, 0}, {0, 1.0f, 0}, 2, 2),
                    place({1.4f, 1.1f, -0.6f}, {20.0f, -40.0f, 0.0f}));
    s.addAlpha(slats, 2, [](const glm::vec3& p) { return glm::vec2(0.9f * p.x, 1.3f * p.y); });
    const IndexedMesh stripes =
        transformed(grid({-0.5f, -0.4f, 0.0f}, {1.0f, 0, 0}, {0, 0.8f, 0}, 2, 2),
                    place({-1.1f, 1.0f, 0.7f}, {15.0f, 35.0f, 0.0f}));
    s.addAlpha(stripes, 3,
               [](const glm::vec3& p) { return glm::vec2(2.3f * p.x + 0.7f * p.y, 0.5f); });
    s.views = {view({2.5f, 2.2f, 3.5f}, {0.0f, 0.8f, 0.0f}, 50.0f),
               view({-1.0f, 1.0f, -4.0f}, {0.0f, 0.6f, 0.5f}, 55.0f)};
    s.lights = {pointLight({1.0f, 3.5f, 1.5f}),
                spotLight({-1.5f, 3.0f, -2.5f}, {1.5f, -2.5f, 2.5f}, 60.0f),
                sunLight({0.3f, -1.0f, 0.6f})};
    return s;
}

// Deep overdraw: large open panels stacked along the view, listed in an order unrelated to
// their depth, so the eye grid lists its tiles nearest first and the tile pass culls the
// panels hidden behind nearer ones (trace/eye_tile.cpp). Their rectangles cover the first
// view's image about 20 times; tilts make neighbouring panels cross, and the second view
// looks along the stack from the side.
TestScene layersScene() {
    TestScene s;
    s.name = "layers";
    constexpr int kPanels = 18;
    for (int k = 0; k < kPanels; ++k) {
        const int slot = (k * 7) % kPanels;  // 7 is prime to 18: every depth slot once
        const float z = -6.0f + 0.35f * float(slot);
        const float sx = 0.9f * std::sin(1.7f * float(k)), sy = 0.6f * std::cos(2.3f * float(k));
        s.add(transformed(grid({-4.0f, -3.0f, 0.0f}, {8.0f, 0, 0}, {0, 6.0f, 0}, 3, 3),
                          place({sx, 1.0f + sy, z},
                                {25.0f * std::sin(0.9f * float(k)),
                                 30.0f * std::cos(1.3f * float(k)), 10.0f * float(k % 3)})),
              false);
    }
    s.add(transformed(blob(2, 0.2f, 0.7f), place({0.8f, 0.6f, 1.2f}, {}, glm::vec3(0.7f))), true);
    s.add(grid({-8.0f, -2.5f, -9.0f}, {0, 0, 12}, {16, 0, 0}, 4, 4), false);
    s.views = {view({0.3f, 1.2f, 6.0f}, {0.0f, 0.9f, -2.0f}, 55.0f),
               view({5.5f, 2.0f, 3.0f}, {-0.5f, 0.8f, -3.0f}, 60.0f)};
    s.lights = {pointLight({-2.0f, 4.0f, 4.0f}),
                spotLight({3.0f, 3.5f, 5.0f}, {-3.0f, -2.5f, -7.0f}, 50.0f),
                sunLight({0.3f, -0.6f, -1.0f})};
    return s;
}

}  // namespace

IndexedMesh icosphere(int level) {
    const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
    IndexedMesh m;
    m.positions = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                   {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    m.indices = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                 4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                 6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
    for (glm::vec3& p : m.positions)
        p = glm::normalize(p);
    for (int l = 0; l < level; ++l) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
        auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            const auto key = std::minmax(a, b);
            const auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            m.positions.push_back(glm::normalize(m.positions[a] + m.positions[b]));
            const auto id = std::uint32_t(m.positions.size() - 1);
            mid.emplace(key, id);
            return id;
        };
        std::vector<std::uint32_t> next;
        for (std::size_t i = 0; i < m.indices.size(); i += 3) {
            const std::uint32_t a = m.indices[i], b = m.indices[i + 1], c = m.indices[i + 2];
            const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        m.indices = std::move(next);
    }
    return m;
}

IndexedMesh blob(int level, float bumpiness, float phase) {
    IndexedMesh m = icosphere(level);
    for (glm::vec3& p : m.positions) {
        const float r =
            1.0f + bumpiness * (0.6f * std::sin(3.0f * p.x + phase) * std::sin(2.0f * p.y + 1.0f) +
                                0.4f * std::cos(4.0f * p.z - p.x + 2.0f * phase));
        p *= r;
    }
    return m;
}

IndexedMesh box(const glm::vec3& h) {
    IndexedMesh m;
    for (int i = 0; i < 8; ++i)
        m.positions.push_back({(i & 1) ? h.x : -h.x, (i & 2) ? h.y : -h.y, (i & 4) ? h.z : -h.z});
    // Quads counter-clockwise seen from outside: +x, -x, +y, -y, +z, -z.
    const std::uint32_t quads[6][4] = {{1, 3, 7, 5}, {0, 4, 6, 2}, {2, 6, 7, 3},
                                       {0, 1, 5, 4}, {4, 5, 7, 6}, {0, 2, 3, 1}};
    for (const auto& q : quads)
        m.indices.insert(m.indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
    return m;
}

IndexedMesh grid(const glm::vec3& origin, const glm::vec3& u, const glm::vec3& v, int nu, int nv) {
    IndexedMesh m;
    for (int j = 0; j <= nv; ++j)
        for (int i = 0; i <= nu; ++i)
            m.positions.push_back(origin + (float(i) / float(nu)) * u + (float(j) / float(nv)) * v);
    auto at = [&](int i, int j) { return std::uint32_t(j * (nu + 1) + i); };
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i)
            m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                               at(i + 1, j + 1), at(i, j + 1)});
    return m;
}

IndexedMesh transformed(IndexedMesh mesh, const glm::mat4& m) {
    for (glm::vec3& p : mesh.positions)
        p = glm::vec3(m * glm::vec4(p, 1.0f));
    return mesh;
}

IndexedMesh flipped(IndexedMesh mesh) {
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3)
        std::swap(mesh.indices[i + 1], mesh.indices[i + 2]);
    return mesh;
}

void TestScene::add(const IndexedMesh& mesh, bool closed) {
    for (std::uint32_t i : mesh.indices)
        positions.push_back(mesh.positions[i]);
    flags.insert(flags.end(), mesh.triangleCount(), closed ? kTriangleClosed : 0);
    if (!alphaIndex.empty()) padAlpha();
}

// Once a scene has an alpha mesh, every triangle has a uv and a mask index.
void TestScene::padAlpha() {
    uvs.resize(positions.size(), glm::vec2(0.0f));
    alphaIndex.resize(flags.size(), kOpaque);
}

TriangleInput TestScene::input() const {
    TriangleInput in;
    in.positions = positions.data();
    in.flags = flags.data();
    in.count = flags.size();
    if (!alphaIndex.empty()) {
        maskViews_.clear();
        for (const MaskImage& m : masks)
            maskViews_.push_back({m.alpha.data(), m.width, m.height, m.cutoff});
        in.uvs = uvs.data();
        in.alphaMask = alphaIndex.data();
        in.alphaMasks = maskViews_;
    }
    return in;
}

std::vector<std::string> generatedSceneNames() {
    return {"blob", "open_plane", "boxes", "room", "grazing", "cube_edges", "foliage", "layers"};
}

TestScene generatedScene(const std::string& name) {
    if (name == "blob") return blobScene();
    if (name == "open_plane") return openPlaneScene();
    if (name == "boxes") return boxesScene();
    if (name == "room") return roomScene();
    if (name == "grazing") return grazingScene();
    if (name == "cube_edges") return cubeEdgeScene();
    if (name == "foliage") return foliageScene();
    if (name == "layers") return layersScene();
    throw std::invalid_argument("unknown test scene: " + name);
}

Light pointLight(const glm::vec3& position) {
    Light l;
    l.type = LightType::kPoint;
    l.position = position;
    return l;
}

Light spotLight(const glm::vec3& position, const glm::vec3& direction, float coneDegrees) {
    Light l;
    l.type = LightType::kSpot;
    l.position = position;
    l.direction = direction;
    l.coneAngleDegrees = coneDegrees;
    return l;
}

Light sunLight(const glm::vec3& direction) {
    Light l;
    l.type = LightType::kDirectional;
    l.direction = direction;
    return l;
}

Camera view(const glm::vec3& eye, const glm::vec3& target, float fovDegrees, const glm::vec3& up) {
    Camera c;
    c.eye = eye;
    c.target = target;
    c.up = up;
    c.fovYDegrees = fovDegrees;
    return c;
}

}  // namespace gnomon::testing
