#include "debug_view.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gnomon/frame_output.h"

namespace gnomon::walkthrough {
namespace {

void put(std::uint8_t* rgba, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    rgba[0] = r;
    rgba[1] = g;
    rgba[2] = b;
    rgba[3] = 255;
}

void putBackground(std::uint8_t* rgba) {
    put(rgba, kBackground[0], kBackground[1], kBackground[2]);
}

}  // namespace

const char* debugViewName(DebugView view) {
    switch (view) {
        case DebugView::kColor:
            return "colour";
        case DebugView::kDepth:
            return "depth";
        case DebugView::kMask:
            return "shadow mask";
        case DebugView::kTriangleId:
            return "triangle ids";
    }
    return "?";
}

ViewOutputs outputsFor(DebugView view) {
    ViewOutputs outputs;
    outputs.depth = view == DebugView::kDepth;
    outputs.masks = view == DebugView::kMask;
    outputs.triangleIds = view == DebugView::kTriangleId;
    return outputs;
}

void depthToRgba(const float* depth, std::size_t count, std::uint8_t* rgba) {
    float nearest = std::numeric_limits<float>::infinity(), farthest = 0.0f;
    for (std::size_t i = 0; i < count; ++i) {
        if (std::isfinite(depth[i])) {
            nearest = std::min(nearest, depth[i]);
            farthest = std::max(farthest, depth[i]);
        }
    }
    const float lo = std::log1p(std::isfinite(nearest) ? nearest : 0.0f);
    const float span = std::log1p(farthest) - lo;
    for (std::size_t i = 0; i < count; ++i) {
        std::uint8_t* out = rgba + 4 * i;
        if (!std::isfinite(depth[i])) {
            putBackground(out);
            continue;
        }
        const float t = span > 0.0f ? (std::log1p(depth[i]) - lo) / span : 0.0f;  // 0 near, 1 far
        const auto grey = static_cast<std::uint8_t>(std::lround(255.0f - 215.0f * t));
        put(out, grey, grey, grey);
    }
}

void maskToRgba(const std::uint8_t* mask, std::size_t count, std::uint8_t* rgba) {
    for (std::size_t i = 0; i < count; ++i) {
        std::uint8_t* out = rgba + 4 * i;
        if (mask[i] == 128) {
            putBackground(out);
        } else {
            put(out, mask[i], mask[i], mask[i]);
        }
    }
}

void triangleIdColor(std::uint32_t id, std::uint8_t rgb[3]) {
    if (id == gnomon::kNoTriangle) {
        std::copy(kBackground, kBackground + 3, rgb);
        return;
    }
    // A 32-bit integer hash (lowbias32), so ids next to each other get unrelated colours.
    std::uint32_t h = id;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    for (int c = 0; c < 3; ++c) {
        rgb[c] = static_cast<std::uint8_t>(64 + ((h >> (8 * c)) & 0xffu) * 191 / 255);
    }
}

void triangleIdsToRgba(const std::uint32_t* ids, std::size_t count, std::uint8_t* rgba) {
    for (std::size_t i = 0; i < count; ++i) {
        std::uint8_t rgb[3];
        triangleIdColor(ids[i], rgb);
        put(rgba + 4 * i, rgb[0], rgb[1], rgb[2]);
    }
}

}  // namespace gnomon::walkthrough
