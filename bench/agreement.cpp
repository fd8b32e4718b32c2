#include "agreement.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "embree_frame.h"
#include "embree_scene.h"

namespace gnomon::bench {

Agreement compareFrames(const FrameImages& reference, const FrameImages& other) {
    Agreement a;
    if (reference.triangleIds.size() != other.triangleIds.size()) return a;
    a.measured = true;
    a.pixels = reference.triangleIds.size();
    for (std::size_t i = 0; i < a.pixels; ++i) {
        const bool id = reference.triangleIds[i] != other.triangleIds[i];
        const bool mask = reference.mask[i] != other.mask[i];
        a.triangleDiffers += id;
        if (id) {
            const float d0 = reference.depth[i], d1 = other.depth[i];
            a.triangleTies += std::isfinite(d0) && std::isfinite(d1) &&
                              std::fabs(d0 - d1) <= 1e-4f * std::max(d0, d1);
        }
        a.maskDiffers += mask;
        a.eitherDiffers += id || mask;
    }
    return a;
}

Agreement compareMasks(const FrameImages& reference, const std::vector<std::uint8_t>& mask) {
    Agreement a;
    if (reference.mask.size() != mask.size()) return a;
    a.measured = true;
    a.pixels = mask.size();
    for (std::size_t i = 0; i < a.pixels; ++i) {
        const bool differs = reference.mask[i] != mask[i];
        a.maskDiffers += differs;
        a.eitherDiffers += differs;
    }
    return a;
}

ReferenceAgreement compareWithReference(const BenchScene& scene, const FrameImages& gnomon,
                                        const std::vector<std::uint8_t>* llvmpipeMask,
                                        gnomon::TaskScheduler& scheduler, unsigned buildThreads) {
    ReferenceAgreement a;
    const std::size_t n = std::size_t(gnomon.width) * gnomon.height;
    if (gnomon.triangleIds.size() != n || gnomon.mask.size() != n) {
        a.error = "no Gnomon frame to compare";
        return a;
    }
    const reference::EmbreeScene embree(scene.input(), buildThreads);
    if (!embree.error().empty()) {
        a.error = embree.error();
        return a;
    }
    gnomon::Camera camera = scene.camera;
    camera.width = gnomon.width;
    camera.height = gnomon.height;
    const std::vector<std::uint8_t> want =
        reference::traceShadowMasks(embree, camera, std::span<const gnomon::Light>(&scene.light, 1),
                                    gnomon.triangleIds, scheduler);
    a.measured = true;
    a.gnomon = reference::compareMasks(want, gnomon.mask, gnomon.width, gnomon.height);
    if (llvmpipeMask && llvmpipeMask->size() == n) {
        a.llvmpipeMeasured = true;
        a.llvmpipe = reference::compareMasks(want, *llvmpipeMask, gnomon.width, gnomon.height);
    }
    return a;
}

}  // namespace gnomon::bench
