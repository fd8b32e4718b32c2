#pragma once
// Embree 3 set up to answer the queries of /work/shared/CONTRACT.md with Gnomon's semantics, as
// an independent reference (it shares no code with shadows/src and reads only the public input
// types). Embree has no per-geometry face culling and cannot skip a ray's own triangle, so one
// filter function, run on every candidate hit, does what Gnomon's grids do by construction:
// - closed triangles (kTriangleClosed, not alpha-tested) count only where the ray's origin sees
//   their front face: back-face culling for eye rays, and for shadow rays cast from the surface
//   towards the light the same rule is front-face culling as seen from the light (paper 5.2);
// - a shadow ray ignores the triangle it leaves from;
// - alpha-tested triangles are two-sided holes where the nearest texel's alpha is below the
//   cutoff (the CONTRACT's reference filter).
// The facing sign is taken in double from the input's float vertices, not from Embree's Ng.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "gnomon/frame_output.h"
#include "gnomon/triangle_input.h"

namespace gnomon::reference {

/// The closest accepted hit of an eye ray.
struct EmbreeHit {
    std::uint32_t triangle = kNoTriangle;
    float distance = std::numeric_limits<float>::infinity();  ///< in units of |dir|
    bool hit() const { return triangle != kNoTriangle; }
};

/// A triangle on a ray, for diagnostics: every one Embree reports, accepted or not.
struct EmbreeCrossing {
    std::uint32_t triangle = kNoTriangle;
    float t = 0.0f;         ///< in units of |dir|
    bool culled = false;    ///< closed and seen from behind by the ray's origin
    bool hole = false;      ///< alpha-tested and transparent there
    bool excluded = false;  ///< the triangle named as the ray's own
};

class EmbreeScene {
public:
    /// Copies the triangles (positions, flags, uvs and alpha masks) and builds the BVH with
    /// RTC_SCENE_FLAG_ROBUST. `buildThreads` 0: Embree's default (every hardware thread).
    explicit EmbreeScene(const TriangleInput& triangles, unsigned buildThreads = 0);
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    /// Empty when the scene is ready; else one line saying why not (then every query misses).
    const std::string& error() const;
    std::size_t size() const;

    /// Closest hit on origin + t dir, t in (0, inf); closed triangles back-face culled.
    /// Thread-safe.
    EmbreeHit intersect(const glm::vec3& origin, const glm::vec3& dir) const;

    /// Any hit (rtcOccluded1) on origin + t dir, t in (tnear, tfar), other than `exclude`
    /// (kNoTriangle: none); closed triangles count only where origin sees their front face.
    /// Thread-safe.
    bool occluded(const glm::vec3& origin, const glm::vec3& dir, float tnear, float tfar,
                  std::uint32_t exclude) const;
    /// The nearest of the occluders occluded() accepts (for diagnostics: which one, where).
    EmbreeHit nearestOccluder(const glm::vec3& origin, const glm::vec3& dir, float tnear,
                              float tfar, std::uint32_t exclude) const;

    /// Every triangle Embree reports on origin + t dir, t in (tnear, tfar), by ascending t.
    std::vector<EmbreeCrossing> crossings(const glm::vec3& origin, const glm::vec3& dir,
                                          float tnear, float tfar,
                                          std::uint32_t exclude = kNoTriangle) const;

    /// The input's data, in double where the semantics need it.
    glm::dvec3 vertex(std::uint32_t triangle, int k) const;
    /// Counter-clockwise geometric normal (v1 - v0) x (v2 - v0), unnormalised; zero when
    /// degenerate.
    const glm::dvec3& normal(std::uint32_t triangle) const;
    /// Closed and not alpha-tested: culled as the filter says.
    bool culls(std::uint32_t triangle) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace gnomon::reference
