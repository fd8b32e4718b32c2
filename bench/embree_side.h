#pragma once
// Embree 3 on the same frame, as a dynamic-scene ray tracer would use it: one RTCScene with
// RTC_SCENE_FLAG_DYNAMIC and RTC_BUILD_QUALITY_LOW whose BVH is rebuilt by rtcCommitScene
// every frame (one BVH serves every light), coherent rtcIntersect16 / rtcOccluded16 packets
// over 4x4 pixel blocks, 64x64-pixel tiles spread over the same JobSystem with FTZ/DAZ set in
// every worker, and the same outputs and shading as Gnomon. Alpha-tested triangles (the
// courtyard's leaf cards) form a second geometry whose filter function runs the alpha test
// on Embree's barycentrics of each candidate hit, for eye and shadow rays.

#include <memory>
#include <string>

#include "frame_images.h"
#include "gnomon/engine/job_system.h"
#include "phase_times.h"
#include "scenes.h"

namespace gnomon::bench {

class EmbreeSide {
public:
    /// Creates a device limited to jobs.workerCount() build threads and the scene.
    EmbreeSide(const BenchScene& scene, engine::JobSystem& jobs);
    ~EmbreeSide();
    EmbreeSide(const EmbreeSide&) = delete;
    EmbreeSide& operator=(const EmbreeSide&) = delete;

    /// Empty when the device and scene were created; else one line saying why not.
    const std::string& error() const;

    /// Rebuilds the BVH, traces eye rays (and shadow rays in hard mode), shades.
    bool renderFrame(Mode mode, PhaseTimes& times, std::string& error);
    const FrameImages& images() const;

    /// Shadow-ray offset, world units: rays start this far from the surface and stop this far
    /// short of the light (Embree cannot exclude the ray's own triangle as Gnomon does).
    float shadowEpsilon() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace gnomon::bench
