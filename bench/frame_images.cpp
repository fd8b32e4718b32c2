#include "frame_images.h"

namespace gnomon::bench {

void FrameImages::resize(std::uint32_t w, std::uint32_t h, std::uint32_t lights) {
    width = w;
    height = h;
    const std::size_t pixels = std::size_t(w) * h;
    color.assign(4 * pixels, 0);
    depth.assign(pixels, 0.0f);
    mask.assign(std::size_t(lights) * pixels, 0);
    triangleIds.assign(pixels, gnomon::kNoTriangle);
}

gnomon::FrameOutput FrameImages::output() {
    gnomon::FrameOutput out;
    out.color = color.data();
    out.depth = depth.data();
    out.masks = mask.data();
    out.triangleIds = triangleIds.data();
    return out;
}

gnomon::FrameOutput FrameImages::visibilityOutput() {
    gnomon::FrameOutput out;
    out.depth = depth.data();
    out.triangleIds = triangleIds.data();
    return out;
}

}  // namespace gnomon::bench
