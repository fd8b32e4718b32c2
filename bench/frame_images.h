#pragma once
// The outputs every ray-tracing side writes each frame, so both do the same work: colour,
// depth, each light's shadow mask and the visible triangle's id (eye-only frames: depth and ids).

#include <cstdint>
#include <vector>

#include "gnomon/frame_output.h"

namespace gnomon::bench {

struct FrameImages {
    std::uint32_t width = 0, height = 0;
    std::vector<std::uint8_t> color;         ///< RGBA8, row 0 at the top
    std::vector<float> depth;                ///< distance along the pixel ray, +inf background
    std::vector<std::uint8_t> mask;          ///< light-major: 255 lit, 0 shadowed, 128 background
    std::vector<std::uint32_t> triangleIds;  ///< gnomon::kNoTriangle on background

    void resize(std::uint32_t w, std::uint32_t h, std::uint32_t lights = 1);
    /// Every buffer: the frames with shadows.
    gnomon::FrameOutput output();
    /// Depth and triangle ids only: an eye-only frame is eye visibility, the answer of
    /// llvmpipe's depth-buffered pass (which writes depth alone), so no side shades it.
    gnomon::FrameOutput visibilityOutput();
};

}  // namespace gnomon::bench
