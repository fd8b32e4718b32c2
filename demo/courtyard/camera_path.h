#pragma once
// The walkthrough: a closed Catmull-Rom loop through hand-placed eye positions inside the
// courtyard, at a constant speed, looking a little way ahead along the loop and partly towards
// a focus point (the middle of the courtyard), so corners show the courtyard, not the walls.

#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "gnomon/camera.h"

namespace gnomon::walkthrough {

class CameraPath {
public:
    /// A loop through `waypoints` (at least 4, in order; the last joins back to the first),
    /// walked at `speed` metres per second. The camera looks at the point kLookAhead seconds
    /// on, moved `focusWeight` (0..1) of the way towards `focus`.
    CameraPath(std::span<const glm::vec3> waypoints, float speed, const glm::vec3& focus = {},
               float focusWeight = 0.0f);

    /// The eye position on the loop `seconds` after the start (any real number: it loops).
    glm::vec3 position(double seconds) const;
    /// The camera at `seconds`: eye on the loop, looking at the loop point kLookAhead
    /// seconds further on (dropped by kLookDrop metres, so the view dips slightly), pulled
    /// towards the focus point.
    gnomon::Camera camera(double seconds, float fovYDegrees, std::uint32_t width,
                          std::uint32_t height) const;

    /// One lap, in seconds.
    double period() const { return period_; }
    std::span<const glm::vec3> waypoints() const { return points_; }

    /// The uniform Catmull-Rom curve through p1 (u = 0) and p2 (u = 1), tangents from p0, p3.
    static glm::vec3 catmullRom(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2,
                                const glm::vec3& p3, float u);

    static constexpr double kLookAhead = 1.5;
    static constexpr float kLookDrop = 0.35f;

private:
    // Position at loop parameter s in [0, n): segment floor(s), local u = fract(s).
    glm::vec3 atParameter(double s) const;

    std::vector<glm::vec3> points_;
    // Arc length at the start of each of kSamplesPerSegment sub-steps of every segment, for
    // constant speed: the map from distance to parameter.
    std::vector<double> arcLength_;
    double length_ = 0.0;
    float speed_ = 1.0f;
    glm::vec3 focus_{0.0f};
    float focusWeight_ = 0.0f;
    double period_ = 1.0;
    static constexpr int kSamplesPerSegment = 64;
};

/// Ten eye positions in the default courtyard (assets/courtyard.glb): in at the gate, past
/// the dais, along the arcade, through the garden arch and back, 1.7-2.6 m above the ground
/// and clear of every prop (tests/present check the clearance against the asset).
std::span<const glm::vec3> courtyardWaypoints();

/// Walking pace of the default walkthrough, metres per second.
inline constexpr float kWalkSpeed = 1.6f;
/// Where the default walkthrough's view is pulled towards (the fountain), and how far.
inline constexpr glm::vec3 kCourtyardFocus{0.0f, 1.2f, 0.0f};
inline constexpr float kCourtyardFocusWeight = 0.4f;

}  // namespace gnomon::walkthrough
