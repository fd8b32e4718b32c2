#include "frame/mesh_gather.h"

#include <algorithm>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace gnomon::detail {
namespace {

constexpr std::size_t kGrain = 2048;

std::size_t indexAt(const MeshInput& m, std::size_t k) {
    switch (m.indexType) {
        case IndexType::kNone:
            return k;
        case IndexType::kUint16: {
            std::uint16_t v;
            std::memcpy(&v, static_cast<const std::uint16_t*>(m.indices) + k, sizeof v);
            return v;
        }
        case IndexType::kUint32: {
            std::uint32_t v;
            std::memcpy(&v, static_cast<const std::uint32_t*>(m.indices) + k, sizeof v);
            return v;
        }
    }
    return SIZE_MAX;
}

std::string meshError(std::size_t i, const std::string& what) {
    return "meshes[" + std::to_string(i) + "]" + what;
}

}  // namespace

std::string MeshGather::gather(const TriangleInput& soup, std::span<const MeshInput> meshes,
                               TaskScheduler& scheduler) {
    if (meshes.empty()) {
        view_ = soup;
        return {};
    }
    bool normals = soup.normals != nullptr, colors = soup.colors != nullptr;
    bool alpha = soup.alphaMask != nullptr;
    std::size_t total = soup.count;
    first_.resize(meshes.size());
    normalMatrix_.resize(meshes.size());
    mirrored_.resize(meshes.size());
    for (std::size_t i = 0; i < meshes.size(); ++i) {
        const MeshInput& m = meshes[i];
        if (m.indexType != IndexType::kNone && m.indexType != IndexType::kUint16 &&
            m.indexType != IndexType::kUint32)
            return meshError(i, ".indexType is not a known IndexType");
        const std::size_t n = m.triangleCount();
        if (n > 0 && !m.positions) return meshError(i, ".positions is null");
        if (m.indexType != IndexType::kNone && n > 0 && !m.indices)
            return meshError(i,
                             ".indices is null but indexCount is " + std::to_string(m.indexCount));
        if (m.alphaMask != kOpaque && n > 0 && !m.uvs)
            return meshError(i, ".alphaMask is set but uvs is null");
        normals = normals || bool(m.normals);
        colors = colors || bool(m.colors);
        alpha = alpha || m.alphaMask != kOpaque;
        first_[i] = total;
        total += n;
        const glm::mat3 linear(m.transform);
        normalMatrix_[i] = glm::transpose(glm::inverse(linear));
        mirrored_[i] = glm::determinant(linear) < 0.0f;
    }
    if (total >= (std::size_t(1) << 31))
        return "triangles.count plus the meshes' triangles (" + std::to_string(total) +
               ") exceeds 2^31 - 1";

    positions_.resize(3 * total);
    flags_.resize(total);
    if (normals) normals_.resize(3 * total);
    if (colors) colors_.resize(3 * total);
    if (alpha) {
        uvs_.resize(3 * total);
        alpha_.resize(total);
    }
    bad_.assign(std::max<std::uint32_t>(1, scheduler.workerCount()), Bad{});

    // The caller's triangles first, as they are (attributes they lack get their defaults).
    scheduler.parallelFor(soup.count, kGrain, [&](std::size_t b, std::size_t e, std::uint32_t) {
        for (std::size_t t = b; t < e; ++t) {
            const glm::vec3* p = soup.positions + 3 * t;
            const glm::vec3 gn = glm::cross(p[1] - p[0], p[2] - p[0]);
            for (int k = 0; k < 3; ++k) {
                positions_[3 * t + k] = p[k];
                if (normals) normals_[3 * t + k] = soup.normals ? soup.normals[3 * t + k] : gn;
                if (colors)
                    colors_[3 * t + k] = soup.colors ? soup.colors[3 * t + k] : glm::vec3(1.0f);
                if (alpha) uvs_[3 * t + k] = soup.uvs ? soup.uvs[3 * t + k] : glm::vec2(0.0f);
            }
            flags_[t] = soup.flags ? soup.flags[t] : 0;
            if (alpha) alpha_[t] = soup.alphaMask ? soup.alphaMask[t] : kOpaque;
        }
    });

    // Then every mesh, one parallel pass over all of their triangles.
    const std::size_t meshTriangles = total - soup.count;
    scheduler.parallelFor(
        meshTriangles, kGrain, [&](std::size_t b, std::size_t e, std::uint32_t w) {
            std::size_t mi =
                std::size_t(std::upper_bound(first_.begin(), first_.end(), soup.count + b) -
                            first_.begin() - 1);
            for (std::size_t j = b; j < e; ++j) {
                const std::size_t t = soup.count + j;
                while (mi + 1 < meshes.size() && first_[mi + 1] <= t)
                    ++mi;
                const MeshInput& m = meshes[mi];
                const std::size_t local = t - first_[mi];
                std::size_t idx[3];
                for (int k = 0; k < 3; ++k)
                    idx[k] = indexAt(m, 3 * local + std::size_t(k));
                if (mirrored_[mi]) std::swap(idx[1], idx[2]);
                bool ok = true;
                for (int k = 0; k < 3; ++k)
                    if (idx[k] >= m.vertexCount) {
                        ok = false;
                        if (bad_[w].mesh == SIZE_MAX) bad_[w] = {mi, local, idx[k]};
                    }
                glm::vec3 p[3];
                for (int k = 0; k < 3; ++k)
                    p[k] = ok ? glm::vec3(m.transform * glm::vec4(m.positions[idx[k]], 1.0f))
                              : glm::vec3(0.0f);
                const glm::vec3 gn = glm::cross(p[1] - p[0], p[2] - p[0]);
                for (int k = 0; k < 3; ++k) {
                    positions_[3 * t + k] = p[k];
                    if (normals)
                        normals_[3 * t + k] =
                            (ok && m.normals) ? normalMatrix_[mi] * m.normals[idx[k]] : gn;
                    if (colors)
                        colors_[3 * t + k] = (ok && m.colors) ? m.colors[idx[k]] : glm::vec3(1.0f);
                    if (alpha) uvs_[3 * t + k] = (ok && m.uvs) ? m.uvs[idx[k]] : glm::vec2(0.0f);
                }
                flags_[t] = (m.closed && m.alphaMask == kOpaque) ? kTriangleClosed : 0;
                if (alpha) alpha_[t] = m.alphaMask;
            }
        });
    for (const Bad& b : bad_)
        if (b.mesh != SIZE_MAX)
            return meshError(b.mesh, ".indices: triangle " + std::to_string(b.triangle) +
                                         " uses vertex " + std::to_string(b.index) + " of " +
                                         std::to_string(meshes[b.mesh].vertexCount));

    view_ = TriangleInput{};
    view_.positions = positions_.data();
    view_.normals = normals ? normals_.data() : nullptr;
    view_.colors = colors ? colors_.data() : nullptr;
    view_.flags = flags_.data();
    view_.count = total;
    view_.uvs = alpha ? uvs_.data() : nullptr;
    view_.alphaMask = alpha ? alpha_.data() : nullptr;
    view_.alphaMasks = soup.alphaMasks;
    return {};
}

std::size_t MeshGather::memoryBytes() const {
    return (positions_.capacity() + normals_.capacity() + colors_.capacity()) * sizeof(glm::vec3) +
           uvs_.capacity() * sizeof(glm::vec2) + flags_.capacity() + alpha_.capacity() * 2 +
           first_.capacity() * sizeof(std::size_t) + normalMatrix_.capacity() * sizeof(glm::mat3) +
           mirrored_.capacity() + bad_.capacity() * sizeof(Bad);
}

}  // namespace gnomon::detail
