#pragma once
// One yard screenshot case: trace with FrameLoop, show through OSMesa, then the checks every
// such case shares: the presenter shows the traced bytes, the module agrees with the reference
// at sampled pixels, and each known point is where the case says and lit as it says.

#include <cstdint>
#include <span>
#include <vector>

#include "gnomon/light.h"
#include "gnomon/options.h"
#include "headless_frame.h"
#include "reference_samples.h"
#include "yard_scene.h"

namespace gnomon::screenshot {

inline constexpr std::uint32_t kYardWidth = 320, kYardHeight = 200;
/// Sample spacing of the reference check: 40 x 25 samples on 320 x 200, plus the edges.
inline constexpr std::uint32_t kSampleStride = 8;

struct YardRun {
    TracedFrame frame;
    Image shown;
    std::vector<SeenPoint> seen;  ///< one per known point, in order
    Pixel at(std::size_t known) const { return seen[known].pixel; }
};

/// Runs the case. With options.shadows == kOff the masks are checked against the reference
/// with occlusion ignored (lit wherever the surface faces the light), and the known points'
/// masks must all be lit; otherwise against the full reference and the hand answers.
YardRun runYardCase(const Yard& yard, std::span<const Light> lights, const Options& options,
                    std::span<const KnownPoint> known, std::uint32_t width = kYardWidth,
                    std::uint32_t height = kYardHeight);

/// The case's colour screenshot: `lit` brighter than `dark` by at least `factor` in luma.
void expectBrighter(const YardRun& run, std::size_t lit, std::size_t dark, double factor);

}  // namespace gnomon::screenshot
