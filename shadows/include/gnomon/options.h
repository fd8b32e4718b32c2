#pragma once

#include <cstdint>

namespace gnomon {

enum class ShadowMode {
    kOff,   ///< every surface facing a light is lit by it
    kHard,  ///< exact hard shadows: one any-hit ray per pixel and light (paper 5.2)
    /// Area lights (Light::shape of non-zero size): the visible fraction of the light from
    /// softSamples rays per pixel through a 3D perspective grid (paper 5.3); every other light
    /// keeps exact hard shadows.
    kSoft,
};

/// Instruction set of the tracing kernels.
enum class SimdPath {
    kAuto,    ///< the widest this CPU runs (chosen once, at creation)
    kScalar,  ///< one lane: the reference the SIMD paths are tested against
    kSse2,    ///< 4 lanes
    kAvx2,    ///< 8 lanes
    kAvx512,  ///< 16 lanes
};

/// Settings of a ShadowSystem. Every default is valid; out-of-range values are clamped and
/// reported once through RenderResult::message.
struct Options {
    ShadowMode shadows = ShadowMode::kHard;
    // The grid defaults are measured (`gnomon-bench --sweep-defaults`, 1920x1200, 1 and 2
    // threads, the courtyard, Sponza and the bunny at 69k, 16k and 1k triangles; README
    // Performance): 64-pixel tiles were fastest or within 3% everywhere; 150 cells per cube face
    // beat the paper's 200 by 3-4% on the courtyard and 10-11% on Sponza (fewer references to
    // build) and lost 2-6% on the 16k-69k bunnies (more rays reach the any-hit test), the best
    // geometric mean of the tried 100-400; a directional grid of 256 cells beat 512 by 3-11% on
    // every scene.
    /// Eye grid tile edge in pixels (paper 5.1: ~100 so a tile's hit buffers stay in L2).
    std::uint32_t eyeTileSize = 64;
    /// Cells per edge of each face of a point light's cube (paper 5.2: 200x200).
    std::uint32_t cubeFaceResolution = 150;
    /// Cells per edge of a spot light's grid (the paper's 200; `gnomon-bench --sweep-defaults`
    /// found no better one for all scenes: README "Choosing the grid defaults").
    std::uint32_t spotResolution = 200;
    /// When set, cubeFaceResolution and spotResolution are where a light's grid starts: it is
    /// built coarser, down to half, where its triangles are large against the cells (each
    /// listed in ~10 or more cells at its last build, ~12 for mostly two-sided triangles), and
    /// finer, up to twice, where they are small (fewer than ~4 cells each); grid/light_grid.cpp
    /// has the measurements: Sponza's cube settles at 78, the courtyard's at 141, the 69k
    /// bunny's goes to 300. Shadows do not depend on the resolution; LightStats::resolution
    /// tells the one built. Off: exactly the resolutions asked for (as `gnomon-bench
    /// --sweep-defaults` needs).
    bool adaptLightResolution = true;
    /// Cells per edge of a directional light's grid, which spans what the eye sees this frame.
    std::uint32_t directionalResolution = 256;
    /// At most this many lights cast shadows per frame, the brightest first (largest colour
    /// component; ties in light order); the others light the scene without shadows. 0: all.
    /// For engines that need a bounded frame time with many lights.
    std::uint32_t maxShadowedLights = 0;
    /// Most triangle references (one triangle listed in one cell) any one grid may hold, in
    /// [65536, 4294967295]; default 2^25 (~0.4-0.8 GB per grid at 12 bytes per reference plus
    /// 50% growth headroom). References grow with the square of a light's resolution for
    /// triangles larger than a cell. A point, spot or directional light's grid over the budget
    /// is rebuilt at half the resolution until it fits (noted in RenderResult::message,
    /// LightStats::resolution says what was used); an eye grid or a soft-shadow grid over it
    /// fails the frame with Status::kOutOfMemory. docs/robustness.md gives the memory per
    /// reference.
    std::uint64_t maxGridReferences = std::uint64_t(1) << 25;
    /// Kernel instruction set; a path the CPU cannot run falls back to the widest it can.
    SimdPath simd = SimdPath::kAuto;
    /// Ambient term added to every lit or shadowed surface (linear, times the albedo).
    float ambient = 0.08f;

    // Soft shadows (ShadowMode::kSoft, paper 5.3).
    /// Rays per pixel and area light, stratified over the light, in [1, 4096].
    std::uint32_t softSamples = 8;
    /// Cells per edge of each face of an area light's 3D perspective grid (paper: 200).
    std::uint32_t softGridResolution = 200;
    /// The fewest depth slices of each face, spaced uniformly in 1/distance, in [1, 64] (paper:
    /// 4). A light whose casters begin far deeper than its nearest gets more, up to 16, so
    /// that no face's last slice spans more than 4x in depth (Sponza's light: 16).
    std::uint32_t softGridSlices = 4;
    /// Seed of the per-pixel sample scramble; the same seed gives the same noise every frame.
    std::uint32_t softSeed = 0;
    /// Edge-aware spatial filter of the visible fraction, guided by depth and normal.
    bool softDenoise = false;
    /// Accumulate the visible fraction over frames while camera, lights and geometry are still.
    bool softTemporal = false;
    /// Measurement only: also count the cells the soft rays cross in a regular world-space grid
    /// with as many cells (FrameStats::softRegularCellVisits; paper Table 5).
    bool softRegularGridStats = false;
};

}  // namespace gnomon
