#include "grid/light_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "grid/cell_plane_bound.h"
#include "grid/grid_kernels.h"
#include "grid/spot_cone.h"

namespace gnomon::detail {
namespace {

constexpr std::size_t kSetupGrain = 512;

// Adapted resolutions (Options::adaptLightResolution). A triangle larger than a cell is listed
// in every cell of its rectangle, so the references to build grow with the square of the
// resolution, while a ray's list hardly shortens once its cell lies inside the large triangles.
// gnomon-render 1920x1200, 2 threads, one point light, interleaved rounds, frame ms at 150 /
// 120 / 100 / 90 / 75 cells: Sponza (44.7 rectangle cells per inserted triangle at 150; 21.7
// at 100) 35.9 / 34.3 / 33.7 / 33.6 / 34.0; the courtyard (11.4 at 150) 23.3 at 150, 23.0 at
// 120 (noise), 24.7 at 190; the 69k bunny (1.5 at 150) +5.0 ms at 100. So a grid is built at
// the resolution where its triangles cover about kTargetCellsPerTriangle cells each, assuming
// the square law from its last build, never coarser than half of what was asked: with 20 the
// courtyard kept 150, Sponza settled at 100 (at 78 since: below). Outputs do not depend on the
// resolution: a cell lists every triangle that can block a ray in it at any resolution
// (light_grid_test), and adaptive_resolution_test compares every frame with the reference.
// Grids of mostly two-sided triangles have a target of their own, set coarser than the closed
// grids' 20 of the time: their cells keep their nearest triangles (boundCells), so the plane
// bounds, not small cells, light their rays early. Sponza
// at 75 / 85 / 100 cells against 100 with 20 as its target, 5 interleaved rounds at 2 threads:
// -0.39 / -0.21 / +0.22 ms; with 12 it settles at 78 cells: 9 paired rounds at 2 threads frame
// -0.50 ms (build -0.75, shadow +0.26), 7 at 1 thread -1.02 ms. The closed grids' target was
// 20 until 2026-12-25 and is 10 since: the walkthrough's lights at 1280x720 (two torches, 12.6
// and 15.6 cells per triangle at 150, and the lamp's spot, 16.2 at 200) then settle at 134, 120
// and 148 cells, and its 4-light frame took 0.78 ms less at 2 threads (7 paired rounds: build
// -0.78, shadow +0.09; at 8 the build saved 1.45 but the shadows cost 0.63 more); the bench's
// courtyard (11.4 at 150, so 141) within the noise (7 paired rounds: +0.8% at 2 threads, -0.6%
// at 1).
//
// Triangles small against the cells go the other way: each is listed in a cell or a few at any
// resolution, so a finer grid costs few references, while its cells list fewer of them.
// `gnomon-bench --sweep-defaults` (2026-12-25, 1920x1200, 3 rounds, 2 threads; rectangle cells
// per inserted triangle at 150 in brackets), frame speed against 150 at 200 / 300 / 400: the
// 69k bunny (1.66; 2.75 at 300) 1.08 / 1.13 / 1.12x; the 16k bunny (2.93; 4.0 at 200)
// 1.02 / 1.02 / 1.00x; the 1k bunny (21.2) 0.98 / 0.93 / 0.86x; the courtyard (11.4)
// 0.95 / 0.87 / 0.78x. So a grid whose triangles cover fewer than kMinCellsPerTriangle cells
// each is built finer, up to twice the asked resolution, towards where they would cover that
// many by the square law (which overstates their growth, so the grid keeps refining over a few
// frames); between the two targets the asked resolution is kept.
constexpr double kTargetCellsPerTriangle = 10.0;
constexpr double kTargetTwoSidedCellsPerTriangle = 12.0;
constexpr double kMinCellsPerTriangle = 4.0;
// A finer grid is planned only while its references, grown with the square of the resolution
// from the last build's, stay within this share of the budget: an adapted grid is never
// reduced for the budget (that note is for resolutions the host asked for).
constexpr double kFinerBudgetShare = 0.25;
// Changes below this fraction are not made: no rebuild at a new size for noise.
constexpr double kResolutionDeadband = 0.05;
// Face coordinates (u, v, depth) of a light-relative vector. For the cube the components are
// selected, not computed, so a direction on a face edge has |u| == depth exactly.
glm::vec3 toFace(const LightFace& f, bool cube, std::uint32_t faceIndex, const glm::vec3& q) {
    if (cube) {
        const std::uint32_t k = faceIndex / 2;
        const float d = (faceIndex & 1) ? -q[k] : q[k];
        return {q[(k + 1) % 3], q[(k + 2) % 3], d};
    }
    return {glm::dot(f.u, q), glm::dot(f.v, q), glm::dot(f.w, q)};
}

}  // namespace

std::uint32_t LightGrid::chooseResolution(std::uint32_t requested,
                                          std::uint64_t maxReferences) const {
    if (lastResolution_ == 0 || !(lastCellsPerTriangle_ > 0.0)) return requested;
    const double lastRes = double(lastResolution_), asked = double(requested);
    const double coarser = lastRes * std::sqrt((mostlyTwoSided_ ? kTargetTwoSidedCellsPerTriangle
                                                                : kTargetCellsPerTriangle) /
                                               lastCellsPerTriangle_);
    double ideal, low, high;
    if (coarser < asked) {
        ideal = coarser;
        low = std::ceil(asked / 2.0);
        high = asked;
    } else {
        ideal = lastRes * std::sqrt(kMinCellsPerTriangle / lastCellsPerTriangle_);
        low = asked;
        high = double(finestResolution(requested, maxReferences));
    }
    const double wanted = std::clamp(std::round(ideal), low, high);
    const double last = std::clamp(lastRes, low, high);
    return std::uint32_t(std::fabs(wanted - last) < kResolutionDeadband * last ? last : wanted);
}

std::uint32_t LightGrid::finestResolution(std::uint32_t requested,
                                          std::uint64_t maxReferences) const {
    double finest = std::min(2.0 * double(requested), 4096.0);
    // The last build's references (bins_ still holds them: it runs after this).
    const std::uint64_t lastReferences = bins_.references();
    if (lastResolution_ > 0 && lastReferences > 0)
        finest = std::min(finest, std::floor(double(lastResolution_) *
                                             std::sqrt(kFinerBudgetShare * double(maxReferences) /
                                                       double(lastReferences))));
    return std::max(requested, std::uint32_t(finest));
}

void LightGrid::reserveFor(std::uint32_t finest, std::size_t triangleCount) {
    const std::size_t cells = std::size_t(faceCount_) * finest * finest;
    const double growth = double(finest) / double(resolution_);
    // The square law from the last build's references, with resizeWithHeadroom's half again:
    // it overstates how small triangles' references grow, which is what a refining grid holds.
    const double refs = 1.5 * double(bins_.references()) * growth * growth;
    cellMin_.reserve(cells);
    if (mostlyTwoSided_) {  // a finer grid may take the distance order and keep its nearest
        cellNearest_.reserve(cells);
        cellOtherMin_.reserve(cells);
        cellEdges_.reserve(2 * (std::size_t(finest) + 1));
    }
    order_.reserve(triangleCount);
    bins_.reserve(std::uint32_t(cells), std::uint64_t(refs), triangleCount);
}

bool LightGrid::build(const TriangleInput& input, const Light& light, std::uint32_t resolution,
                      TaskScheduler& scheduler, std::uint64_t maxReferences,
                      const GridKernels* kernels, bool adapt, const Box* blockers) {
    const GridKernels setupKernels = kernels ? *kernels : gridKernelsFor(KernelIsa::kScalar);
    requested_ = std::clamp<std::uint32_t>(resolution, 1, 4096);
    // Whether the cells are to keep their nearest triangles (boundCells).
    const std::size_t n = input.count;
    std::size_t closed = 0;
    if (input.flags)
        for (std::size_t i = 0; i < n; ++i)
            closed += (input.flags[i] & kTriangleClosed) != 0;
    mostlyTwoSided_ = 2 * closed < n;
    planned_ = adapt ? chooseResolution(requested_, maxReferences) : requested_;
    position_ = light.position;
    const bool cube = light.type == LightType::kPoint;
    if (cube) {
        faceCount_ = 6;
        extent_ = 1.0f;
        for (std::uint32_t f = 0; f < 6; ++f) {
            const std::uint32_t k = f / 2;
            glm::vec3 w(0.0f), u(0.0f), v(0.0f);
            w[k] = (f & 1) ? -1.0f : 1.0f;
            u[(k + 1) % 3] = 1.0f;
            v[(k + 2) % 3] = 1.0f;
            faces_[f] = {u, v, w};
        }
    } else {
        faceCount_ = 1;
        cone_ = spotCone(light);
        extent_ = cone_.tanHalfAngle;
        const glm::vec3 w = cone_.axis;
        const glm::vec3 helper = std::fabs(w.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
        const glm::vec3 u = glm::normalize(glm::cross(helper, w));
        faces_[0] = {u, glm::cross(w, u), w};
    }

    // A grid refined for the first time takes the room of its finest build: the next frames of
    // its climb then allocate nothing (steady_state_alloc_test).
    if (planned_ > requested_ && lastResolution_ <= requested_)
        reserveFor(finestResolution(requested_, maxReferences), n);
    setup_.resize(n);
    minDistance_.resize(n);
    rects_.resize(n * kMaxFaces);
    faceRows_.resize(n);
    faceMask_.resize(n);
    refCount_.resize(n);
    // Over the budget, the grid is rebuilt at half the resolution: references of triangles
    // larger than a cell fall with the square of it, and a coarser grid is still exact.
    for (resolution_ = planned_;; resolution_ /= 2) {
        setupTriangles(input, cube, blockers, scheduler, setupKernels);
        if (binTriangles(maxReferences, scheduler, setupKernels)) break;
        if (resolution_ == 1) {
            lastResolution_ = 0;
            return false;
        }
    }
    lastResolution_ = resolution_;
    lastCellsPerTriangle_ = order_.referencesPerTriangle();
    return true;
}

void LightGrid::setupTriangles(const TriangleInput& input, bool cube, const Box* blockers,
                               TaskScheduler& scheduler, const GridKernels& kernels) {
    LightRectJob job;
    if (blockers) {
        job.blockersMin = blockers->min;
        job.blockersMax = blockers->max;
    }
    job.input = &input;
    job.light = position_;
    job.cube = cube;
    job.face = faces_[0];
    job.extent = extent_;
    job.resolution = resolution_;
    job.rects = rects_.data();
    job.refCount = refCount_.data();
    job.setup = setup_.data();
    job.minDistance = minDistance_.data();
    job.faceRows = faceRows_.data();
    job.faceMask = faceMask_.data();
    scheduler.parallelFor(input.count, kSetupGrain,
                          [&](std::size_t b, std::size_t e, std::uint32_t) {
                              kernels.lightRects(job, b, e);  // grid/light_rect_kernel.inl
                          });
}

bool LightGrid::binTriangles(std::uint64_t maxReferences, TaskScheduler& scheduler,
                             const GridKernels& kernels) {
    const std::uint32_t res = resolution_, perFace = cellsPerFace(), faces = faceCount_;
    cellMin_.resize(std::size_t(faces) * perFace);
    const float* dist = minDistance_.data();
    // The threshold counts the rectangles' cells (refCount_), before their rows are narrowed:
    // the measurements it rests on were made with whole rectangles (grid/distance_order.h).
    // Two-sided grids from fewer references: the order buys them their cells' nearest triangles
    // too (grid/distance_order.h).
    order_.build(refCount_, dist,
                 mostlyTwoSided_ ? kOrderedTwoSidedReferences : kOrderedReferencesPerTriangle);
    keepsNearest_ = order_.ordered() && mostlyTwoSided_;  // boundCells says why
    if (keepsNearest_) {
        cellNearest_.resize(std::size_t(faces) * perFace);
        cellOtherMin_.resize(std::size_t(faces) * perFace);
        // Cell edges in face coordinates, widened outwards: the low edges, then the high ones.
        cellEdges_.resize(2 * (std::size_t(res) + 1));
        for (std::uint32_t i = 0; i <= res; ++i) {
            cellEdges_[i] = cellEdge(i, res, extent_, -kCellEdgeMargin);
            cellEdges_[res + 1 + i] = cellEdge(i, res, extent_, kCellEdgeMargin);
        }
    }
    return bins_.build(
        refCount_, order_.order(), faces * perFace, maxReferences, scheduler,
        // Each face's rectangle a row at a time; the rows of the face flagged kNarrowed only
        // where the triangle reaches (grid/face_rows.h), stored or, for a tall rectangle,
        // computed here by the kernel.
        [&](std::size_t i, auto&& sink) {
            // Only the faces the setup flagged: the six rectangles are 48 bytes a triangle,
            // most of them empty, read in both passes of the sort (the loads of the first
            // check were its hot spot). Frames interleaved in one process, build at 2 threads:
            // courtyard -0.15 to -0.29 ms, the walkthrough's four lights at 1280x720 -0.58,
            // Sponza -0.09; at 1 thread the courtyard -0.23. A flagged face's rectangle is never
            // empty (the kernel flags the faces it writes one for), so it is not checked again.
            const FaceRect* rects = rects_.data() + i * kMaxFaces;
            for (std::uint32_t m = faceMask_[i]; m != 0; m &= m - 1) {
                const std::uint32_t f = std::uint32_t(__builtin_ctz(m));
                const FaceRect& r = rects[f];
                const std::uint32_t y1 = r.y1 & ~std::uint32_t(FaceRect::kNarrowed);
                const std::uint32_t face = f * perFace;
                if (!(r.y1 & FaceRect::kNarrowed)) {
                    for (std::uint32_t y = r.y0; y <= y1; ++y)
                        sink(face + y * res + r.x0, r.x1 - r.x0 + 1u);
                    continue;
                }
                const FaceRows& rows = faceRows_[i];
                if (FaceRows::storesCells(y1 - r.y0 + 1u, r.x1 - r.x0 + 1u)) {
                    for (std::uint32_t y = r.y0; y <= y1; ++y) {
                        const std::uint8_t* c = rows.cells[y - r.y0];
                        if (c[0] <= c[1]) sink(face + y * res + r.x0 + c[0], c[1] - c[0] + 1u);
                    }
                    continue;
                }
                sinkNarrowedRows(kernels, rows.triangle, r.x0, r.x1, r.y0, y1, res, face, sink);
            }
        },
        // The per-cell lower bounds of paper 5.2, as each band of lists is finished.
        [&](const BinSort::BandLists& lists) { boundCells(lists, kernels); });
}

// The nearest-point bound of paper 5.2: the least distance of the listed triangles (never NaN:
// setupTriangles takes fmax with 0, so a plain minimum is minNum's). In a grid that keeps its
// cells' nearest triangles the first kCellPlaneBounded entries of each list are bounded by
// their planes over the cell's directions as well (grid/cell_plane_bound.h, computed by
// grid/cell_bound_kernel.inl), the nearest of all is kept, and the least bound of the others:
// a receiver's own triangle, listed in its cell when its mesh is open, would otherwise bound
// its ray, and a large one's nearest point lies outside most of its cells.
//
// gnomon-render 1920x1200, Sponza, one point light: early-lit rays 0 -> 410k of 1.42M (every
// entry plane-bounded: 413k, for 1 ms more of build at 1 thread; the first one only: 79k).
// Only grids in distance order (triangles large against the cells) of mostly two-sided
// triangles keep them: a closed mesh's lit faces are culled, so its receivers' triangles are
// not listed, and plane bounds alone lit 3% more of the courtyard's rays early at 400 cells per
// face edge for +3.7 ms of build.
void LightGrid::boundCells(const BinSort::BandLists& lists, const GridKernels& kernels) {
    const float* dist = minDistance_.data();
    const std::uint32_t res = resolution_, perFace = cellsPerFace();
    if (!keepsNearest_) {
        const bool ordered = order_.ordered();
        for (std::uint32_t c = lists.first; c < lists.end; ++c) {
            const std::span<const std::uint32_t> list = lists.cell(c);
            cellMin_[c] = listMinimum(list.data(), list.data() + list.size(), dist, ordered);
        }
        return;
    }
    CellBoundJob job;
    job.items = lists.items;
    job.start = lists.start;
    job.end = lists.end;
    job.stop = lists.stop;
    job.distance = dist;
    job.setups = setup_.data();
    job.extent = extent_;
    job.resolution = res;
    job.lowEdges = cellEdges_.data();
    job.highEdges = cellEdges_.data() + res + 1;
    job.borderColumns = faceCount_ == 1;  // a spot face's border cells hold the clamped rays
    job.cellMin = cellMin_.data();
    job.nearest = cellNearest_.data();
    job.others = cellOtherMin_.data();
    // The band a face row at a time.
    for (std::uint32_t c = lists.first; c < lists.end;) {
        const std::uint32_t face = c / perFace, row = c % perFace / res, column = c % res;
        const std::uint32_t count = std::min(res - column, lists.end - c);
        job.face = faces_[face];
        job.rowStart = face * perFace + row * res;
        job.y0 = cellEdges_[row];
        job.y1 = cellEdges_[res + 1 + row + 1];
        job.borderRow = faceCount_ == 1 && (row == 0 || row + 1 == res);
        kernels.cellBounds(job, column, count);  // grid/cell_bound_kernel.inl
        c += count;
    }
}

bool LightGrid::locate(const glm::vec3& q, std::uint32_t& face, std::uint32_t& cell) const {
    glm::vec3 fc;
    if (faceCount_ == 6) {
        const float ax = std::fabs(q.x), ay = std::fabs(q.y), az = std::fabs(q.z);
        const std::uint32_t k = (ax >= ay && ax >= az) ? 0 : (ay >= az ? 1 : 2);
        if (!(q[k] != 0.0f)) return false;
        face = 2 * k + (q[k] < 0.0f ? 1 : 0);
        fc = toFace(faces_[face], true, face, q);
    } else {
        face = 0;
        if (!cone_.contains(q)) return false;
        fc = toFace(faces_[0], false, 0, q);
    }
    cell = lightCellCoord(fc.y / fc.z, extent_, resolution_) * resolution_ +
           lightCellCoord(fc.x / fc.z, extent_, resolution_);
    return true;
}

glm::vec3 LightGrid::cellDirection(std::uint32_t face, float fx, float fy) const {
    const LightFace& f = faces_[face];
    const float x = (fx / float(resolution_) * 2.0f - 1.0f) * extent_;
    const float y = (fy / float(resolution_) * 2.0f - 1.0f) * extent_;
    return f.w + x * f.u + y * f.v;
}

std::size_t LightGrid::memoryBytes() const {
    return setup_.capacity() * sizeof(LightTriangle) + rects_.capacity() * sizeof(FaceRect) +
           faceRows_.capacity() * sizeof(FaceRows) + faceMask_.capacity() +
           refCount_.capacity() * sizeof(std::uint32_t) +
           (minDistance_.capacity() + cellMin_.capacity() + cellOtherMin_.capacity() +
            cellEdges_.capacity()) *
               sizeof(float) +
           cellNearest_.capacity() * sizeof(std::uint32_t) + bins_.memoryBytes() +
           order_.memoryBytes();
}

}  // namespace gnomon::detail
