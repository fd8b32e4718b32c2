#pragma once
// Plain per-pixel and per-ray loops that the kernels are checked against in
// gnomon-simd-bench: written from the setups' definitions (grid/eye_grid.h, grid/light_grid.h),
// not from the kernels, in the same IEEE operation order so that the expected answer is exact
// to the bit.

#include <cstdint>

#include "simd_bench_inputs.h"

namespace gnomon::bench {

/// Nearest hit per pixel of the tile over the triangles in list order (strictly nearer wins,
/// so the first of equal depths stays): t = +inf and tri = ~0u where nothing is hit.
void referenceEyeTile(const EyeTileInput& in, float* t, std::uint32_t* tri);

/// Bit r set when ray r of the packet is blocked by a listed triangle other than its own.
std::uint32_t referenceOccluded(const ShadowInput& in, const RayPacket& packet);

}  // namespace gnomon::bench
