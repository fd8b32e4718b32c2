#pragma once
// The soft-shadow ground truth for the tests: the reference's visible fraction
// (reference::areaVisibility, double precision, every triangle) of each pixel's visible point,
// from many points stratified over the light by code of its own (rect: a jittered k x k grid;
// disk: polar strata of equal area; sphere: cos(theta) x phi strata of its visible cap), and
// the comparison of a module mask with it.

#include <cstdint>
#include <string>
#include <vector>

#include "brute_force_tracer.h"
#include "gnomon/camera.h"
#include "gnomon/light.h"
#include "gnomon/triangle_input.h"

namespace gnomon::testing {

/// `count` points uniform in area over the light (count a square for rect and sphere), jittered
/// with `seed`; for a sphere, over the cap seen from `point`.
std::vector<glm::dvec3> referenceLightSamples(const Light& light, std::uint32_t count,
                                              std::uint64_t seed, const glm::dvec3& point);

/// The reference frame of one area light: eye hits and the visible fraction per pixel (0 on
/// background), from `samples` points per pixel.
struct SoftReference {
    reference::Frame eye;
    std::vector<double> visible;
};
SoftReference softReference(const TriangleInput& triangles, const Camera& camera,
                            const Light& light, std::uint32_t samples);

/// A module mask against the reference, over pixels where both see the same triangle.
struct SoftError {
    std::size_t compared = 0;
    double meanAbs = 0.0;     ///< mean |module - reference|
    double meanSigned = 0.0;  ///< mean (module - reference)
    double maxAbs = 0.0;
    std::string summary() const;
};
/// `fraction[p]` is the module's visible fraction (0..1) at pixel p; `ids` its triangle ids.
SoftError compareSoft(const SoftReference& ref, const std::vector<double>& fraction,
                      const std::vector<std::uint32_t>& ids);

/// Visible fractions from a mask of `samples`-ray estimates: the count of visible rays is
/// recovered exactly (round(mask * samples / 255), exact for samples <= 255), so averages over
/// frames are free of the mask's rounding; above 255 samples, mask / 255.
std::vector<double> maskFractions(const std::uint8_t* mask, std::size_t pixels,
                                  std::uint32_t samples);

}  // namespace gnomon::testing
