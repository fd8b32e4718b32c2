#pragma once
// Debug views made from the module's ordinary outputs (gnomon::FrameOutput): eye distance,
// one light's shadow mask, and triangle ids in false colour. Each turns a buffer into the RGBA8
// image the presenter shows.

#include <cstddef>
#include <cstdint>

namespace gnomon::walkthrough {

enum class DebugView { kColor, kDepth, kMask, kTriangleId };
inline constexpr int kDebugViewCount = 4;
const char* debugViewName(DebugView view);

/// What a view needs the module to write, besides colour (always written).
struct ViewOutputs {
    bool depth = false, masks = false, triangleIds = false;
};
ViewOutputs outputsFor(DebugView view);

/// Background (ray hits nothing) in every debug view: a dark blue, told apart from black
/// (shadowed, or the far end of depth).
inline constexpr std::uint8_t kBackground[3] = {24, 32, 64};

/// Depth: grey, brightest at the nearest hit, falling with log(1 + distance) to 40 at the
/// farthest hit of this frame (scaled per frame, so any scene fills the range); background as
/// above. `rgba` receives 4 * count bytes.
void depthToRgba(const float* depth, std::size_t count, std::uint8_t* rgba);

/// A mask of gnomon::FrameOutput::masks: 255 lit -> white, 0 shadowed -> black, 128 -> background.
void maskToRgba(const std::uint8_t* mask, std::size_t count, std::uint8_t* rgba);

/// The false colour of a triangle id: a hash of the id into 64..255 per channel, so
/// neighbouring ids differ; kNoTriangle -> background.
void triangleIdColor(std::uint32_t id, std::uint8_t rgb[3]);
void triangleIdsToRgba(const std::uint32_t* ids, std::size_t count, std::uint8_t* rgba);

}  // namespace gnomon::walkthrough
