#include "grid/eye_grid.h"

#include <algorithm>
#include <cmath>

#include "geometry/min_num.h"
#include "geometry/near_clip.h"
#include "geometry/triangle_setup.h"

namespace gnomon::detail {
namespace {

constexpr std::size_t kSetupGrain = 512;

// Near plane for bounds only, relative to the triangle's size as seen from the eye: the part
// of a triangle nearer than this is not binned (a hit there would be within ~1e-6 of the
// triangle's own extent from the eye). The hit test itself uses the unclipped edges.
constexpr float kRelativeNear = 1e-6f;

// Pixel rectangle grown by this many pixels so that rounding in the projection of the vertices
// can never leave out a pixel centre the edge functions accept.
constexpr int kPixelMargin = 1;

int clampPixel(float p, int limit) {
    if (!(p > 0.0f)) return 0;  // also maps NaN to 0
    if (p >= float(limit)) return limit;
    return int(p);
}

// Sets up one triangle; returns false when it cannot be seen (culled, behind the eye, edge-on,
// outside the screen) and sets `unusable` for non-finite or zero-area input.
bool setupTriangle(const glm::vec3* v, bool closed, const EyeView& view, EyeTriangle& out,
                   bool& unusable) {
    unusable = isUnusableTriangle(v[0], v[1], v[2]);
    if (unusable) return false;
    const glm::vec3 a = v[0] - view.eye, b = v[1] - view.eye, c = v[2] - view.eye;
    const EdgeSetup s = edgeSetup(a, b, c);
    // det < 0: counter-clockwise as seen from the eye, i.e. front-facing.
    if (!(s.det != 0.0f) || !std::isfinite(s.det)) return false;
    const bool backFacing = s.det > 0.0f;
    if (closed && backFacing) return false;  // back-face culling of closed meshes
    const float sign = backFacing ? 1.0f : -1.0f;

    // Camera-space vertices for the bounds: (right, up, forward) coordinates.
    glm::vec3 cam[3];
    const glm::vec3* rel[3] = {&a, &b, &c};
    float scale = 0.0f;
    for (int i = 0; i < 3; ++i) {
        cam[i] = {glm::dot(*rel[i], view.right), glm::dot(*rel[i], view.up),
                  glm::dot(*rel[i], view.forward)};
        scale = std::fmax(scale, maxAbs(cam[i]));
    }
    const ClippedPolygon poly = clipToNear(cam, kRelativeNear * scale);
    if (poly.count == 0) return false;
    float minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY;
    const float inv = 1.0f / view.pixelSize;
    for (std::uint32_t i = 0; i < poly.count; ++i) {
        const float px = view.halfWidth + poly.v[i].x / poly.v[i].z * inv;
        const float py = view.halfHeight - poly.v[i].y / poly.v[i].z * inv;
        minX = minNum(minX, px);
        maxX = maxNum(maxX, px);
        minY = minNum(minY, py);
        maxY = maxNum(maxY, py);
    }
    // Pixel x is covered when its centre x + 0.5 lies in [minX, maxX].
    const int w = int(view.width), h = int(view.height);
    if (maxX < 0.0f || maxY < 0.0f || minX > float(w) || minY > float(h)) return false;
    out.x0 = std::max(0, clampPixel(std::floor(minX - 0.5f), w) - kPixelMargin);
    out.y0 = std::max(0, clampPixel(std::floor(minY - 0.5f), h) - kPixelMargin);
    out.x1 = std::min(w - 1, clampPixel(std::floor(maxX - 0.5f), w) + kPixelMargin);
    out.y1 = std::min(h - 1, clampPixel(std::floor(maxY - 0.5f), h) + kPixelMargin);
    if (out.x0 > out.x1 || out.y0 > out.y1) return false;

    // e_i(px, py) = E_i . direction(px, py), expanded so the per-pixel work is two multiply-adds.
    for (int i = 0; i < 4; ++i) {
        const glm::vec3 e = sign * (i < 3 ? s.n[i] : s.normal);
        out.cx[i] = view.pixelSize * glm::dot(e, view.right);
        out.cy[i] = -view.pixelSize * glm::dot(e, view.up);
        out.c0[i] =
            glm::dot(e, view.forward) - view.halfWidth * out.cx[i] - view.halfHeight * out.cy[i];
    }
    out.det = std::fabs(s.det);
    // Turned towards the eye: det < 0 means the normal already faces it (front face).
    out.normal = glm::normalize(backFacing ? -s.normal : s.normal);
    return true;
}

}  // namespace

bool EyeGrid::build(const TriangleInput& input, const EyeView& view, std::uint32_t tileSize,
                    TaskScheduler& scheduler, std::uint64_t maxReferences) {
    tileSize_ = std::max<std::uint32_t>(1, tileSize);
    tilesX_ = (view.width + tileSize_ - 1) / tileSize_;
    tilesY_ = (view.height + tileSize_ - 1) / tileSize_;
    const std::size_t n = input.count;
    setup_.resize(n);
    refCount_.resize(n);
    workerSkipped_.assign(scheduler.workerCount(), 0);

    scheduler.parallelFor(n, kSetupGrain, [&](std::size_t b, std::size_t e, std::uint32_t worker) {
        std::uint64_t skipped = 0;
        for (std::size_t i = b; i < e; ++i) {
            const bool closed = input.flags && (input.flags[i] & kTriangleClosed);
            bool unusable = false;
            EyeTriangle& t = setup_[i];
            if (setupTriangle(input.positions + 3 * i, closed, view, t, unusable)) {
                const std::uint32_t tx0 = std::uint32_t(t.x0) / tileSize_;
                const std::uint32_t tx1 = std::uint32_t(t.x1) / tileSize_;
                const std::uint32_t ty0 = std::uint32_t(t.y0) / tileSize_;
                const std::uint32_t ty1 = std::uint32_t(t.y1) / tileSize_;
                refCount_[i] = (tx1 - tx0 + 1) * (ty1 - ty0 + 1);
            } else {
                refCount_[i] = 0;
            }
            skipped += unusable;
        }
        workerSkipped_[worker] += skipped;
    });
    skipped_ = 0;
    for (std::uint64_t s : workerSkipped_)
        skipped_ += s;

    return bins_.build(refCount_, tilesX_ * tilesY_, maxReferences, scheduler,
                       [&](std::size_t i, auto&& sink) {
                           const EyeTriangle& t = setup_[i];
                           const std::uint32_t tx0 = std::uint32_t(t.x0) / tileSize_;
                           const std::uint32_t tx1 = std::uint32_t(t.x1) / tileSize_;
                           for (std::uint32_t ty = std::uint32_t(t.y0) / tileSize_;
                                ty <= std::uint32_t(t.y1) / tileSize_; ++ty)
                               sink(ty * tilesX_ + tx0, tx1 - tx0 + 1);
                       });
}

std::size_t EyeGrid::memoryBytes() const {
    return setup_.capacity() * sizeof(EyeTriangle) + refCount_.capacity() * sizeof(std::uint32_t) +
           workerSkipped_.capacity() * sizeof(std::uint64_t) + bins_.memoryBytes();
}

}  // namespace gnomon::detail
