#pragma once
// Bounds-checked reading of glTF accessors. viewAccessor() proves once that every element of an
// accessor lies inside its buffer; the readers then only copy bytes (memcpy: glTF data need not
// be aligned for this host).

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include <tiny_gltf.h>
#include <glm/vec3.hpp>

#include "scene/loader_common.h"

namespace gnomon::engine::detail {

/// A validated accessor. `data` is null when the accessor has no bufferView (every element is
/// zero, glTF 2.0 section 3.6.2.1).
struct AccessorView {
    const std::uint8_t* data = nullptr;
    std::size_t stride = 0;  ///< bytes from one element to the next
    std::size_t count = 0;
    int componentType = 0;  ///< TINYGLTF_COMPONENT_TYPE_*
    int components = 0;     ///< 1 (SCALAR) .. 16 (MAT4)
    bool normalized = false;
};

inline const char* componentTypeName(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
            return "BYTE";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return "UNSIGNED_BYTE";
        case TINYGLTF_COMPONENT_TYPE_SHORT:
            return "SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return "UNSIGNED_SHORT";
        case TINYGLTF_COMPONENT_TYPE_INT:
            return "INT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            return "UNSIGNED_INT";
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return "FLOAT";
        case TINYGLTF_COMPONENT_TYPE_DOUBLE:
            return "DOUBLE";
        default:
            return "unknown component type";
    }
}

inline const char* accessorTypeName(int components) {
    switch (components) {
        case 1:
            return "SCALAR";
        case 2:
            return "VEC2";
        case 3:
            return "VEC3";
        case 4:
            return "VEC4";
        case 9:
            return "MAT3";
        case 16:
            return "MAT4";
        default:
            return "unknown type";
    }
}

/// True when [offset, offset + length) lies inside [0, size), without overflow.
inline bool rangeFits(std::size_t offset, std::size_t length, std::size_t size) {
    return offset <= size && length <= size - offset;
}

/// Validates accessor `index` of `model` (index range, types, bufferView and buffer bounds,
/// stride) and returns its view. Throws LoadFailure("accessor N: <reason>").
inline AccessorView viewAccessor(const tinygltf::Model& model, int index) {
    const std::string where = "accessor " + std::to_string(index) + ": ";
    if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
        throw LoadFailure{where + "does not exist (file has " +
                          std::to_string(model.accessors.size()) + " accessors)"};
    }
    const tinygltf::Accessor& accessor = model.accessors[index];
    if (accessor.sparse.isSparse) throw LoadFailure{where + "sparse accessors are not supported"};

    AccessorView view;
    view.count = accessor.count;
    view.componentType = accessor.componentType;
    view.normalized = accessor.normalized;
    const int componentSize =
        tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor.componentType));
    view.components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type));
    if (componentSize <= 0) {
        throw LoadFailure{where + "invalid componentType " +
                          std::to_string(accessor.componentType)};
    }
    if (view.components <= 0) {
        throw LoadFailure{where + "invalid type " + std::to_string(accessor.type)};
    }
    const std::size_t elementSize =
        static_cast<std::size_t>(componentSize) * static_cast<std::size_t>(view.components);
    view.stride = elementSize;
    if (accessor.bufferView < 0) return view;  // all zeros

    if (static_cast<std::size_t>(accessor.bufferView) >= model.bufferViews.size()) {
        throw LoadFailure{where + "bufferView " + std::to_string(accessor.bufferView) +
                          " does not exist (file has " + std::to_string(model.bufferViews.size()) +
                          " bufferViews)"};
    }
    const tinygltf::BufferView& bufferView = model.bufferViews[accessor.bufferView];
    const std::string viewName = "bufferView " + std::to_string(accessor.bufferView);
    if (bufferView.buffer < 0 ||
        static_cast<std::size_t>(bufferView.buffer) >= model.buffers.size()) {
        throw LoadFailure{where + viewName + " refers to buffer " +
                          std::to_string(bufferView.buffer) + ", which does not exist"};
    }
    const tinygltf::Buffer& buffer = model.buffers[bufferView.buffer];
    if (!rangeFits(bufferView.byteOffset, bufferView.byteLength, buffer.data.size())) {
        throw LoadFailure{where + viewName + " (byteOffset " +
                          std::to_string(bufferView.byteOffset) + ", byteLength " +
                          std::to_string(bufferView.byteLength) +
                          ") extends past the end of buffer " + std::to_string(bufferView.buffer) +
                          " (" + std::to_string(buffer.data.size()) + " bytes)"};
    }
    if (bufferView.byteStride != 0) {
        if (bufferView.byteStride < elementSize) {
            throw LoadFailure{where + viewName + " byteStride " +
                              std::to_string(bufferView.byteStride) + " is smaller than one " +
                              accessorTypeName(view.components) + " " +
                              componentTypeName(view.componentType) + " element (" +
                              std::to_string(elementSize) + " bytes)"};
        }
        view.stride = bufferView.byteStride;
    }
    if (view.count > 0) {
        // Last byte read: byteOffset + (count - 1) * stride + elementSize, checked for overflow.
        const std::size_t limit = bufferView.byteLength;
        const bool fits =
            rangeFits(accessor.byteOffset, elementSize, limit) &&
            (view.count - 1) <= (limit - accessor.byteOffset - elementSize) / view.stride;
        if (!fits) {
            throw LoadFailure{where + std::to_string(view.count) + " elements (byteOffset " +
                              std::to_string(accessor.byteOffset) + ", stride " +
                              std::to_string(view.stride) + ") extend past the end of " + viewName +
                              " (" + std::to_string(limit) + " bytes)"};
        }
    }
    view.data = buffer.data.data() + bufferView.byteOffset + accessor.byteOffset;
    return view;
}

/// Throws unless the accessor has the given type; `what` names the attribute.
inline void requireComponents(const AccessorView& view, int accessorIndex, const char* what,
                              int components) {
    if (view.components != components) {
        throw LoadFailure{std::string(what) + " accessor " + std::to_string(accessorIndex) +
                          " has type " + accessorTypeName(view.components) + ", expected " +
                          accessorTypeName(components)};
    }
}

inline glm::vec3 readFloat3(const AccessorView& view, std::size_t i) {
    glm::vec3 v(0.0f);
    if (view.data != nullptr) std::memcpy(&v[0], view.data + i * view.stride, sizeof(float) * 3);
    return v;
}

/// Component c of element i as a float; normalised integers map to [0, 1].
inline float readUnitComponent(const AccessorView& view, std::size_t i, int c) {
    if (view.data == nullptr) return 0.0f;
    const std::uint8_t* p = view.data + i * view.stride;
    switch (view.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float f;
            std::memcpy(&f, p + 4 * c, sizeof f);
            return f;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return p[c] / 255.0f;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t u;
            std::memcpy(&u, p + 2 * c, sizeof u);
            return u / 65535.0f;
        }
        default:
            return 0.0f;
    }
}

inline std::uint32_t readIndex(const AccessorView& view, std::size_t i) {
    if (view.data == nullptr) return 0;
    const std::uint8_t* p = view.data + i * view.stride;
    switch (view.componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return p[0];
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t u;
            std::memcpy(&u, p, sizeof u);
            return u;
        }
        default: {
            std::uint32_t u;
            std::memcpy(&u, p, sizeof u);
            return u;
        }
    }
}

}  // namespace gnomon::engine::detail
