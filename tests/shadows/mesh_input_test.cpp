// MeshInput (issue 8): engine meshes given as strided, indexed views with a transform render
// exactly like the same triangles flattened by hand (flattened here independently, with glm),
// keep front faces front-facing under a mirroring transform, and bad indices get an error
// naming the mesh.

#include <cstring>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "frame_compare.h"
#include "test_scenes.h"

namespace gnomon::testing {
namespace {

// An interleaved vertex as an engine might store it: 40 bytes, positions not first.
struct Vertex {
    float u, v;
    glm::vec3 position;
    glm::vec3 normal;
    std::uint32_t pad[3];
};

struct EngineMesh {
    std::vector<Vertex> vertices;
    std::vector<std::uint16_t> indices16;
    std::vector<std::uint32_t> indices32;
    IndexType type = IndexType::kNone;
    glm::mat4 transform{1.0f};
    bool closed = false;

    MeshInput view() const {
        MeshInput m;
        m.positions = {&vertices[0].position, sizeof(Vertex)};
        m.normals = {&vertices[0].normal, sizeof(Vertex)};
        m.vertexCount = vertices.size();
        m.indexType = type;
        if (type == IndexType::kUint16) {
            m.indices = indices16.data();
            m.indexCount = indices16.size();
        } else if (type == IndexType::kUint32) {
            m.indices = indices32.data();
            m.indexCount = indices32.size();
        }
        m.transform = transform;
        m.closed = closed;
        return m;
    }
};

EngineMesh fromIndexed(const IndexedMesh& src, IndexType type, const glm::mat4& transform,
                       bool closed) {
    EngineMesh m;
    m.type = type;
    m.transform = transform;
    m.closed = closed;
    if (type == IndexType::kNone) {
        for (std::uint32_t i : src.indices)
            m.vertices.push_back({0, 0, src.positions[i], glm::normalize(src.positions[i]), {}});
        return m;
    }
    for (const glm::vec3& p : src.positions)
        m.vertices.push_back({0, 0, p, glm::normalize(p), {}});
    for (std::uint32_t i : src.indices) {
        m.indices16.push_back(std::uint16_t(i));
        m.indices32.push_back(i);
    }
    return m;
}

// The same meshes flattened by hand: world positions, and two corners swapped for a mirror.
TestScene flatten(const std::vector<EngineMesh>& meshes) {
    TestScene s;
    for (const EngineMesh& m : meshes) {
        const bool mirror = glm::determinant(glm::mat3(m.transform)) < 0.0f;
        const std::size_t n = m.type == IndexType::kNone ? m.vertices.size() : m.indices32.size();
        for (std::size_t k = 0; k < n; k += 3) {
            std::size_t c[3] = {k, k + 1, k + 2};
            if (mirror) std::swap(c[1], c[2]);
            for (std::size_t j : c) {
                const std::size_t i = m.type == IndexType::kNone ? j : m.indices32[j];
                s.positions.push_back(
                    glm::vec3(m.transform * glm::vec4(m.vertices[i].position, 1)));
            }
            s.flags.push_back(m.closed ? kTriangleClosed : 0);
        }
    }
    return s;
}

std::vector<EngineMesh> courtyardOfMeshes() {
    std::vector<EngineMesh> meshes;
    meshes.push_back(fromIndexed(grid({-4, 0, -4}, {0, 0, 8}, {8, 0, 0}, 6, 6), IndexType::kNone,
                                 glm::mat4(1.0f), false));
    meshes.push_back(fromIndexed(icosphere(2), IndexType::kUint16,
                                 glm::translate(glm::mat4(1.0f), {0.5f, 0.8f, 0.2f}) *
                                     glm::scale(glm::mat4(1.0f), glm::vec3(0.6f)),
                                 true));
    // Mirrored: scale -1 in x; still closed, still outward-facing after the corner swap.
    meshes.push_back(fromIndexed(box({0.4f, 0.5f, 0.3f}), IndexType::kUint32,
                                 glm::translate(glm::mat4(1.0f), {-1.2f, 0.5f, -0.4f}) *
                                     glm::rotate(glm::mat4(1.0f), 0.4f, {0, 1, 0}) *
                                     glm::scale(glm::mat4(1.0f), {-1.0f, 1.0f, 1.0f}),
                                 true));
    return meshes;
}

TEST(MeshInput, RendersLikeTheSameTrianglesFlattenedByHand) {
    const std::vector<EngineMesh> meshes = courtyardOfMeshes();
    std::vector<MeshInput> views;
    for (const EngineMesh& m : meshes)
        views.push_back(m.view());
    const TestScene flat = flatten(meshes);
    const std::vector<Light> lights = {pointLight({2.0f, 3.5f, 1.0f}),
                                       sunLight({-0.5f, -1.0f, 0.2f})};
    Camera cam = view({3.5f, 2.5f, 4.0f}, {0.0f, 0.3f, 0.0f}, 50.0f);
    cam.width = 150;
    cam.height = 100;
    SerialScheduler serial;
    const ModuleFrame a = renderWithModule(flat.input(), cam, lights, Options{}, serial);

    ShadowSystem system;
    FrameInput in;
    in.meshes = views;
    in.camera = cam;
    in.lights = lights;
    const std::size_t n = std::size_t(cam.width) * cam.height;
    std::vector<std::uint32_t> ids(n);
    std::vector<float> depth(n);
    std::vector<std::uint8_t> masks(lights.size() * n);
    FrameOutput out;
    out.triangleIds = ids.data();
    out.depth = depth.data();
    out.masks = masks.data();
    ASSERT_TRUE(system.renderFrame(in, serial, out).ok());
    EXPECT_EQ(ids, a.ids);
    EXPECT_EQ(std::memcmp(depth.data(), a.depth.data(), n * sizeof(float)), 0);
    EXPECT_EQ(masks, a.masks);

    // The mirrored closed box: every pixel that sees it sees a front face (CCW towards the eye).
    const std::size_t boxFirst = flat.triangleCount() - 12;
    std::size_t boxPixels = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (ids[i] == kNoTriangle || ids[i] < boxFirst) continue;
        ++boxPixels;
        const glm::vec3* p = flat.positions.data() + 3 * ids[i];
        EXPECT_GT(glm::dot(glm::cross(p[1] - p[0], p[2] - p[0]), cam.eye - p[0]), 0.0f);
    }
    EXPECT_GT(boxPixels, 100u);
}

TEST(MeshInput, AnIndexOutOfRangeIsNamed) {
    std::vector<EngineMesh> meshes = courtyardOfMeshes();
    meshes[2].indices32[7] = 99;
    std::vector<MeshInput> views;
    for (const EngineMesh& m : meshes)
        views.push_back(m.view());
    ShadowSystem system;
    FrameInput in;
    in.meshes = views;
    in.camera = view({3.5f, 2.5f, 4.0f}, {0.0f, 0.3f, 0.0f}, 50.0f);
    in.camera.width = 16;
    in.camera.height = 16;
    SerialScheduler serial;
    const RenderResult r = system.renderFrame(in, serial, FrameOutput{});
    EXPECT_EQ(r.status, Status::kInvalidArgument);
    EXPECT_EQ(r.message, "meshes[2].indices: triangle 2 uses vertex 99 of 8");
}

}  // namespace
}  // namespace gnomon::testing
