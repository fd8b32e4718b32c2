#pragma once
// What a frame produces. Buffers are owned by the caller; any may be null to skip it, and with
// it the work only it needs: without `color` nothing is shaded; without `color`, `masks` and the
// two debug views no light grid is built and no shadow query runs either: the frame is eye
// visibility alone (depth and triangle ids, the work of a depth-buffered pass).

#include <cstddef>
#include <cstdint>
#include <span>

namespace gnomon {

/// What decided one pixel's shadow query for one light (FrameOutput::shadowQueryKinds), for
/// debug views and tests: which of the paper's 5.2 shortcuts answered it, or the ray's answer.
enum class ShadowQueryKind : std::uint8_t {
    kBackground = 0,      ///< the eye ray hits nothing (mask 128)
    kFacesAway = 1,       ///< faces away from the light (soft: all of it): shadowed, no ray
    kOutside = 2,         ///< beyond the light's range or outside a spot cone: shadowed, no ray
    kEarlyLit = 3,        ///< nearer the light than every triangle of its cell: lit, no ray
    kTracedLit = 4,       ///< an any-hit ray through the cell found nothing: lit
    kTracedShadowed = 5,  ///< an any-hit ray found an occluder: shadowed
    kUnshadowed = 6,      ///< lit without a ray: the light is not shadowed this frame (budget, off)
    kCulled = 7,          ///< the light reaches no visible surface this frame: shadowed, no work
    kSoftTraced = 8,      ///< soft area light: sample rays traced; masks hold the visible fraction
};
inline constexpr int kShadowQueryKindCount = 9;

/// Caller-owned output buffers for one frame, row 0 at the top, width x height pixels.
struct FrameOutput {
    /// width * height * 4 bytes: sRGB-encoded RGBA8, opaque (alpha 255) everywhere; background
    /// pixels hold a constant dark blue-grey.
    std::uint8_t* color = nullptr;
    /// width * height floats: distance from the eye along the normalised pixel ray to the
    /// visible hit, +inf where the ray hits nothing.
    float* depth = nullptr;
    /// lightCount * width * height bytes, light i at offset i * width * height:
    /// 255 lit, 0 shadowed (or facing away, outside a spot cone or beyond the light's range),
    /// 128 background. Soft-shadowed area lights: the visible fraction of the light, 0..255
    /// rounded to nearest (after the optional denoise and temporal accumulation).
    std::uint8_t* masks = nullptr;
    /// width * height triangle ids of the visible hit, kNoTriangle on background.
    std::uint32_t* triangleIds = nullptr;
    /// lightCount * width * height bytes, light-major like masks: the ShadowQueryKind of each
    /// pixel and light. Debug output; null (the default) writes nothing and costs nothing.
    std::uint8_t* shadowQueryKinds = nullptr;
    /// lightCount * width * height values, light-major like masks: the triangles listed in the
    /// light-grid cell the pixel's shadow ray falls into (hard shadows; saturating at 65535),
    /// 0 where no cell was looked up (background, facing away, outside, unshadowed, culled,
    /// soft area lights). Debug output; null writes nothing.
    std::uint16_t* lightCellRefs = nullptr;
};

inline constexpr std::uint32_t kNoTriangle = 0xffffffffu;

/// What one light cost in a frame.
struct LightStats {
    enum class Cost : std::uint8_t {
        kTraced,      ///< shadows traced through its grid
        kUnshadowed,  ///< lit without shadows (over Options::maxShadowedLights, or shadows off)
        kCulled,      ///< its range or cone reaches no visible surface: nothing was done
    };
    Cost cost = Cost::kTraced;
    double buildMs = 0.0;     ///< building its grid (wall clock)
    std::uint32_t cells = 0;  ///< cells of its grid (all faces)
    /// Cells per edge of its grid (per face of a point light's cube): the option's value, or
    /// less when the grid was over Options::maxGridReferences. 0 for soft and untraced lights.
    std::uint32_t resolution = 0;
    std::uint64_t triangleRefs = 0;  ///< triangle references in its grid
    /// Triangles in its grid (0 for soft and untraced lights): those that can block a ray from
    /// it to a visible surface (closed meshes' faces towards it are left out, and for point and
    /// spot lights what lies outside the box around the light and the visible surfaces).
    std::uint64_t triangles = 0;
    /// Its grid lists each cell's triangles nearest the light first (when they are large
    /// against the cells), so that a shadow ray stops at the first beyond its end.
    bool distanceOrdered = false;
    std::size_t gridBytes = 0;  ///< memory its grid holds
};

/// Measurements of one frame. Times are wall-clock milliseconds.
struct FrameStats {
    double buildMs = 0.0;                ///< eye grid and every light grid
    double eyeMs = 0.0;                  ///< eye rays (share of the tile pass)
    double shadowMs = 0.0;               ///< shadow rays (share of the tile pass)
    double shadeMs = 0.0;                ///< shading and tone mapping (share of the tile pass)
    double totalMs = 0.0;                ///< the whole renderFrame call
    std::uint64_t eyeRays = 0;           ///< one per pixel
    std::uint64_t shadowQueries = 0;     ///< pixel-light pairs on surfaces
    std::uint64_t shadowRaysTraced = 0;  ///< queries that needed an any-hit ray
    std::uint64_t shadowEarlyLit = 0;    ///< queries lit by the cell minimum distance alone
    std::uint64_t shadowBackFacing = 0;  ///< queries shadowed because the surface faces away
    std::uint64_t eyeTriangleRefs = 0;   ///< triangle references in the eye grid
    /// The eye grid listed its tiles nearest first, and the tile pass culled triangles hidden
    /// in the tile (deep overdraw: the listed triangles' rectangles cover the image 12 times).
    bool eyeDepthOrdered = false;
    std::uint64_t lightTriangleRefs = 0;  ///< triangle references in all light grids
    std::uint64_t skippedTriangles = 0;   ///< degenerate or non-finite input triangles
    std::uint64_t alphaTests = 0;         ///< mask lookups by eye rays on alpha-tested triangles
    std::uint32_t lightsTraced = 0;       ///< lights whose shadows were traced
    std::uint32_t lightsUnshadowed = 0;   ///< lights shaded without shadows (budget, or off)
    std::uint32_t lightsCulled = 0;       ///< lights that reach no visible surface: no cost
    std::size_t gridBytes = 0;            ///< memory held by all grids after this frame
    const char* kernelPath = "";          ///< ISA of the kernels that ran ("avx512", ...)
    /// One entry per light, in light order. A view into storage the ShadowSystem owns, not a
    /// copy: valid until the next renderFrame() or renderShadowMasks() call on the same system,
    /// or until that system is destroyed or move-assigned to (moving a ShadowSystem hands the
    /// storage to the system moved to, and the view stays valid there). The next call rewrites
    /// the entries, and reallocates them when it has more lights than any call before, even if
    /// it then fails; and a failed call leaves `*stats` as it was. So a FrameStats kept past its
    /// frame (a history of frames, the stats of a frame before the system was rebuilt) easily
    /// holds a dangling view while its numbers still read fine. To keep per-light figures past
    /// the next call, copy the entries out: std::vector<LightStats>(lights.begin(), lights.end()).
    std::span<const LightStats> lights;
    /// Triangles listed in each eye-grid tile (row-major, eyeTilesX per row, eyeTileSize
    /// pixels per edge): the eye-tile occupancy. A view into ShadowSystem-owned storage, like
    /// `lights`: valid until the system's next successful renderFrame() (which rewrites it, and
    /// reallocates it when the image has more tiles than before) or its destruction or
    /// move-assignment; renderShadowMasks() leaves it empty and does not touch the storage.
    std::span<const std::uint32_t> eyeTileTriangles;
    std::uint32_t eyeTilesX = 0, eyeTileSize = 0;

    // Soft shadows (ShadowMode::kSoft, paper 5.3 and Table 5).
    std::uint64_t softRays = 0;            ///< soft-shadow rays traced (samples facing the surface)
    std::uint64_t softCellVisits = 0;      ///< perspective-grid cells those rays' segments cross
    std::uint64_t softTraversalSteps = 0;  ///< cells the rays stepped through (early exit)
    std::uint64_t softTriangleTests = 0;   ///< ray-triangle tests (after mailboxing)
    std::uint64_t softRegularCellVisits = 0;  ///< same rays, regular grid (softRegularGridStats)
    std::uint64_t softRegularFaceCellVisits = 0;  ///< same, regular grid of one face's cells
    std::uint64_t softGridCells = 0;         ///< cells of the faces that hold triangles, all lights
    std::uint64_t softRegularCells = 0;      ///< cells of the regular grids measured, all lights
    std::uint64_t softRegularFaceCells = 0;  ///< cells of the one-face regular grids
    std::uint32_t softLights = 0;            ///< area lights traced with soft shadows
    std::uint32_t softAccumulated = 0;       ///< frames in the temporal average (0: off or reset)
    double softFilterMs = 0.0;               ///< denoise and temporal passes (incl. re-shading)
};

}  // namespace gnomon
