#include "model_builder.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace gnomon::courtyard {

int ModelBuilder::view(const void* data, std::size_t bytes, int target) {
    auto& buffer = model_.buffers[0].data;
    buffer.resize((buffer.size() + 3) / 4 * 4, 0);
    const std::size_t offset = buffer.size();
    buffer.resize(offset + bytes);
    std::memcpy(buffer.data() + offset, data, bytes);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = offset;
    v.byteLength = bytes;
    v.target = target;
    model_.bufferViews.push_back(v);
    return static_cast<int>(model_.bufferViews.size()) - 1;
}

int ModelBuilder::accessor(int view, int componentType, int type, std::size_t count) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = componentType;
    a.type = type;
    a.count = count;
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size()) - 1;
}

int ModelBuilder::vec3Accessor(const std::vector<glm::vec3>& values, bool withBounds) {
    const int a = accessor(
        view(values.data(), values.size() * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER),
        TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, values.size());
    if (withBounds) {
        glm::vec3 lo(std::numeric_limits<float>::infinity());
        glm::vec3 hi(-std::numeric_limits<float>::infinity());
        for (const auto& p : values) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        model_.accessors[a].minValues = {lo.x, lo.y, lo.z};
        model_.accessors[a].maxValues = {hi.x, hi.y, hi.z};
    }
    return a;
}

int ModelBuilder::vec2Accessor(const std::vector<glm::vec2>& values) {
    return accessor(
        view(values.data(), values.size() * sizeof(glm::vec2), TINYGLTF_TARGET_ARRAY_BUFFER),
        TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, values.size());
}

int ModelBuilder::vec4Accessor(const std::vector<glm::vec4>& values, int target) {
    return accessor(view(values.data(), values.size() * sizeof(glm::vec4), target),
                    TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, values.size());
}

int ModelBuilder::u8vec4Accessor(const std::vector<glm::u8vec4>& values) {
    return accessor(
        view(values.data(), values.size() * sizeof(glm::u8vec4), TINYGLTF_TARGET_ARRAY_BUFFER),
        TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4, values.size());
}

int ModelBuilder::mat4Accessor(const std::vector<glm::mat4>& values) {
    // glm stores column-major, as glTF does.
    return accessor(view(values.data(), values.size() * sizeof(glm::mat4), 0),
                    TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, values.size());
}

int ModelBuilder::timeAccessor(const std::vector<float>& values) {
    const int a = accessor(view(values.data(), values.size() * sizeof(float), 0),
                           TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, values.size());
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    model_.accessors[a].minValues = {*lo};
    model_.accessors[a].maxValues = {*hi};
    return a;
}

int ModelBuilder::indexAccessor(const std::vector<std::uint32_t>& indices) {
    return accessor(view(indices.data(), indices.size() * sizeof(std::uint32_t),
                         TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices.size());
}

}  // namespace gnomon::courtyard
