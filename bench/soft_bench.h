#pragma once
// Soft shadows (issue 5, paper 5.3): Gnomon's 3D perspective grid beside Embree's
// rtcOccluded4 on the same workload: the same view, an area light in place of the scene's
// point light (a square of 2% of the scene's diagonal, horizontal), the same number of rays
// per pixel (8) stratified the same way over it, and four rays of one pixel per packet. Also
// the paper's Table 5 count: cells crossed per ray in the perspective grid and in a regular
// grid with as many cells (all faces that hold triangles, and one face: 200 x 200 x 4 against
// the paper's 54^3).

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_options.h"
#include "scenes.h"

namespace gnomon::bench {

struct SoftBenchRow {
    std::string scene;
    std::string light;  ///< as a gnomon-render --light SPEC
    std::uint32_t threads = 0;
    std::uint32_t samples = 0;
    std::uint64_t rays = 0;  ///< Gnomon's soft rays per frame (samples facing the surface)
    double gnomonShadowMs = 0.0, gnomonMrays = 0.0;  ///< medians over the timed frames
    std::uint64_t embreeRays = 0;
    double embreeShadowMs = 0.0, embreeMrays = 0.0;
    std::string embreeError;  ///< why Embree did not run, if it did not
    double cellsPerRay = 0.0, stepsPerRay = 0.0, testsPerRay = 0.0;
    double regularCellsPerRay = 0.0, regularFaceCellsPerRay = 0.0;
    std::uint64_t gridCells = 0, regularCells = 0, regularFaceCells = 0;
    /// Mean |Gnomon - Embree| of the visible fraction over pixels where both see the same
    /// triangle (two independent 8-sample estimates: their noise, not an error).
    double meanAbsDifference = 0.0;
    std::string error;  ///< Gnomon's, if it failed
};

/// At 1 thread and at the largest of options.threads, for every scene.
std::vector<SoftBenchRow> runSoftBench(const BenchOptions& options, const SceneSet& scenes,
                                       std::ostream& progress);

void writeSoftMarkdown(std::ostream& out, const std::vector<SoftBenchRow>& rows);
nlohmann::json softJson(const std::vector<SoftBenchRow>& rows);

}  // namespace gnomon::bench
