#include "frame/hybrid_surface.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>

namespace gnomon::detail {
namespace {

constexpr std::size_t kRowGrain = 4;
// As grid/receiver_bounds.cpp: the box grows by this much relative to its size and to the
// coordinates' magnitude, far above the offset's rounding terms of hit_offset.h (4 u of the
// point, 32 u of the box for a directional light), so every offset shadow-ray start lies
// inside; the points' own error bound is added on top.
constexpr float kGrowth = 1e-4f;

// The tangent along one image axis: towards whichever neighbour (next or previous) is a surface
// with the smaller depth jump, so that at a depth discontinuity the pixel's own side is used;
// ties take the next one. False when neither neighbour is a surface.
bool tangent(const DepthPoint& c, bool hasNext, const DepthPoint& next, bool hasPrev,
             const DepthPoint& prev, glm::vec3& t) {
    if (hasNext &&
        (!hasPrev || std::fabs(next.depth - c.depth) <= std::fabs(c.depth - prev.depth))) {
        t = next.point - c.point;
        return true;
    }
    if (hasPrev) {
        t = c.point - prev.point;
        return true;
    }
    return false;
}

// The normal of the depth neighbourhood, turned towards the eye; facing the eye when the
// pixel has no surface neighbour along an axis (a one-pixel sliver).
glm::vec3 derivedNormal(const HybridPixels& pixels, const EyeView& view, std::uint32_t x,
                        std::uint32_t y, const DepthPoint& c) {
    DepthPoint n[4];
    const bool right = x + 1 < view.width && pixels.sample(x + 1, y, n[0]) == DepthKind::kSurface;
    const bool left = x > 0 && pixels.sample(x - 1, y, n[1]) == DepthKind::kSurface;
    const bool down = y + 1 < view.height && pixels.sample(x, y + 1, n[2]) == DepthKind::kSurface;
    const bool up = y > 0 && pixels.sample(x, y - 1, n[3]) == DepthKind::kSurface;
    const glm::vec3 toPoint = c.point - view.eye;
    glm::vec3 tx, ty;
    if (tangent(c, right, n[0], left, n[1], tx) && tangent(c, down, n[2], up, n[3], ty)) {
        glm::vec3 normal = glm::cross(tx, ty);
        const float length = glm::length(normal);
        if (length > 0.0f && std::isfinite(length)) {
            normal /= length;
            return glm::dot(normal, toPoint) > 0.0f ? -normal : normal;
        }
    }
    return -glm::normalize(toPoint);
}

}  // namespace

const char* HybridPixels::setup(const HybridInput& input, const EyeView& view) {
    width_ = view.width;
    height_ = view.height;
    eye_ = view.eye;
    depth_ = input.depth.pixels;
    normals_ = input.normals;
    depthStride_ = depth_.pixelStride ? depth_.pixelStride : sizeof(float);
    normalStride_ = normals_.pixelStride ? normals_.pixelStride : 3 * sizeof(float);
    if (!depth_.data) return "depth.pixels.data is null";
    if (depth_.pixelStride != 0 && depth_.pixelStride < sizeof(float))
        return "depth.pixels.pixelStride is smaller than a float";
    if (depth_.rowStride != 0 && depth_.rowStride < std::size_t(width_) * depthStride_)
        return "depth.pixels.rowStride is smaller than a row (width * pixelStride)";
    if (normals_.data && normals_.pixelStride != 0 && normals_.pixelStride < 3 * sizeof(float))
        return "normals.pixelStride is smaller than three floats";
    if (normals_.data && normals_.rowStride != 0 &&
        normals_.rowStride < std::size_t(width_) * normalStride_)
        return "normals.rowStride is smaller than a row (width * pixelStride)";
    if (!unproject_.setup(view, input.depth))
        return "depth.nearPlane and depth.farPlane must be finite with 0 < nearPlane < farPlane";
    return "";
}

const std::byte* HybridPixels::address(const PixelView& v, std::size_t pixelStride, std::uint32_t x,
                                       std::uint32_t y) const {
    const std::size_t rowStride = v.rowStride ? v.rowStride : std::size_t(width_) * pixelStride;
    const std::size_t row = v.bottomRowFirst ? height_ - 1 - y : y;
    return static_cast<const std::byte*>(v.data) + row * rowStride + x * pixelStride;
}

DepthKind HybridPixels::sample(std::uint32_t x, std::uint32_t y, DepthPoint& out) const {
    float z;
    std::memcpy(&z, address(depth_, depthStride_, x, y), sizeof z);
    return unproject_.decode(z, float(x) + 0.5f, float(y) + 0.5f, out);
}

bool HybridPixels::normal(std::uint32_t x, std::uint32_t y, const glm::vec3& point,
                          glm::vec3& n) const {
    if (!normals_.data) return false;
    float v[3];
    std::memcpy(v, address(normals_, normalStride_, x, y), sizeof v);
    n = glm::vec3(v[0], v[1], v[2]);
    const float length = glm::length(n);
    if (!(length > 0.0f) || !std::isfinite(length)) return false;
    n /= length;
    if (glm::dot(n, point - eye_) > 0.0f) n = -n;
    return true;
}

Box hybridReceivers(const HybridPixels& pixels, const EyeView& view, TaskScheduler& scheduler,
                    std::vector<HybridTally>& tallies) {
    const std::uint32_t workers = std::max<std::uint32_t>(1, scheduler.workerCount());
    if (tallies.size() < workers) tallies.resize(workers);
    for (HybridTally& t : tallies)
        t = HybridTally{};
    scheduler.parallelFor(
        view.height, kRowGrain, [&](std::size_t b, std::size_t e, std::uint32_t worker) {
            HybridTally& t = tallies[worker];
            DepthPoint p;
            for (std::size_t y = b; y < e; ++y) {
                for (std::uint32_t x = 0; x < view.width; ++x) {
                    const DepthKind k = pixels.sample(x, std::uint32_t(y), p);
                    if (k == DepthKind::kInvalid) ++t.invalid;
                    if (k != DepthKind::kSurface) continue;
                    t.box.extend(p.point);
                    t.maxError = std::fmax(t.maxError, p.error.x + p.error.y + p.error.z);
                }
            }
        });
    Box box;
    float maxError = 0.0f;
    for (const HybridTally& t : tallies) {
        box.extend(t.box);
        maxError = std::fmax(maxError, t.maxError);
    }
    if (box.empty()) return box;
    const glm::vec3 grow =
        maxError + kGrowth * (box.max - box.min + glm::max(glm::abs(box.min), glm::abs(box.max)) +
                              glm::abs(view.eye));
    box.min -= grow;
    box.max += grow;
    return box;
}

void readHybridTile(const HybridPixels& pixels, const EyeView& view, const TileRect& rect,
                    TileScratch& s, HybridTally& tally) {
    const std::uint32_t stride = s.stride;
    DepthPoint c;
    for (std::uint32_t y = rect.y0; y < rect.y1; ++y) {
        for (std::uint32_t x = rect.x0; x < rect.x1; ++x) {
            const std::uint32_t p = (y - rect.y0) * stride + (x - rect.x0);
            if (pixels.sample(x, y, c) != DepthKind::kSurface) {
                s.tri[p] = kNoTriangle;
                continue;
            }
            glm::vec3 n;
            if (!pixels.normal(x, y, c.point, n)) {
                tally.badNormals += pixels.hasNormals();
                n = derivedNormal(pixels, view, x, y, c);
            }
            s.tri[p] = kUnknownTriangle;
            s.setSurface(p, c.point, n, DepthUnprojector::planeError(c, n));
        }
    }
}

}  // namespace gnomon::detail
