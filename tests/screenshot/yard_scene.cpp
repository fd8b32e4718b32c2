#include "yard_scene.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace gnomon::screenshot {
namespace {

YardPart ground() {
    // 8 x 8 quads: grid lines at whole metres, away from every point the cases name.
    return {"ground",
            testing::grid({-4.0f, 0.0f, -4.0f}, {0.0f, 0.0f, 8.0f}, {8.0f, 0.0f, 0.0f}, 8, 8),
            false,
            {0.72f, 0.72f, 0.70f}};
}

void append(testing::IndexedMesh& to, const testing::IndexedMesh& from) {
    const auto base = static_cast<std::uint32_t>(to.positions.size());
    to.positions.insert(to.positions.end(), from.positions.begin(), from.positions.end());
    for (std::uint32_t i : from.indices)
        to.indices.push_back(base + i);
}

}  // namespace

engine::Scene Yard::scene() const {
    engine::Scene s;
    for (const YardPart& part : parts) {
        engine::Mesh mesh;
        mesh.name = part.name;
        mesh.positions = part.mesh.positions;
        mesh.indices = part.mesh.indices;
        mesh.colors.assign(mesh.positions.size(), part.albedo);
        mesh.closed = part.closed;
        engine::Node node;
        node.name = part.name;
        node.mesh = static_cast<int>(s.meshes.size());
        s.roots.push_back(static_cast<int>(s.nodes.size()));
        s.nodes.push_back(node);
        s.meshes.push_back(std::move(mesh));
    }
    return s;
}

reference::Triangles Yard::triangles() const {
    testing::TestScene soup;
    for (const YardPart& part : parts)
        soup.add(part.mesh, part.closed);
    return reference::toDouble(soup.input());
}

Yard boxYard() {
    Yard yard;
    yard.parts.push_back(ground());
    yard.parts.push_back({"box",
                          testing::transformed(testing::box(glm::vec3(0.5f)),
                                               glm::translate(glm::mat4(1.0f), {0.0f, 1.5f, 0.0f})),
                          true,
                          {0.80f, 0.42f, 0.22f}});
    return yard;
}

Yard tentYard() {
    Yard yard;
    yard.parts.push_back(ground());
    // Front faces (u x v) point down and under the roof on both slopes, away from the light
    // and the eye: an open mesh must still be seen and still cast shadows.
    testing::IndexedMesh roof =
        testing::grid({-1.0f, 2.0f, 0.0f}, {2.0f, 0.0f, 0.0f}, {0.0f, -0.8f, 1.0f}, 4, 2);
    append(roof,
           testing::grid({1.0f, 2.0f, 0.0f}, {-2.0f, 0.0f, 0.0f}, {0.0f, -0.8f, -1.0f}, 4, 2));
    yard.parts.push_back({"tent", roof, false, {0.30f, 0.55f, 0.75f}});
    return yard;
}

Camera yardCamera(std::uint32_t width, std::uint32_t height) {
    Camera c;
    c.eye = {0.0f, 6.0f, 7.0f};
    c.target = {0.0f, 0.5f, 0.0f};
    c.up = {0.0f, 1.0f, 0.0f};
    c.fovYDegrees = 50.0f;
    c.width = width;
    c.height = height;
    return c;
}

std::optional<Pixel> pixelOf(const Camera& camera, const glm::vec3& p) {
    const std::optional<reference::PixelCamera> pc = reference::makePixelCamera(camera);
    if (!pc) return std::nullopt;
    const glm::dvec3 d = glm::dvec3(p) - pc->eye;
    const double ahead = glm::dot(d, pc->forward);
    if (!(ahead > 0.0)) return std::nullopt;
    // direction(x, y) ~ forward + px right - py up with px = (x + 0.5 - w/2) s, likewise py.
    const double x = glm::dot(d, pc->right) / ahead / pc->pixelSize + 0.5 * pc->width - 0.5;
    const double y = -glm::dot(d, pc->up) / ahead / pc->pixelSize + 0.5 * pc->height - 0.5;
    const double rx = std::round(x), ry = std::round(y);
    if (rx < 0.0 || ry < 0.0 || rx >= pc->width || ry >= pc->height) return std::nullopt;
    return Pixel{static_cast<std::uint32_t>(rx), static_cast<std::uint32_t>(ry)};
}

}  // namespace gnomon::screenshot
