// An experiment for docs/simd.md, compiled once per ISA like simd_anyhit_isa.cpp: the module's
// eye kernel (trace/eye_raster_kernel.inl) with one change, the four x-slopes copied into locals
// before the loops. In the module's kernel GCC reloads and re-broadcasts et.cx[i] on every
// vector step, because the stores through `float* t` may alias the EyeTriangle; Highway's
// explicit Set() hoists them. Same operations, same bits (checked against the reference).

#include <cstddef>
#include <cstdint>

#include "simd/simd_width.h"
#include "trace/eye_raster.h"

#ifndef GNOMON_ISA
#error "GNOMON_ISA (namespace) and GNOMON_ISA_LANES must be defined by the build"
#endif

namespace gnomon::detail::GNOMON_ISA {

void rasterizeEyeTriangleHoisted(const EyeTriangle& et, std::uint32_t id, const TileRect& rect,
                                 std::uint32_t stride, float* t, std::uint32_t* tri) {
    constexpr int N = GNOMON_ISA_LANES;
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    const int x0 = et.x0 > int(rect.x0) ? et.x0 : int(rect.x0);
    const int x1 = et.x1 < int(rect.x1) - 1 ? et.x1 : int(rect.x1) - 1;
    const int y0 = et.y0 > int(rect.y0) ? et.y0 : int(rect.y0);
    const int y1 = et.y1 < int(rect.y1) - 1 ? et.y1 : int(rect.y1) - 1;
    if (x0 > x1 || y0 > y1) return;
    const int lx0 = x0 - int(rect.x0), lx1 = x1 - int(rect.x0);
    const int ax0 = lx0 & ~(N - 1);
    const I lane = S::laneIndex();
    const F laneF = S::toFloat(lane);
    const typename S::U idv = S::splat(id);
    const float cx0 = et.cx[0], cx1 = et.cx[1], cx2 = et.cx[2], cx3 = et.cx[3], det = et.det;
    for (int y = y0; y <= y1; ++y) {
        const float py = float(y) + 0.5f;
        const float r0 = et.c0[0] + py * et.cy[0];
        const float r1 = et.c0[1] + py * et.cy[1];
        const float r2 = et.c0[2] + py * et.cy[2];
        const float r3 = et.c0[3] + py * et.cy[3];
        float* tRow = t + std::size_t(y - int(rect.y0)) * stride;
        std::uint32_t* idRow = tri + std::size_t(y - int(rect.y0)) * stride;
        for (int lx = ax0; lx <= lx1; lx += N) {
            const F px = (S::splat(float(lx + int(rect.x0))) + laneF) + 0.5f;
            const F e0 = r0 + px * cx0;
            const F e1 = r1 + px * cx1;
            const F e2 = r2 + px * cx2;
            const F plane = r3 + px * cx3;
            const F tt = det / plane;
            const F old = S::load(tRow + lx);
            const I col = lane + lx;
            const I hit = (col >= lx0) & (col <= lx1) & (e0 >= 0.0f) & (e1 >= 0.0f) & (e2 >= 0.0f) &
                          (plane > 0.0f) & (tt < old);
            S::store(tRow + lx, hit ? tt : old);
            const typename S::U oldId = S::load(idRow + lx);
            S::store(idRow + lx, hit ? idv : oldId);
        }
    }
}

}  // namespace gnomon::detail::GNOMON_ISA
