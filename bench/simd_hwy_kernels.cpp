// Highway's per-target compilation: foreach_target.h re-includes this file once per target
// (HWY_TARGET_INCLUDE), each time inside HWY_NAMESPACE with that target's attributes; the
// HWY_ONCE part builds the dispatch tables. -ffp-contract=off as for the module's kernels, so
// mul + add stay two roundings and the lanes give the scalar bits.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd_hwy_kernels.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include "simd_hwy_kernels.h"

HWY_BEFORE_NAMESPACE();
namespace gnomon::bench::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// trace/eye_raster_kernel.inl, operation for operation.
void RasterizeEye(const detail::EyeTriangle& et, std::uint32_t id, const detail::TileRect& rect,
                  std::uint32_t stride, float* t, std::uint32_t* tri) {
    const hn::ScalableTag<float> df;
    const hn::RebindToSigned<decltype(df)> di;
    const hn::RebindToUnsigned<decltype(df)> du;
    const int n = int(hn::Lanes(df));
    const int x0 = et.x0 > int(rect.x0) ? et.x0 : int(rect.x0);
    const int x1 = et.x1 < int(rect.x1) - 1 ? et.x1 : int(rect.x1) - 1;
    const int y0 = et.y0 > int(rect.y0) ? et.y0 : int(rect.y0);
    const int y1 = et.y1 < int(rect.y1) - 1 ? et.y1 : int(rect.y1) - 1;
    if (x0 > x1 || y0 > y1) return;
    const int lx0 = x0 - int(rect.x0), lx1 = x1 - int(rect.x0);
    const int ax0 = lx0 & ~(n - 1);
    const auto lane = hn::Iota(di, 0);
    const auto laneF = hn::ConvertTo(df, lane);
    const auto idv = hn::Set(du, id);
    const auto zero = hn::Zero(df);
    const auto half = hn::Set(df, 0.5f);
    const auto det = hn::Set(df, et.det);
    // Highway 1.0 has only > and < for signed integers: col >= lx0 is col > lx0 - 1.
    const auto first = hn::Set(di, lx0 - 1), last = hn::Set(di, lx1 + 1);
    const auto cx0 = hn::Set(df, et.cx[0]), cx1 = hn::Set(df, et.cx[1]);
    const auto cx2 = hn::Set(df, et.cx[2]), cx3 = hn::Set(df, et.cx[3]);
    for (int y = y0; y <= y1; ++y) {
        const float py = float(y) + 0.5f;
        const auto r0 = hn::Set(df, et.c0[0] + py * et.cy[0]);
        const auto r1 = hn::Set(df, et.c0[1] + py * et.cy[1]);
        const auto r2 = hn::Set(df, et.c0[2] + py * et.cy[2]);
        const auto r3 = hn::Set(df, et.c0[3] + py * et.cy[3]);
        float* tRow = t + std::size_t(y - int(rect.y0)) * stride;
        std::uint32_t* idRow = tri + std::size_t(y - int(rect.y0)) * stride;
        for (int lx = ax0; lx <= lx1; lx += n) {
            const auto px = hn::Add(hn::Add(hn::Set(df, float(lx + int(rect.x0))), laneF), half);
            const auto e0 = hn::Add(r0, hn::Mul(px, cx0));
            const auto e1 = hn::Add(r1, hn::Mul(px, cx1));
            const auto e2 = hn::Add(r2, hn::Mul(px, cx2));
            const auto plane = hn::Add(r3, hn::Mul(px, cx3));
            const auto tt = hn::Div(det, plane);
            const auto old = hn::LoadU(df, tRow + lx);
            const auto col = hn::Add(lane, hn::Set(di, lx));
            const auto inside = hn::RebindMask(df, hn::And(hn::Gt(col, first), hn::Lt(col, last)));
            const auto hit =
                hn::And(hn::And(inside, hn::And(hn::Ge(e0, zero), hn::Ge(e1, zero))),
                        hn::And(hn::And(hn::Ge(e2, zero), hn::Gt(plane, zero)), hn::Lt(tt, old)));
            hn::StoreU(hn::IfThenElse(hit, tt, old), df, tRow + lx);
            const auto oldId = hn::LoadU(du, idRow + lx);
            hn::StoreU(hn::IfThenElse(hn::RebindMask(du, hit), idv, oldId), du, idRow + lx);
        }
    }
}

// bench/simd_anyhit_kernel.inl, operation for operation.
std::uint32_t OccludedLanes16(const float* qx, const float* qy, const float* qz,
                              const std::uint32_t* exclude, const detail::LightTriangle* setup,
                              const std::uint32_t* ids, std::uint32_t count) {
    const hn::ScalableTag<float> df;
    const hn::RebindToUnsigned<decltype(df)> du;
    const int n = int(hn::Lanes(df));
    const auto zero = hn::Zero(df);
    std::uint32_t blocked = 0;
    for (int base = 0; base < 16; base += n) {
        const auto x = hn::LoadU(df, qx + base), y = hn::LoadU(df, qy + base);
        const auto z = hn::LoadU(df, qz + base);
        const auto own = hn::LoadU(du, exclude + base);
        auto occluded = hn::FirstN(df, 0);
        for (std::uint32_t k = 0; k < count; ++k) {
            const std::uint32_t id = ids[k];
            const detail::LightTriangle& t = setup[id];
            const auto dot = [&](const glm::vec3& e) {
                return hn::Add(hn::Add(hn::Mul(x, hn::Set(df, e.x)), hn::Mul(y, hn::Set(df, e.y))),
                               hn::Mul(z, hn::Set(df, e.z)));
            };
            const auto e0 = dot(t.edge[0]), e1 = dot(t.edge[1]), e2 = dot(t.edge[2]);
            const auto plane = dot(t.normal);
            const auto edges =
                hn::And(hn::And(hn::Ge(e0, zero), hn::Ge(e1, zero)),
                        hn::And(hn::Ge(e2, zero), hn::Lt(hn::Set(df, t.det), plane)));
            const auto notOwn = hn::RebindMask(df, hn::Ne(own, hn::Set(du, id)));
            occluded = hn::Or(occluded, hn::And(edges, notOwn));
            if (hn::AllTrue(df, occluded)) break;
        }
        std::uint8_t bits[8] = {};
        hn::StoreMaskBits(df, occluded, bits);
        blocked |= (std::uint32_t(bits[0]) | std::uint32_t(bits[1]) << 8) << base;
    }
    return blocked;
}

const char* DispatchedTargetName() {
    return hwy::TargetName(HWY_TARGET);
}

}  // namespace gnomon::bench::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace gnomon::bench {

HWY_EXPORT(RasterizeEye);
HWY_EXPORT(OccludedLanes16);
HWY_EXPORT(DispatchedTargetName);

void hwyRasterizeEye(const detail::EyeTriangle& et, std::uint32_t id, const detail::TileRect& rect,
                     std::uint32_t stride, float* t, std::uint32_t* tri) {
    HWY_DYNAMIC_DISPATCH(RasterizeEye)(et, id, rect, stride, t, tri);
}

std::uint32_t hwyOccludedLanes16(const float* qx, const float* qy, const float* qz,
                                 const std::uint32_t* exclude, const detail::LightTriangle* setup,
                                 const std::uint32_t* ids, std::uint32_t count) {
    return HWY_DYNAMIC_DISPATCH(OccludedLanes16)(qx, qy, qz, exclude, setup, ids, count);
}

const char* hwyDispatchedTarget() {
    return HWY_DYNAMIC_DISPATCH(DispatchedTargetName)();
}

std::vector<std::int64_t> hwyRunnableTargets() {
    return hwy::SupportedAndGeneratedTargets();
}

void hwyForceTarget(std::int64_t target) {
    hwy::SetSupportedTargetsForTest(target);
}

const char* hwyTargetName(std::int64_t target) {
    return hwy::TargetName(target);
}

}  // namespace gnomon::bench
#endif  // HWY_ONCE
