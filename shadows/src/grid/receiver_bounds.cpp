#include "grid/receiver_bounds.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "geometry/frustum_clip.h"
#include "geometry/triangle_setup.h"

namespace gnomon::detail {
namespace {
constexpr std::size_t kGrain = 1024;
// The clip runs in float on camera-relative coordinates; the box grows by this much relative
// to its size and to the coordinates' magnitude, far above the clip's rounding (a few ulps),
// so no hit point computed from barycentrics can fall outside it.
constexpr float kGrowth = 1e-4f;
}  // namespace

void Box::extend(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
}
void Box::extend(const Box& b) {
    if (b.empty()) return;
    extend(b.min);
    extend(b.max);
}

void ReceiverBounds::build(const TriangleInput& input, const EyeGrid& eyeGrid, const EyeView& view,
                           TaskScheduler& scheduler) {
    perWorker_.assign(std::max<std::uint32_t>(1, scheduler.workerCount()), Box{});
    // The frustum of pixel centres lies inside the image-plane rectangle.
    const float tanX = view.halfWidth * view.pixelSize, tanY = view.halfHeight * view.pixelSize;
    scheduler.parallelFor(input.count, kGrain, [&](std::size_t b, std::size_t e, std::uint32_t w) {
        Box box;
        for (std::size_t i = b; i < e; ++i) {
            if (!eyeGrid.listed(std::uint32_t(i))) continue;
            const glm::vec3* v = input.positions + 3 * i;
            glm::vec3 cam[3];
            float scale = 0.0f;
            for (int k = 0; k < 3; ++k) {
                const glm::vec3 r = v[k] - view.eye;
                cam[k] = {glm::dot(r, view.right), glm::dot(r, view.up), glm::dot(r, view.forward)};
                scale = std::fmax(scale, maxAbs(cam[k]));
            }
            // The eye grid bins only what lies beyond 1e-6 of the triangle's own size; hits
            // nearer than that are not traced either.
            const float near = 1e-6f * scale;
            bool inside = true;
            for (int k = 0; k < 3; ++k)
                inside = inside && std::fabs(cam[k].x) <= tanX * cam[k].z &&
                         std::fabs(cam[k].y) <= tanY * cam[k].z && cam[k].z >= near;
            if (inside) {
                // No plane cuts it (clipToFrustum would return it unchanged): its corners, as
                // given, bound it. Most listed triangles of a frame are such.
                for (int k = 0; k < 3; ++k)
                    box.extend(v[k]);
                continue;
            }
            const FrustumPolygon poly = clipToFrustum(cam, tanX, tanY, near);
            for (std::uint32_t k = 0; k < poly.count; ++k) {
                const glm::vec3& c = poly.v[k];
                box.extend(view.eye + c.x * view.right + c.y * view.up + c.z * view.forward);
            }
        }
        perWorker_[w].extend(box);
    });
    box_ = Box{};
    for (const Box& b : perWorker_)
        box_.extend(b);
    if (box_.empty()) return;
    const glm::vec3 grow =
        kGrowth * (box_.max - box_.min + glm::max(glm::abs(box_.min), glm::abs(box_.max)) +
                   glm::abs(view.eye));
    box_.min -= grow;
    box_.max += grow;
}

}  // namespace gnomon::detail
