#pragma once
// Packets of soft-shadow rays through an area light's 3D perspective grid (paper 5.3: packets
// of the rays of one hit point, so they are as coherent as the light allows; a slice-based
// packet traversal, Wald et al. 2006). Every ray of a packet runs from a point on the light to
// the same (offset) shading point. Per face of the cube, each ray is clipped to the face's
// region and mapped into the face's perspective space, where it is a line. The packet walks the
// face slice by slice; in each slice every unblocked ray steps through exactly the cells its
// line crosses (a 2D DDA; through a corner, both neighbours too, so rounding loses none). A
// cell's triangles are tested against all unblocked rays of the packet at once, and mailboxes
// (small, direct-mapped) make sure each cell is scanned and each triangle tested once per
// packet, i.e. once per ray. The walk stops when every ray is blocked.
//
// The union of the rays' rectangles per slice (Wald's slice traversal for eye-ray packets) was
// measured first: near the light, rays from different points of it are far apart in
// perspective space (a 1 m light seen from 0.5 m spans the whole face), and the union visited
// 71 cells per ray where the rays themselves cross 8 (courtyard, 1 m rect light).

#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

#include "gnomon/triangle_input.h"
#include "grid/regular_grid_count.h"
#include "grid/soft_grid.h"

namespace gnomon::detail {

/// Per-worker state of the soft-shadow kernel and its share of the frame's counters.
struct SoftScratch {
    struct MailSlot {
        std::uint32_t id = 0xffffffffu, stamp = 0;
    };
    static constexpr std::uint32_t kMailSlots = 256;  ///< triangles; a power of two
    static constexpr std::uint32_t kCellSlots = 64;   ///< cells; a power of two
    MailSlot mailbox[kMailSlots];
    MailSlot cellbox[kCellSlots];  ///< cells already scanned by this packet
    std::uint32_t stamp = 0;

    std::uint64_t rays = 0;              ///< rays traced
    std::uint64_t cellVisits = 0;        ///< cells their segments cross (Table 5 measure)
    std::uint64_t steps = 0;             ///< cells the rays stepped through (early exit)
    std::uint64_t tests = 0;             ///< ray-triangle tests
    std::uint64_t regularCells = 0;      ///< cells crossed in the regular grid (measurement)
    std::uint64_t regularFaceCells = 0;  ///< the same in the one-face regular grid

    /// A fresh mailbox for the next packet (stamps wrap after 2^32 packets: then clear).
    std::uint32_t nextStamp() {
        if (++stamp == 0) {
            for (MailSlot& m : mailbox)
                m = MailSlot{};
            for (MailSlot& m : cellbox)
                m = MailSlot{};
            stamp = 1;
        }
        return stamp;
    }
    void resetCounters() {
        rays = cellVisits = steps = tests = regularCells = regularFaceCells = 0;
    }
};

/// The rays of one shading point, relative to the light's centre, in world axes (s, o) and in
/// the light's frame (sL, oL).
struct SoftPacket {
    static constexpr std::uint32_t kWidth = 4;  ///< paper 5.3: four rays of one pixel
    std::uint32_t count = 0;
    glm::vec3 o{0.0f}, oL{0.0f};
    glm::vec3 s[kWidth], sL[kWidth];
    // The rays as four lanes for the triangle test (simd/simd_width.h): samples s, directions
    // o - s and Pluecker moments s x o, component by component.
    alignas(16) float sx[kWidth], sy[kWidth], sz[kWidth];
    alignas(16) float dx[kWidth], dy[kWidth], dz[kWidth];
    alignas(16) float mx[kWidth], my[kWidth], mz[kWidth];
    /// Lane masks: -1 blocked (or a lane past `count`), 0 still open.
    alignas(16) std::int32_t occluded[kWidth];
    /// Where a blocked ray was blocked: the fraction of the way from its sample to o.
    float blockedAt[kWidth];
    /// The triangle that blocked it.
    std::uint32_t blocker[kWidth];

    void add(const glm::vec3& sample, const glm::vec3& sampleL);
};

/// Any-hit for every ray of the packet against the grid's triangles other than `exclude`
/// (alpha-masked triangles are holes where their mask says so); sets occluded[]. The triangles
/// `testFirst`, which must be listed in the grid (in a cell or on the near list: only those have
/// a setup), are tested before the walk: the blockers of the previous pixel, which block most
/// rays of the next one in an umbra. With `regular` (and `regularFace`), also counts the rays'
/// cells in those grids.
void traceSoftPacket(const SoftGrid& grid, const TriangleInput& triangles, std::uint32_t exclude,
                     SoftPacket& packet, SoftScratch& scratch, const RegularGridCount* regular,
                     const RegularGridCount* regularFace = nullptr,
                     std::span<const std::uint32_t> testFirst = {});

}  // namespace gnomon::detail
