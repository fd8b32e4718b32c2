#include "embree_geometry.h"

#include <algorithm>
#include <cmath>

#include <glm/vec2.hpp>

namespace gnomon::bench {

EmbreeGeometry::EmbreeGeometry(RTCDevice device, RTCScene scene, const BenchScene& bench,
                               RTCBuildQuality quality)
    : bench_(bench) {
    const std::size_t n = bench.triangleCount();
    vertices_.resize(9 * n + 1, 0.0f);
    std::copy_n(&bench.positions[0].x, 9 * n, vertices_.begin());
    for (std::uint32_t t = 0; t < n; ++t) {
        const std::size_t g = bench.alphaTested(t) ? 1 : 0;
        triangleOf_[g].push_back(t);
        for (std::uint32_t k = 0; k < 3; ++k)
            indices_[g].push_back(3 * t + k);
    }
    if (!triangleOf_[1].empty() &&
        !rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_FILTER_FUNCTION_SUPPORTED)) {
        error_ = "embree: this Embree build has no filter functions, needed for the alpha test";
        return;
    }
    for (unsigned g = 0; g < 2; ++g) {
        if (triangleOf_[g].empty()) continue;
        RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        geometries_[g] = geometry;
        rtcSetGeometryBuildQuality(geometry, quality);
        rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                   vertices_.data(), 0, 3 * sizeof(float), 3 * n);
        rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                   indices_[g].data(), 0, 3 * sizeof(std::uint32_t),
                                   triangleOf_[g].size());
        if (g == 1) {
            rtcSetGeometryUserData(geometry, this);
            rtcSetGeometryIntersectFilterFunction(geometry, &EmbreeGeometry::alphaFilter);
            rtcSetGeometryOccludedFilterFunction(geometry, &EmbreeGeometry::alphaFilter);
        }
        rtcCommitGeometry(geometry);
        rtcAttachGeometryByID(scene, geometry, g);
    }
}

EmbreeGeometry::~EmbreeGeometry() {
    for (RTCGeometry g : geometries_)
        if (g) rtcReleaseGeometry(g);
}

void EmbreeGeometry::update() {
    for (RTCGeometry g : geometries_) {
        if (!g) continue;
        rtcUpdateGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0);
        rtcCommitGeometry(g);
    }
}

bool EmbreeGeometry::isHole(std::uint32_t t, float u, float v) const {
    const gnomon::AlphaMask& m = bench_.alpha.masks[bench_.alphaMask[t]];
    const glm::vec2* uv = &bench_.uvs[3 * std::size_t(t)];
    const glm::vec2 c = (1.0f - u - v) * uv[0] + u * uv[1] + v * uv[2];
    if (!std::isfinite(c.x) || !std::isfinite(c.y)) return false;  // solid, as in the module
    auto wrap = [](float x, std::uint32_t size) {
        const double f = std::floor(double(x) * double(size));
        const double r = f - double(size) * std::floor(f / double(size));
        return std::min(std::uint32_t(r), size - 1);
    };
    const std::uint32_t x = wrap(c.x, m.width), y = wrap(c.y, m.height);
    return float(m.alpha[std::size_t(y) * m.width + x]) < m.cutoff * 255.0f;
}

void EmbreeGeometry::alphaFilter(const RTCFilterFunctionNArguments* args) {
    const EmbreeGeometry& self = *static_cast<const EmbreeGeometry*>(args->geometryUserPtr);
    const unsigned n = args->N;
    for (unsigned i = 0; i < n; ++i) {
        if (args->valid[i] != -1) continue;
        const std::uint32_t t = self.triangle(1, RTCHitN_primID(args->hit, n, i));
        if (self.isHole(t, RTCHitN_u(args->hit, n, i), RTCHitN_v(args->hit, n, i)))
            args->valid[i] = 0;
    }
}

}  // namespace gnomon::bench
