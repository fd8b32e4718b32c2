#include "decimate.h"

#include <vector>

#include <meshoptimizer.h>

#include "gnomon/mesh_closure.h"

namespace gnomon::bench {

DecimateResult decimateMesh(engine::Mesh& mesh, std::size_t targetTriangles) {
    DecimateResult result;
    const std::size_t indexCount = mesh.indices.size();
    if (indexCount == 0 || mesh.triangleCount() <= targetTriangles) {
        result.triangles = mesh.triangleCount();
        return result;
    }
    std::vector<unsigned int> remap(mesh.positions.size());
    const std::size_t unique = meshopt_generateVertexRemap(
        remap.data(), mesh.indices.data(), indexCount, mesh.positions.data(), mesh.positions.size(),
        sizeof(glm::vec3));
    std::vector<glm::vec3> positions(unique);
    meshopt_remapVertexBuffer(positions.data(), mesh.positions.data(), mesh.positions.size(),
                              sizeof(glm::vec3), remap.data());
    std::vector<unsigned int> indices(indexCount);
    meshopt_remapIndexBuffer(indices.data(), mesh.indices.data(), indexCount, remap.data());

    const std::size_t targetIndices = 3 * targetTriangles;
    std::vector<unsigned int> simplified(indexCount);
    // target_error 1 is the whole mesh extent: no error limit, the count alone decides.
    std::size_t count =
        meshopt_simplify(simplified.data(), indices.data(), indexCount, &positions[0].x, unique,
                         sizeof(glm::vec3), targetIndices, 1.0f, 0, nullptr);
    if (count > targetIndices + targetIndices / 10) {
        count =
            meshopt_simplifySloppy(simplified.data(), indices.data(), indexCount, &positions[0].x,
                                   unique, sizeof(glm::vec3), targetIndices, 1.0f, nullptr);
        result.sloppy = true;
    }
    simplified.resize(count);

    mesh.positions = std::move(positions);
    mesh.indices.assign(simplified.begin(), simplified.end());
    mesh.normals.clear();
    mesh.colors.clear();
    mesh.closed =
        mesh.closed && gnomon::isEdgeManifold(mesh.positions.data(), mesh.positions.size(),
                                              mesh.indices.data(), mesh.triangleCount());
    result.triangles = mesh.triangleCount();
    return result;
}

}  // namespace gnomon::bench
