// Grid memory stays within the bound docs/robustness.md states, computed here from the grid
// types' sizes: per triangle (setup), per cell (list starts, distance bounds), per reference
// (three 32-bit arrays, grown with 50% headroom) and a fixed histogram per grid. It is held at
// the peak: a frame with fewer references keeps the capacity of the largest one. If a grid
// gains a buffer, this test fails until the bound (and the doc) say what it costs.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "frame_compare.h"
#include "grid/bin_sort.h"
#include "grid/directional_grid.h"
#include "grid/eye_grid.h"
#include "grid/light_grid.h"
#include "test_scenes.h"

namespace gnomon::testing {
namespace {

using detail::BinSort;

/// log2 of the cells per band of a BinSort over `cells` cells (grid/bin_sort.cpp: consecutive
/// cells per band double until fewer than kMaxBands bands remain).
std::uint32_t bandShift(std::size_t cells) {
    std::uint32_t shift = 0;
    while ((cells >> shift) >= BinSort::kMaxBands)
        ++shift;
    return shift;
}

/// One BinSort: list starts per cell, the chunk x band histogram, and per reference the list
/// entry and its band-grouped triangle and cell: one packed word when the triangle ids leave
/// room for the cell within the band, else two.
std::size_t binSortBound(std::size_t cells, std::size_t refs, std::size_t triangles) {
    const std::uint32_t shift = bandShift(cells);
    const std::size_t b = (cells >> shift) + 1;
    const std::size_t grown = refs + refs / 2;  // grid/grow.h headroom
    const std::size_t perReference = triangles <= (std::uint64_t(1) << (32 - shift)) ? 2 : 3;
    return 4 * ((cells + 1) + BinSort::kChunks * b + (b + 1) + perReference * grown);
}

struct GridShape {
    std::size_t triangles = 0, tiles = 0, workers = 1;
    std::vector<std::size_t> lightCells;  // per point or spot light
    std::vector<std::size_t> sunCells;    // per directional light
};

/// The bound for one frame rendered by a fresh ShadowSystem, whose references total
/// `eyeRefs` in the eye grid and `lightRefs` over all light grids.
std::size_t gridBound(const GridShape& g, std::size_t eyeRefs, std::size_t lightRefs) {
    // The distance order (grid/distance_order.h) of a grid: an id per triangle with headroom
    // and one count per key (the eye grid's when its tiles are depth-ordered, a point, spot or
    // directional light's when its lists are).
    const std::size_t order = 4 * (g.triangles + g.triangles / 2) +
                              4 * ((std::size_t(1) << (32 - detail::kDistanceKeyShift)) + 1);
    // Eye grid: setup, reference count, tile span and depth bound per triangle.
    std::size_t bytes =
        g.triangles * (sizeof(detail::EyeTriangle) + 4 + sizeof(detail::TileSpan) + 4) +
        (sizeof(detail::EyeSetupCounts) + sizeof(detail::Box)) * g.workers +
        binSortBound(g.tiles, eyeRefs, g.triangles) + order;
    // Light references are summed over the grids; the per-reference cost is linear, so all of
    // them may be charged to one grid's BinSort (the others get only their fixed part): the one
    // with the most cells, whose bands are widest and so the last to pack (the largest cost).
    std::size_t widest = 0;
    for (std::size_t cells : g.lightCells)
        widest = std::max(widest, cells);
    for (std::size_t cells : g.sunCells)
        widest = std::max(widest, cells);
    bool charged = false;
    auto chargeRefs = [&](std::size_t cells) {
        if (charged || cells != widest) return std::size_t(0);
        charged = true;
        return lightRefs;
    };
    for (std::size_t cells : g.lightCells) {
        // Setup, face rectangles, narrowed rows, reference count and the packed distance bound.
        const std::size_t perTriangle = sizeof(detail::LightTriangle) +
                                        detail::LightGrid::kMaxFaces * sizeof(detail::FaceRect) +
                                        sizeof(detail::FaceRows) + 8;
        // Per cell the distance bound, and where the grid keeps its cells' nearest triangles
        // that triangle and the others' bound; two edges per cell row (at most sqrt(cells) + 1).
        const std::size_t edges = 2 * (std::size_t(std::sqrt(double(cells))) + 1);
        bytes += g.triangles * perTriangle + order + 12 * cells + 4 * edges +
                 binSortBound(cells, chargeRefs(cells), g.triangles);
    }
    for (std::size_t cells : g.sunCells) {
        // Setup, reference count, a 4-entry cell rectangle and the packed depth bound.
        const std::size_t perTriangle = sizeof(detail::SunTriangle) + 4 + 16 + 4;
        bytes += g.triangles * perTriangle + order + 4 * cells +
                 binSortBound(cells, chargeRefs(cells), g.triangles);
    }
    return bytes;
}

void expectWithinBound(const std::string& label, const TestScene& scene, const Camera& cam,
                       const Options& options) {
    SerialScheduler serial;
    const ModuleFrame m = renderWithModule(scene.input(), cam, scene.lights, options, serial);
    ASSERT_TRUE(m.result.ok()) << m.result.message;
    GridShape g;
    g.triangles = scene.triangleCount();
    const std::size_t tile = options.eyeTileSize;
    g.tiles = ((cam.width + tile - 1) / tile) * ((cam.height + tile - 1) / tile);
    // One frame of a fresh system: every grid at the asked resolution (an adapted one moves from
    // the second frame on, and a refining one then holds the room of its finest build:
    // docs/robustness.md).
    for (const Light& l : scene.lights) {
        const std::size_t cube = options.cubeFaceResolution, spot = options.spotResolution,
                          sun = options.directionalResolution;
        if (l.type == LightType::kPoint) g.lightCells.push_back(6 * cube * cube);
        if (l.type == LightType::kSpot) g.lightCells.push_back(spot * spot);
        if (l.type == LightType::kDirectional) g.sunCells.push_back(sun * sun);
    }
    const std::size_t refs = m.stats.eyeTriangleRefs + m.stats.lightTriangleRefs;
    const std::size_t bound = gridBound(g, m.stats.eyeTriangleRefs, m.stats.lightTriangleRefs);
    std::printf("[grid memory] %s: %zu triangles, %zu references, %zu bytes held, bound %zu\n",
                label.c_str(), g.triangles, refs, m.stats.gridBytes, bound);
    EXPECT_LE(m.stats.gridBytes, bound)
        << label << ": grid memory beyond the bound of docs/robustness.md; update both";
    // Every reference really costs at least its two 32-bit entries (the list entry and the
    // packed band entry): the per-reference term is not slack.
    EXPECT_GE(m.stats.gridBytes, 8 * refs) << label;
}

TEST(GridMemory, WithinTheStatedBoundForDefaultAndOddGrids) {
    for (const std::string& name :
         {std::string("boxes"), std::string("blob"), std::string("room")}) {
        const TestScene s = generatedScene(name);
        for (const NamedOptions& o : comparisonOptions()) {
            Camera cam = s.views[0];
            cam.width = 200;
            cam.height = 150;
            expectWithinBound(name + " " + o.name, s, cam, o.options);
        }
    }
}

TEST(GridMemory, HeldAtThePeakAcrossFrames) {
    const TestScene s = generatedScene("boxes");
    Camera wide = s.views[0];
    wide.width = 256;
    wide.height = 192;
    Camera narrow = wide;
    narrow.fovYDegrees = 10.0f;  // the same image, far fewer triangles per tile
    ShadowSystem system;
    SerialScheduler serial;
    std::vector<std::uint8_t> masks(s.lights.size() * 256 * 192);
    FrameOutput out;
    out.masks = masks.data();
    FrameInput in;
    in.triangles = s.input();
    in.lights = s.lights;
    auto frame = [&](const Camera& cam) {
        in.camera = cam;
        FrameStats st;
        EXPECT_TRUE(system.renderFrame(in, serial, out, &st).ok());
        return st;
    };
    const FrameStats a = frame(wide);
    const FrameStats b = frame(wide);
    EXPECT_EQ(a.gridBytes, b.gridBytes) << "a repeated frame grows nothing";
    const FrameStats c = frame(narrow);
    EXPECT_NE(c.eyeTriangleRefs, a.eyeTriangleRefs);
    EXPECT_GE(c.gridBytes, a.gridBytes) << "capacity is kept, not released";
}

}  // namespace
}  // namespace gnomon::testing
