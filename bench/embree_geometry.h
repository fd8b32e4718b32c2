#pragma once
// The bench's world triangles as Embree geometry, set up as an engine would hand them to
// Embree: the opaque triangles in geometry 0, the alpha-tested ones (the courtyard's leaf cards)
// in geometry 1, whose intersect and occluded filter functions run the CONTRACT's alpha test
// (nearest texel, wrap-around, solid where alpha >= cutoff * 255) at Embree's barycentrics of
// each candidate hit. Only the alpha-tested triangles pay for the callback. Both geometries
// index one shared vertex buffer of the soup. Used by the hard-shadow side (embree_side.h) and
// the soft-shadow comparison (soft_bench.h).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <embree3/rtcore.h>

#include "scenes.h"

namespace gnomon::bench {

class EmbreeGeometry {
public:
    /// Attaches the geometries to `scene` (created by the caller, with its own flags), each at
    /// `quality`; error() says why not when the device lacks filter functions.
    EmbreeGeometry(RTCDevice device, RTCScene scene, const BenchScene& bench,
                   RTCBuildQuality quality);
    ~EmbreeGeometry();
    EmbreeGeometry(const EmbreeGeometry&) = delete;
    EmbreeGeometry& operator=(const EmbreeGeometry&) = delete;

    const std::string& error() const { return error_; }
    /// The bench triangle of a hit.
    std::uint32_t triangle(unsigned geomID, unsigned primID) const {
        return triangleOf_[geomID][primID];
    }
    /// Marks the vertices modified and commits the geometries: the per-frame rebuild, before
    /// rtcCommitScene.
    void update();

private:
    bool isHole(std::uint32_t t, float u, float v) const;
    static void alphaFilter(const RTCFilterFunctionNArguments* args);

    const BenchScene& bench_;
    std::string error_;
    std::array<RTCGeometry, 2> geometries_{};
    std::vector<float> vertices_;                           // 3 floats per vertex, + 1 of padding
    std::array<std::vector<std::uint32_t>, 2> indices_;     // per geometry, into the soup
    std::array<std::vector<std::uint32_t>, 2> triangleOf_;  // per geometry: primID -> triangle
};

}  // namespace gnomon::bench
