#pragma once
// The per-tile pass (paper 5.1-5.2): eye rays in object order into the tile's hit buffers,
// then one shadow query per hit and light, then shading and tone mapping into the output.
// The three steps are separate functions so their times can be reported separately.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "frame/light_plan.h"
#include "gnomon/frame_output.h"
#include "gnomon/light.h"
#include "gnomon/options.h"
#include "gnomon/triangle_input.h"
#include "grid/directional_grid.h"
#include "grid/eye_grid.h"
#include "grid/eye_view.h"
#include "grid/light_grid.h"
#include "shade/tone_map.h"
#include "trace/soft_traversal.h"

namespace gnomon::detail {

/// A worker's buffers for one tile (tileSize^2 pixels, tile-local rows), plus its share of the
/// frame's counters. Sized once per tile size and light count, reused every frame.
struct TileScratch {
    std::vector<float> t;            ///< hit parameter along the unnormalised pixel ray; inf: none
    std::vector<std::uint32_t> tri;  ///< hit triangle id
    // The surface of every hit as a structure of arrays, so that a kernel loads and stores N
    // pixels of one component at once (trace/eye_resolve_kernel.inl and its readers).
    std::vector<float> pointX, pointY, pointZ;     ///< world-space hit point (from barycentrics)
    std::vector<float> normalX, normalY, normalZ;  ///< unit geometric normal towards the eye
    std::vector<float> pointError;    ///< bound of point's distance from its plane (hit_offset.h)
    std::vector<float> bary1, bary2;  ///< barycentrics of v1 and v2
    std::vector<std::uint8_t> lit;    ///< light-major: 255 lit, 0 shadowed
    /// Row length of every buffer above: the tile edge rounded up to 16, so that a kernel
    /// vector of up to 16 lanes never leaves its row.
    std::uint32_t stride = 0;

    double eyeSeconds = 0.0, shadowSeconds = 0.0, shadeSeconds = 0.0;
    std::uint64_t shadowQueries = 0, shadowTraced = 0, shadowEarlyLit = 0, shadowBackFacing = 0;
    std::uint64_t alphaTests = 0;  ///< texel lookups of alpha-masked triangles (eye rays)
    float minIntensity = 0.0f, maxIntensity = 0.0f;
    SoftScratch soft;  ///< soft-shadow mailbox and counters (trace/soft_traversal.h)

    void resize(std::uint32_t tileSize, std::size_t lightCount);
    void resetCounters();

    glm::vec3 point(std::uint32_t p) const { return {pointX[p], pointY[p], pointZ[p]}; }
    glm::vec3 normal(std::uint32_t p) const { return {normalX[p], normalY[p], normalZ[p]}; }
    glm::vec2 bary(std::uint32_t p) const { return {bary1[p], bary2[p]}; }
    void setSurface(std::uint32_t p, const glm::vec3& x, const glm::vec3& n, float error) {
        pointX[p] = x.x, pointY[p] = x.y, pointZ[p] = x.z;
        normalX[p] = n.x, normalY[p] = n.y, normalZ[p] = n.z;
        pointError[p] = error;
    }
};

/// Pixel rectangle [x0, x1) x [y0, y1) of a tile.
struct TileRect {
    std::uint32_t tile;  ///< row-major tile index
    std::uint32_t x0, y0, x1, y1;
};

struct TileFrame;
struct SoftTileInputs;

/// The SIMD kernels of the tile pass for one ISA (trace/tile_kernels.h).
struct TileKernels {
    /// One triangle into a tile's hit buffers t and tri, rows `stride` long. Only pixels of the
    /// triangle's rectangle inside `rect` change, and only where the triangle is strictly nearer.
    void (*eyeRaster)(const EyeTriangle& et, std::uint32_t id, const TileRect& rect,
                      std::uint32_t stride, float* t, std::uint32_t* tri) = nullptr;
    /// The same for a triangle with an alpha mask: a lane takes the hit only where the mask is
    /// solid; `lookups` counts the mask lookups.
    void (*eyeRasterAlpha)(const TriangleInput& in, const EyeTriangle& et, std::uint32_t id,
                           const TileRect& rect, std::uint32_t stride, float* t, std::uint32_t* tri,
                           std::uint64_t& lookups) = nullptr;
    /// The farthest depth in the tile's hit buffer t (h rows `stride` long, 0 past the tile's
    /// width): infinity while a pixel has no hit.
    float (*eyeFarthest)(const float* t, std::uint32_t stride, std::uint32_t h) = nullptr;
    /// Barycentrics, point, normal and error bound of every hit of the tile, and the depth and
    /// triangle-id outputs (trace/eye_resolve_kernel.inl).
    void (*eyeResolve)(const TileFrame& frame, const TileRect& rect, TileScratch& s) = nullptr;
    /// Hard shadows of point or spot light `light` (traced, with its grid) into the tile's lit
    /// values and the mask output (trace/shadow_local_kernel.inl).
    void (*localShadows)(const TileFrame& frame, const TileRect& rect, TileScratch& s,
                         std::size_t light, const LightGrid& grid) = nullptr;
    /// The same for a traced directional light (trace/shadow_sun_kernel.inl).
    void (*sunShadows)(const TileFrame& frame, const TileRect& rect, TileScratch& s,
                       std::size_t light, const DirectionalGrid& grid) = nullptr;
    /// Shading and tone mapping of the tile into the colour output (shade/shade_kernel.inl).
    void (*shade)(const TileFrame& frame, const TileRect& rect, TileScratch& s) = nullptr;
};

/// What every tile of a frame reads.
struct TileFrame {
    const TriangleInput* triangles = nullptr;
    const EyeView* view = nullptr;
    const EyeGrid* eyeGrid = nullptr;
    std::span<const Light> lights;
    const LightPlan* plans = nullptr;           ///< one per light
    const LightGrid* lightGrids = nullptr;      ///< point and spot lights, by LightPlan::grid
    const DirectionalGrid* sunGrids = nullptr;  ///< directional lights, by LightPlan::grid
    const Options* options = nullptr;
    ToneRange range;
    const FrameOutput* output = nullptr;
    const TileKernels* kernels = nullptr;  ///< for this CPU, chosen once per ShadowSystem
    const SoftTileInputs* soft = nullptr;  ///< the soft lights (trace/soft_tile.h), or null
    // Only what an output reads is computed (FrameOutput: any buffer may be null). Without a
    // colour buffer nothing is shaded; without colour, masks or a debug view of the queries no
    // shadow query runs, and the resolve writes depth and ids only: a visibility frame, the
    // work of a depth-buffered pass (gnomon-bench's eye-only frames).
    bool shade = true;    ///< the colour output is written
    bool shadows = true;  ///< every pixel's shadow queries run (lit values, masks)
};

TileRect tileRect(const TileFrame& frame, std::uint32_t tile);

void traceEyeTile(const TileFrame& frame, const TileRect& rect, TileScratch& scratch);
void traceShadowTile(const TileFrame& frame, const TileRect& rect, TileScratch& scratch);
void shadeTile(const TileFrame& frame, const TileRect& rect, TileScratch& scratch);

}  // namespace gnomon::detail
