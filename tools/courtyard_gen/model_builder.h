#pragma once
// Appending typed data to the one buffer of a tinygltf::Model: every bufferView starts 4-byte
// aligned (glTF 2.0 section 3.6.2.4: accessor offsets must be multiples of the component size).

#include <cstddef>
#include <cstdint>
#include <vector>

#include <tiny_gltf.h>
#include <glm/ext/vector_uint4_sized.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace gnomon::courtyard {

class ModelBuilder {
public:
    ModelBuilder() { model_.buffers.emplace_back(); }

    /// Appends raw data as a buffer view (target 0: none); returns the view index.
    int view(const void* data, std::size_t bytes, int target);

    int vec3Accessor(const std::vector<glm::vec3>& values, bool withBounds);
    int vec2Accessor(const std::vector<glm::vec2>& values);
    int vec4Accessor(const std::vector<glm::vec4>& values, int target);
    int u8vec4Accessor(const std::vector<glm::u8vec4>& values);
    int mat4Accessor(const std::vector<glm::mat4>& values);
    /// Float scalars with min/max (animation sampler inputs must have both).
    int timeAccessor(const std::vector<float>& values);
    int indexAccessor(const std::vector<std::uint32_t>& indices);

    tinygltf::Model& model() { return model_; }

private:
    int accessor(int view, int componentType, int type, std::size_t count);
    tinygltf::Model model_;
};

}  // namespace gnomon::courtyard
