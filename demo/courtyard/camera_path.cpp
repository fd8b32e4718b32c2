#include "camera_path.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

namespace gnomon::walkthrough {

glm::vec3 CameraPath::catmullRom(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2,
                                 const glm::vec3& p3, float u) {
    const float u2 = u * u, u3 = u2 * u;
    return 0.5f * ((2.0f * p1) + (-p0 + p2) * u + (2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3) * u2 +
                   (-p0 + 3.0f * p1 - 3.0f * p2 + p3) * u3);
}

CameraPath::CameraPath(std::span<const glm::vec3> waypoints, float speed, const glm::vec3& focus,
                       float focusWeight)
    : points_(waypoints.begin(), waypoints.end()),
      speed_(speed > 0.0f ? speed : 1.0f),
      focus_(focus),
      focusWeight_(std::clamp(focusWeight, 0.0f, 1.0f)) {
    if (points_.size() < 4) points_.resize(4, points_.empty() ? glm::vec3(0.0f) : points_[0]);
    const std::size_t steps = points_.size() * kSamplesPerSegment;
    arcLength_.resize(steps + 1);
    arcLength_[0] = 0.0;
    glm::vec3 previous = atParameter(0.0);
    for (std::size_t i = 1; i <= steps; ++i) {
        const glm::vec3 p = atParameter(static_cast<double>(i) / kSamplesPerSegment);
        arcLength_[i] = arcLength_[i - 1] + glm::length(p - previous);
        previous = p;
    }
    length_ = arcLength_.back();
    period_ = length_ > 0.0 ? length_ / speed_ : 1.0;
}

glm::vec3 CameraPath::atParameter(double s) const {
    const std::size_t n = points_.size();
    const double wrapped = s - std::floor(s / n) * n;
    std::size_t segment = static_cast<std::size_t>(wrapped);
    if (segment >= n) segment = n - 1;
    const float u = static_cast<float>(wrapped - segment);
    const auto at = [&](std::size_t k) { return points_[(segment + n + k - 1) % n]; };
    return catmullRom(at(0), at(1), at(2), at(3), u);
}

glm::vec3 CameraPath::position(double seconds) const {
    double distance = seconds * speed_;
    distance -= std::floor(distance / length_) * length_;
    // The sub-step whose arc-length interval holds `distance`, then linear within it.
    const auto upper = std::upper_bound(arcLength_.begin(), arcLength_.end(), distance);
    const std::size_t i =
        std::clamp<std::size_t>(upper - arcLength_.begin(), 1, arcLength_.size() - 1);
    const double a = arcLength_[i - 1], b = arcLength_[i];
    const double f = b > a ? (distance - a) / (b - a) : 0.0;
    return atParameter((static_cast<double>(i - 1) + f) / kSamplesPerSegment);
}

gnomon::Camera CameraPath::camera(double seconds, float fovYDegrees, std::uint32_t width,
                                  std::uint32_t height) const {
    gnomon::Camera camera;
    camera.eye = position(seconds);
    const glm::vec3 ahead = position(seconds + kLookAhead) - glm::vec3(0.0f, kLookDrop, 0.0f);
    camera.target = ahead + focusWeight_ * (focus_ - ahead);
    camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    camera.fovYDegrees = fovYDegrees;
    camera.width = width;
    camera.height = height;
    return camera;
}

std::span<const glm::vec3> courtyardWaypoints() {
    // Around the courtyard anticlockwise seen from above, starting just inside the gate. The
    // two points either side of the garden arch (x = -13, posts at z = 1.5 and 4.5) lie on
    // z = 3 so the walk passes between its posts.
    static const std::array<glm::vec3, 10> kPoints = {{
        {4.5f, 2.0f, 15.0f},   // inside the south gate
        {11.5f, 2.2f, 10.5f},  // south-east corner
        {10.0f, 2.5f, 0.0f},   // in front of the dais steps
        {7.5f, 2.1f, -10.5f},  // towards the arcade
        {0.0f, 1.8f, -11.5f},  // along the arcade, north of the fountain
        {-8.0f, 1.8f, -7.5f},  // north-west
        {-8.5f, 1.8f, 3.0f},   // up to the garden arch
        {-16.0f, 1.8f, 3.0f},  // through it
        {-14.5f, 2.0f, 9.0f},  // round towards the crates
        {-4.0f, 2.3f, 12.5f},  // back along the south wall
    }};
    return kPoints;
}

}  // namespace gnomon::walkthrough
