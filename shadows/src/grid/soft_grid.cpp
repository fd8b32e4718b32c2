#include "grid/soft_grid.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "geometry/alpha_sample.h"
#include "geometry/hit_offset.h"
#include "geometry/near_clip.h"
#include "geometry/triangle_setup.h"
#include "grid/soft_face_cells.h"

namespace gnomon::detail {
namespace {

// As for the hard-shadow grid: projected bounds grow by this relative amount so rounding in
// projecting the vertices never leaves out a cell the triangle reaches into.
constexpr float kBoundsGrowth = 1e-5f;
// Depth bounds grow by this much in slice units (and relatively): the traversal maps the ray
// with the same formula, and a triangle must be listed in every slice it reaches into.
constexpr float kSliceGrowth = 1e-4f;

// Boxes of at least this many cells are narrowed to the cells the triangle reaches into
// (grid/soft_face_cells.h); smaller ones are listed whole. Narrowing every box of more than one
// row took the courtyard's soft build from 8 to 16 ms (480x300, 2 threads) for 0.8 fewer tests
// per ray; from 16 cells on, 9.5 ms and 6.8 tests (8.5 unnarrowed).
constexpr std::uint32_t kNarrowedBoxCells = 16;

// Slices are uniform in 1 / w, so the last of a face's n slices spans the depths [w, w (1 + (W
// / wLo - 1) / n)] up to W: the nave of Sponza's soft benchmark (casters starting as far as 47
// wLo) fell into the last of 4 slices, and its cells listed the arcades and the floor all along
// their frusta. The grid takes more slices, doubling, until that ratio is at most
// kLastSliceDepthRatio, up to kMostAdaptedSlices. W is where the farthest-starting caster
// begins, not wHi: one long receiver (the bench's ground quad under the bunny, reaching 20x
// deeper than the bunny) lies in every slice whatever their number, and 16 slices made the
// bench's bunnies 1.3-1.55x slower. Shadow time, 1 thread, runs interleaved: Sponza (480x300)
// 0.85x with 16 slices against 8, and 1.11x with 32 against 16; the courtyard (ratio 6,
// 1920x1200) 1.11x with 8 against 4; the bunny alone (ratio 1.3) within 3% from 4 to 8. A ratio
// of 4 puts the courtyard and the bunnies on the paper's 4 slices and Sponza on 16.
constexpr float kLastSliceDepthRatio = 4.0f;
constexpr std::uint32_t kMostAdaptedSlices = 16;

std::uint32_t adaptedSlices(std::uint32_t fewest, const SoftFace (&faces)[SoftGrid::kFaces]) {
    float deepest = 1.0f;
    for (const SoftFace& f : faces)
        if (f.active) deepest = std::fmax(deepest, f.wStart / f.wLo);
    std::uint32_t n = fewest;
    while (n < kMostAdaptedSlices && 1.0f + (deepest - 1.0f) / float(n) > kLastSliceDepthRatio)
        n = std::min(2 * n, kMostAdaptedSlices);
    return n;
}

// Triangles [chunkBegin(k), chunkBegin(k + 1)) form chunk k: a fixed split (not one per
// worker), so the per-chunk depth bounds reduce to the same values for any worker count.
std::size_t chunkBegin(std::size_t k, std::size_t n) {
    return k * n / BinSort::kChunks;
}

std::uint32_t cellCoord(float x, std::uint32_t res) {
    const float c = (x + 1.0f) * 0.5f * float(res);
    if (!(c > 0.0f)) return 0;
    if (c >= float(res)) return res - 1;
    return std::uint32_t(c);
}

std::uint32_t sliceIndex(float g, std::uint32_t slices) {
    if (!(g > 0.0f)) return 0;
    if (g >= float(slices)) return slices - 1;
    return std::uint32_t(g);
}

// Pluecker edge p -> q from its lexicographically smaller end (see SoftTriangle).
void pluecker(const glm::vec3& p, const glm::vec3& q, glm::vec3& m, glm::vec3& d) {
    const bool pFirst = p.x != q.x ? p.x < q.x : (p.y != q.y ? p.y < q.y : p.z < q.z);
    if (pFirst) {
        d = q - p;
        m = glm::cross(p, d);
    } else {
        const glm::vec3 back = p - q;
        d = -back;
        m = -glm::cross(q, back);
    }
}

}  // namespace

glm::vec3 SoftGrid::toFrame(const glm::vec3& q) const {
    return {glm::dot(light_.u, q), glm::dot(light_.v, q), glm::dot(light_.w, q)};
}

bool SoftGrid::build(const TriangleInput& input, const AreaLight& light, const Box& receivers,
                     std::uint32_t resolution, std::uint32_t slices, TaskScheduler& scheduler,
                     std::uint64_t maxReferences) {
    light_ = light;
    resolution_ = std::clamp<std::uint32_t>(resolution, 1, 4096);
    slices_ = std::clamp<std::uint32_t>(slices, 1, 64);
    // Every sample point is inside the near cube; the margin keeps rounding of the samples
    // (computed from the light's parameters) inside too.
    const float extent = light_.halfExtent();
    nearHalf_ = extent * (1.0f + 1e-3f) + 1e-6f * maxAbs(light_.centre);
    const float nearHalf = nearHalf_;
    const std::uint32_t res = resolution_;
    const glm::vec3 c = light_.centre;

    // Farthest receiver depth along each face: a segment from the light to a receiver never
    // goes deeper than its farther end, so casters beyond it cannot block anything.
    float recvMax[kFaces];
    for (std::uint32_t f = 0; f < kFaces; ++f)
        recvMax[f] = -INFINITY;
    if (!receivers.empty()) {
        for (int k = 0; k < 8; ++k) {
            const glm::vec3 corner((k & 1) ? receivers.max.x : receivers.min.x,
                                   (k & 2) ? receivers.max.y : receivers.min.y,
                                   (k & 4) ? receivers.max.z : receivers.min.z);
            const glm::vec3 L = toFrame(corner - c);
            for (std::uint32_t f = 0; f < kFaces; ++f)
                recvMax[f] = std::fmax(recvMax[f], faceCoords(f, L).z);
        }
        for (float& r : recvMax)
            r = r * (1.0f + 1e-4f) + 1e-4f * extent;
    }

    const std::size_t n = input.count;
    setup_.resize(n);
    boxes_.resize(n * kFaces);
    nearFlag_.resize(n);
    refCount_.resize(n);
    chunks_.resize(BinSort::kChunks);

    // Pass 1: setup, culling, near flag and per-face cell rectangles and depth ranges.
    scheduler.parallelFor(BinSort::kChunks, 1, [&](std::size_t kb, std::size_t ke, std::uint32_t) {
        for (std::size_t k = kb; k < ke; ++k) {
            ChunkBounds& cb = chunks_[k];
            for (std::uint32_t f = 0; f < kFaces; ++f) {
                cb.wMin[f] = INFINITY;
                cb.wMax[f] = -INFINITY;
                cb.wStart[f] = -INFINITY;
            }
            cb.box = Box{};
            for (std::size_t i = chunkBegin(k, n); i < chunkBegin(k + 1, n); ++i) {
                nearFlag_[i] = 0;
                FaceBox* fb = boxes_.data() + i * kFaces;
                for (std::uint32_t f = 0; f < kFaces; ++f)
                    fb[f] = {1, 1, 0, 0, 0, 0, 0.0f, 0.0f};
                const glm::vec3* v = input.positions + 3 * i;
                if (isUnusableTriangle(v[0], v[1], v[2])) continue;
                const glm::vec3 rel[3] = {v[0] - c, v[1] - c, v[2] - c};
                const glm::vec3 normal = glm::cross(rel[1] - rel[0], rel[2] - rel[0]);
                const float det = glm::dot(rel[0], normal);
                if (!isFinite(normal) || !std::isfinite(det)) continue;
                const float scale =
                    std::fmax(maxAbs(rel[0]), std::fmax(maxAbs(rel[1]), maxAbs(rel[2])));
                const float slack = kTestRounding * scale * glm::length(normal);
                // Front-facing from every point of the light: (s - a) . normal > 0 for all s,
                // i.e. -det - support(normal) > 0, with a margin for the rounding of both.
                const bool closed = input.flags && (input.flags[i] & kTriangleClosed) &&
                                    !hasAlpha(input, std::uint32_t(i));
                if (closed && -det - light_.support(normal) >
                                  4.0f * slack + kTestRounding * extent * glm::length(normal))
                    continue;

                const glm::vec3 L[3] = {toFrame(rel[0]), toFrame(rel[1]), toFrame(rel[2])};
                const glm::vec3 lo = glm::min(L[0], glm::min(L[1], L[2]));
                const glm::vec3 hi = glm::max(L[0], glm::max(L[1], L[2]));
                // The near cube, grown by the rounding of the frame transform.
                const float nearTest = nearHalf * (1.0f + 1e-5f) + 1e-6f * scale;
                bool inserted = false;
                if (lo.x <= nearTest && hi.x >= -nearTest && lo.y <= nearTest &&
                    hi.y >= -nearTest && lo.z <= nearTest && hi.z >= -nearTest) {
                    nearFlag_[i] = 1;
                    inserted = true;
                }
                for (std::uint32_t f = 0; f < kFaces; ++f) {
                    const glm::vec3 fc[3] = {faceCoords(f, L[0]), faceCoords(f, L[1]),
                                             faceCoords(f, L[2])};
                    const ClippedPolygon poly = clipToNear(fc, nearHalf);
                    if (poly.count == 0) continue;
                    float minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY;
                    float wMin = INFINITY, wMax = -INFINITY;
                    for (std::uint32_t j = 0; j < poly.count; ++j) {
                        const glm::vec3& p = poly.v[j];
                        const float x = p.x / p.z, y = p.y / p.z;
                        minX = std::fmin(minX, x);
                        maxX = std::fmax(maxX, x);
                        minY = std::fmin(minY, y);
                        maxY = std::fmax(maxY, y);
                        wMin = std::fmin(wMin, p.z);
                        wMax = std::fmax(wMax, p.z);
                    }
                    if (wMin > recvMax[f]) continue;
                    minX -= kBoundsGrowth * (1.0f + std::fabs(minX));
                    minY -= kBoundsGrowth * (1.0f + std::fabs(minY));
                    maxX += kBoundsGrowth * (1.0f + std::fabs(maxX));
                    maxY += kBoundsGrowth * (1.0f + std::fabs(maxY));
                    if (maxX < -1.0f || maxY < -1.0f || minX > 1.0f || minY > 1.0f) continue;
                    wMax = std::fmin(wMax, recvMax[f]);
                    fb[f] = {std::uint16_t(cellCoord(minX, res)),
                             std::uint16_t(cellCoord(minY, res)),
                             std::uint16_t(cellCoord(maxX, res)),
                             std::uint16_t(cellCoord(maxY, res)),
                             0,
                             0,
                             wMin,
                             wMax};
                    cb.wMin[f] = std::fmin(cb.wMin[f], wMin);
                    cb.wStart[f] = std::fmax(cb.wStart[f], wMin);
                    cb.wMax[f] = std::fmax(cb.wMax[f], wMax);
                    inserted = true;
                }
                if (!inserted) continue;
                cb.box.extend(v[0]);
                cb.box.extend(v[1]);
                cb.box.extend(v[2]);
                SoftTriangle& t = setup_[i];
                t.normal = normal;
                t.det = det;
                t.slack = slack;
                pluecker(rel[1], rel[2], t.m[0], t.d[0]);
                pluecker(rel[2], rel[0], t.m[1], t.d[1]);
                pluecker(rel[0], rel[1], t.m[2], t.d[2]);
            }
        }
    });

    // Per-face depth range (min and max do not depend on the order of reduction).
    casterBox_ = Box{};
    for (std::uint32_t f = 0; f < kFaces; ++f) {
        float lo = INFINITY, hi = -INFINITY, start = -INFINITY;
        for (const ChunkBounds& cb : chunks_) {
            lo = std::fmin(lo, cb.wMin[f]);
            hi = std::fmax(hi, cb.wMax[f]);
            start = std::fmax(start, cb.wStart[f]);
        }
        SoftFace& face = faces_[f];
        face.active = lo <= hi;
        if (!face.active) {
            face = SoftFace{};
            continue;
        }
        lo = std::fmax(lo, nearHalf);
        hi = std::fmax(hi, lo * (1.0f + 1e-4f));
        face.wLo = lo;
        face.wHi = hi;
        face.wStart = std::clamp(start, lo, hi);
        face.invLo = 1.0f / lo;
    }
    for (const ChunkBounds& cb : chunks_)
        casterBox_.extend(cb.box);
    const std::uint32_t fewest = slices_;
    if (binInSlices(input, adaptedSlices(fewest, faces_), maxReferences, scheduler)) return true;
    // Over the budget with the slices added for depth: the grid the caller asked for, if that
    // fits, rather than no grid.
    return slices_ != fewest && binInSlices(input, fewest, maxReferences, scheduler);
}

bool SoftGrid::binInSlices(const TriangleInput& input, std::uint32_t slices,
                           std::uint64_t maxReferences, TaskScheduler& scheduler) {
    slices_ = slices;
    for (SoftFace& face : faces_)
        if (face.active) face.zScale = float(slices_) / (1.0f / face.wLo - 1.0f / face.wHi);
    const std::size_t n = input.count;
    const std::uint32_t res = resolution_;
    const float nearHalf = nearHalf_;
    const glm::vec3 c = light_.centre;

    // Pass 2: slice ranges and reference counts.
    const std::uint32_t sl = slices_;
    scheduler.parallelFor(n, 1024, [&](std::size_t b, std::size_t e, std::uint32_t) {
        for (std::size_t i = b; i < e; ++i) {
            std::uint32_t refs = 0;
            FaceBox* fb = boxes_.data() + i * kFaces;
            for (std::uint32_t f = 0; f < kFaces; ++f) {
                FaceBox& r = fb[f];
                if (r.x0 > r.x1) continue;
                const SoftFace& face = faces_[f];
                const float g0 = (face.invLo - 1.0f / r.wMin) * face.zScale;
                const float g1 = (face.invLo - 1.0f / std::fmin(r.wMax, face.wHi)) * face.zScale;
                r.z0 = std::uint8_t(sliceIndex(g0 - kSliceGrowth * (1.0f + g0), sl));
                r.z1 = std::uint8_t(sliceIndex(g1 + kSliceGrowth * (1.0f + g1), sl));
                refs += (r.x1 - r.x0 + 1u) * (r.y1 - r.y0 + 1u) * (r.z1 - r.z0 + 1u);
            }
            refCount_[i] = refs;
        }
    });

    // refCount_ counts the boxes, a bound on the narrowed rows (grid/soft_face_cells.h), which
    // are recomputed from the vertices each time the sort asks: storing them per slice would
    // take up to 64 boxes per face and triangle.
    auto cells = [&](std::size_t i, auto&& sink) {
        const FaceBox* fb = boxes_.data() + i * kFaces;
        glm::vec3 L[3];
        bool framed = false;
        for (std::uint32_t f = 0; f < kFaces; ++f) {
            const FaceBox& r = fb[f];
            if (r.x0 > r.x1) continue;
            const std::uint32_t boxCells =
                (r.x1 - r.x0 + 1u) * (r.y1 - r.y0 + 1u) * (r.z1 - r.z0 + 1u);
            if (boxCells < kNarrowedBoxCells || (r.y0 == r.y1 && r.z0 == r.z1)) {
                for (std::uint32_t z = r.z0; z <= r.z1; ++z)
                    for (std::uint32_t y = r.y0; y <= r.y1; ++y)
                        sink(cellIndex(f, r.x0, y, z), r.x1 - r.x0 + 1u);
                continue;
            }
            if (!framed) {
                const glm::vec3* v = input.positions + 3 * i;
                for (int j = 0; j < 3; ++j)
                    L[j] = toFrame(v[j] - c);
                framed = true;
            }
            const glm::vec3 fc[3] = {faceCoords(f, L[0]), faceCoords(f, L[1]), faceCoords(f, L[2])};
            const SoftFace& face = faces_[f];
            softFaceCells(clipToNear(fc, nearHalf), {face.invLo, face.zScale, sl},
                          {r.x0, r.y0, r.x1, r.y1, r.z0, r.z1}, res, kBoundsGrowth,
                          [&](std::uint32_t z, std::uint32_t y, std::uint32_t x0,
                              std::uint32_t x1) { sink(cellIndex(f, x0, y, z), x1 - x0 + 1u); });
        }
    };
    const bool fits =
        bins_.build(refCount_, kFaces * cellsPerFace(), maxReferences, scheduler, cells);
    if (!fits) return false;

    const std::uint32_t cellCount = kFaces * cellsPerFace();
    occupied_.resize((std::size_t(cellCount) + 63) / 64);
    scheduler.parallelFor(occupied_.size(), 256, [&](std::size_t b, std::size_t e, std::uint32_t) {
        for (std::size_t w = b; w < e; ++w) {
            std::uint64_t bits = 0;
            const std::uint32_t first = std::uint32_t(w * 64);
            const std::uint32_t count = std::min<std::uint32_t>(64, cellCount - first);
            for (std::uint32_t k = 0; k < count; ++k)
                bits |= std::uint64_t(!bins_.cell(first + k).empty()) << k;
            occupied_[w] = bits;
        }
    });

    // The near list and the count of inserted triangles, in id order.
    near_.clear();
    inserted_ = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (nearFlag_[i]) near_.push_back(std::uint32_t(i));
        inserted_ += (nearFlag_[i] || refCount_[i] != 0) ? 1 : 0;
    }
    return true;
}

std::uint64_t SoftGrid::activeCells() const {
    std::uint64_t cells = 0;
    for (const SoftFace& f : faces_)
        cells += f.active ? cellsPerFace() : 0;
    return cells;
}

std::size_t SoftGrid::memoryBytes() const {
    return setup_.capacity() * sizeof(SoftTriangle) + boxes_.capacity() * sizeof(FaceBox) +
           nearFlag_.capacity() + refCount_.capacity() * sizeof(std::uint32_t) +
           chunks_.capacity() * sizeof(ChunkBounds) + near_.capacity() * sizeof(std::uint32_t) +
           occupied_.capacity() * sizeof(std::uint64_t) + bins_.memoryBytes();
}

}  // namespace gnomon::detail
