#pragma once
// Seeded inputs for gnomon-simd-bench (docs/simd.md): the same data goes to every kernel
// variant, so their outputs can be compared bit for bit.

#include <cstdint>
#include <vector>

#include "grid/eye_grid.h"
#include "grid/light_grid.h"
#include "trace/tile_tracer.h"

namespace gnomon::bench {

/// One 64 x 64 eye tile (not at the screen origin) and the triangles listed in it, in list
/// order: random camera-space triangles whose projections are 2..64 pixels across (log-uniform),
/// set up exactly as EyeGrid does (geometry/triangle_setup.h), front and back faces mixed.
struct EyeTileInput {
    detail::TileRect rect{};
    std::uint32_t stride = 64;  ///< tile row length in the t / tri buffers
    std::vector<detail::EyeTriangle> triangles;
};
EyeTileInput makeEyeTile(std::uint32_t seed, std::uint32_t triangleCount);

/// 16 shadow rays sharing one light-grid cell, and that cell's triangle list.
struct RayPacket {
    alignas(64) float qx[16];
    alignas(64) float qy[16];
    alignas(64) float qz[16];
    alignas(64) std::uint32_t exclude[16];  ///< per ray: the triangle it starts on
    std::uint32_t first = 0, count = 0;     ///< the list: ids[first .. first + count)
};

/// Packets of a point light at the origin: rays end 10..20 from the light in a cell ~1/256 of a
/// cube face wide, lists of 0..200 triangles drawn (ascending, as the grid lists them) from a
/// pool set up as LightGrid does. Pool triangles overlap the cell, a few cells wide, most of
/// them beyond the receivers (the receivers' own surfaces and what lies behind them), so about
/// half of the rays are occluded; docs/simd.md gives the measured rates.
struct ShadowInput {
    std::vector<detail::LightTriangle> setup;  ///< indexed by triangle id
    std::vector<std::uint32_t> ids;
    std::vector<RayPacket> packets;
};
ShadowInput makeShadowInput(std::uint32_t seed, std::uint32_t packetCount);

}  // namespace gnomon::bench
