#pragma once
// The soft-shadow grid of one area light (paper 5.3): a 3D perspective grid with its centre of
// projection at the light's centre. Both faces of an area light emit, so the grid is a cube of
// six faces in the light's frame (like a point light's, paper 3: a cubemap-like arrangement
// covers all of space); each face is res x res cells in (u / w, v / w) and `slices` cells in
// depth, spaced uniformly in 1 / w between the nearest and farthest casters of that face
// (perspective spacing: in (u / w, v / w, 1 / w) a world line is a line, so rays are traversed
// with a regular-grid slice traversal there, paper 3-4).
//
// Every point of the light lies inside the cube of half-size nearHalf() around the centre (the
// near region). The faces hold the parts of the triangles outside it (clipped to the near
// plane w >= nearHalf, paper 4); triangles that reach into it are also on the near list, which
// every ray tests. A triangle is listed in the cells of each slice that its part between the
// slice's depths reaches into, row by row (grid/soft_face_cells.h), not in its bounding box
// over every slice it spans. Closed meshes leave out the triangles that every point of the light
// sees from the front (front-face culling generalised to an area, paper 5.3); two-sided and
// alpha-tested triangles are kept.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/area_light.h"
#include "gnomon/task_scheduler.h"
#include "gnomon/triangle_input.h"
#include "grid/bin_sort.h"
#include "grid/receiver_bounds.h"

namespace gnomon::detail {

/// An inserted triangle, relative to the light's centre, for segments between two arbitrary
/// points s and o. The segment crosses the plane iff normal . s - det and normal . o - det have
/// opposite signs; its line passes through the triangle iff the three Pluecker sides
/// side_i = (o - s) . m[i] + d[i] . (s x o) share a sign (edge i is the one opposite vertex i;
/// the sides are proportional to the crossing's barycentrics). Each edge is stored from its
/// lexicographically smaller end, so two triangles sharing an edge hold exactly negated (or
/// equal) moments and directions: the inclusive test leaves no crack between them.
struct SoftTriangle {
    glm::vec3 normal;  ///< (b - a) x (c - a), the CCW front
    float det;         ///< a . normal
    /// Bound of the rounding of normal . o - det on the triangle's side (geometry/hit_offset.h):
    /// a plane that close to the shading point is ignored (the shading point's offset covers
    /// the query's side).
    float slack;
    glm::vec3 m[3];  ///< Pluecker moment p x q of edge i
    glm::vec3 d[3];  ///< Pluecker direction q - p of edge i
};

/// One face of the cube: face f looks along +-axis (f / 2) of the light frame, with face
/// coordinates (u, v, w) = (L[(k + 1) % 3], L[(k + 2) % 3], +-L[k]) of a light-frame vector L.
struct SoftFace {
    bool active = false;  ///< holds at least one triangle
    float wLo = 1.0f;     ///< nearest caster depth (>= nearHalf)
    float wHi = 1.0f;     ///< farthest useful depth (casters beyond every receiver are dropped)
    float wStart = 1.0f;  ///< depth where the farthest-starting caster begins (<= wHi)
    float invLo = 1.0f;   ///< 1 / wLo
    float zScale = 1.0f;  ///< slices / (1 / wLo - 1 / wHi): slice coordinate = (invLo - 1/w) zScale
};

class SoftGrid {
public:
    static constexpr std::uint32_t kFaces = 6;

    /// Rebuilds the grid of `light` (hasArea) over the frame's triangles. Casters farther along
    /// a face than every receiver in `receivers` are left out. `resolution` in [1, 4096] cells
    /// per face edge; `slices` in [1, 64] is the fewest depth slices: a light whose casters
    /// begin far deeper than its nearest one (SoftFace::wStart over wLo) gets more, up to 16,
    /// read back by slices().
    /// Returns false, leaving a grid that must not be queried, when its references would
    /// exceed `maxReferences`.
    bool build(const TriangleInput& triangles, const AreaLight& light, const Box& receivers,
               std::uint32_t resolution, std::uint32_t slices, TaskScheduler& scheduler,
               std::uint64_t maxReferences = BinSort::kMaxReferences);

    const AreaLight& light() const { return light_; }
    float nearHalf() const { return nearHalf_; }
    std::uint32_t resolution() const { return resolution_; }
    std::uint32_t slices() const { return slices_; }
    std::uint32_t cellsPerFace() const { return resolution_ * resolution_ * slices_; }
    const SoftFace& face(std::uint32_t f) const { return faces_[f]; }

    /// Light-frame coordinates of a centre-relative vector.
    glm::vec3 toFrame(const glm::vec3& q) const;
    /// Face coordinates (u, v, w) of light-frame coordinates L.
    static glm::vec3 faceCoords(std::uint32_t f, const glm::vec3& L) {
        const std::uint32_t k = f / 2;
        return {L[(k + 1) % 3], L[(k + 2) % 3], (f & 1) ? -L[k] : L[k]};
    }
    /// Index of cell (x, y, z) of face f.
    std::uint32_t cellIndex(std::uint32_t f, std::uint32_t x, std::uint32_t y,
                            std::uint32_t z) const {
        return f * cellsPerFace() + (z * resolution_ + y) * resolution_ + x;
    }

    std::span<const std::uint32_t> cellTriangles(std::uint32_t cell) const {
        return bins_.cell(cell);
    }
    /// Whether the cell lists any triangle. One bit per cell: rays step through empty cells
    /// mostly (88% of Sponza's steps, 94% of the courtyard's), and the bits of Sponza's 1.9M
    /// cells fit in L2 where their list starts take 7.7 MB.
    bool cellOccupied(std::uint32_t cell) const {
        return (occupied_[cell >> 6] >> (cell & 63u)) & 1u;
    }
    /// Triangles that reach into the near region, ascending id.
    std::span<const std::uint32_t> nearTriangles() const { return near_; }
    /// Setup of a source triangle; valid only for triangles listed in a cell or the near list.
    const SoftTriangle& triangle(std::uint32_t id) const { return setup_[id]; }

    /// Triangles inserted (in any cell or the near list) and their world-space bounds (for the
    /// regular-grid measurement of the same casters).
    std::uint64_t insertedTriangles() const { return inserted_; }
    const Box& casterBox() const { return casterBox_; }
    /// Cells of the faces that hold at least one triangle.
    std::uint64_t activeCells() const;
    std::uint64_t references() const { return bins_.references() + near_.size(); }
    std::size_t memoryBytes() const;

private:
    // Pass 2 and the sort at `slices` depth slices; false when over maxReferences.
    bool binInSlices(const TriangleInput& triangles, std::uint32_t slices,
                     std::uint64_t maxReferences, TaskScheduler& scheduler);

    // Per triangle and face: the cell box (x0 > x1 when the face is not touched) and the depth
    // range of the part beyond the near plane.
    struct FaceBox {
        std::uint16_t x0, y0, x1, y1;
        std::uint8_t z0, z1;
        float wMin, wMax;
    };
    struct ChunkBounds {
        float wMin[kFaces], wMax[kFaces], wStart[kFaces];
        Box box;
    };

    AreaLight light_;
    float nearHalf_ = 0.0f;
    std::uint32_t resolution_ = 0, slices_ = 0;
    SoftFace faces_[kFaces];
    std::vector<SoftTriangle> setup_;  // indexed by source triangle id
    std::vector<FaceBox> boxes_;       // kFaces per source triangle
    std::vector<std::uint8_t> nearFlag_;
    std::vector<std::uint32_t> refCount_;
    std::vector<ChunkBounds> chunks_;
    std::vector<std::uint32_t> near_;
    std::vector<std::uint64_t> occupied_;  // bit c % 64 of word c / 64: cell c lists a triangle
    std::uint64_t inserted_ = 0;
    Box casterBox_;
    BinSort bins_;
};

}  // namespace gnomon::detail
