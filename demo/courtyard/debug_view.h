#pragma once
// Debug views made from the module's outputs (gnomon::FrameOutput, gnomon::FrameStats): eye
// distance, one light's shadow mask, triangle ids in false colour, and the module's debug
// outputs: how each shadow query was decided (the minimum-distance early-out, back-face culled
// points), the triangles in the light cell each shadow ray falls into, and the triangles per
// eye tile. Each turns a buffer into the RGBA8 image the presenter shows.

#include <cstddef>
#include <cstdint>

namespace gnomon::walkthrough {

enum class DebugView {
    kColor,
    kDepth,
    kMask,
    kTriangleId,
    kQueryKinds,     ///< one light: every ShadowQueryKind in its colour (queryKindColor)
    kEarlyOut,       ///< one light: where the cell minimum distance answered (early lit)
    kBackFacing,     ///< one light: shadow points decided by facing away (no ray)
    kCellOccupancy,  ///< one light: triangles in the light cell of each shadow ray (heat)
    kEyeTiles,       ///< triangles listed in each eye tile (heat)
};
inline constexpr int kDebugViewCount = 9;
const char* debugViewName(DebugView view);
/// True for the views of one light's shadow queries (the panel's light selector applies).
bool perLightView(DebugView view);

/// What a view needs the module to write, besides colour (always written).
struct ViewOutputs {
    bool depth = false, masks = false, triangleIds = false;
    bool queryKinds = false, cellRefs = false;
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

/// The colour of a gnomon::ShadowQueryKind (its byte value) in kQueryKinds, also the legend's;
/// kBackground -> background. Unknown values -> white.
void queryKindColor(std::uint8_t kind, std::uint8_t rgb[3]);
void queryKindsToRgba(const std::uint8_t* kinds, std::size_t count, std::uint8_t* rgba);
/// Highlights: kinds equal to `kind` in queryKindColor(kind), other surface points a dim grey,
/// background as above. kEarlyOut highlights kEarlyLit, kBackFacing kFacesAway.
void highlightKindToRgba(const std::uint8_t* kinds, std::uint8_t kind, std::size_t count,
                         std::uint8_t* rgba);

/// The heat colour of t in [0, 1]: black -> red -> yellow -> white.
void heatColor(float t, std::uint8_t rgb[3]);
/// Light-cell occupancy: log2(1 + refs) / log2(1 + the frame's largest) as heat where a cell
/// was looked up (a query kind with a cell), dim grey on other surface points, background as
/// above. Returns the frame's largest count (for the legend).
std::uint32_t cellRefsToRgba(const std::uint16_t* refs, const std::uint8_t* kinds,
                             std::size_t count, std::uint8_t* rgba);
/// Eye-tile occupancy: each pixel the heat of its tile's count (log scale as above, over the
/// frame's largest, returned); `tiles` row-major, tilesX per row, tileSize pixels per edge.
std::uint32_t eyeTilesToRgba(const std::uint32_t* tiles, std::size_t tileCount,
                             std::uint32_t tilesX, std::uint32_t tileSize, std::uint32_t width,
                             std::uint32_t height, std::uint8_t* rgba);

}  // namespace gnomon::walkthrough
