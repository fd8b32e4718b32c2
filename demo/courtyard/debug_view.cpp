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

// Surface points a view does not highlight.
void putDim(std::uint8_t* rgba) {
    put(rgba, 70, 70, 70);
}

constexpr std::uint8_t kind(gnomon::ShadowQueryKind k) {
    return static_cast<std::uint8_t>(k);
}

// log2(1 + n) / log2(1 + top): counts spread over orders of magnitude stay visible.
float logScale(std::uint32_t n, std::uint32_t top) {
    return top == 0 ? 0.0f : static_cast<float>(std::log2(1.0 + n) / std::log2(1.0 + double(top)));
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
        case DebugView::kQueryKinds:
            return "shadow query kinds";
        case DebugView::kEarlyOut:
            return "early-out (cell min. distance)";
        case DebugView::kBackFacing:
            return "back-face culled shadow points";
        case DebugView::kCellOccupancy:
            return "light-cell occupancy";
        case DebugView::kEyeTiles:
            return "eye-tile occupancy";
    }
    return "?";
}

bool perLightView(DebugView view) {
    return view == DebugView::kMask || view == DebugView::kQueryKinds ||
           view == DebugView::kEarlyOut || view == DebugView::kBackFacing ||
           view == DebugView::kCellOccupancy;
}

ViewOutputs outputsFor(DebugView view) {
    ViewOutputs outputs;
    outputs.depth = view == DebugView::kDepth;
    outputs.masks = view == DebugView::kMask;
    outputs.triangleIds = view == DebugView::kTriangleId;
    outputs.queryKinds = view == DebugView::kQueryKinds || view == DebugView::kEarlyOut ||
                         view == DebugView::kBackFacing || view == DebugView::kCellOccupancy;
    outputs.cellRefs = view == DebugView::kCellOccupancy;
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

void queryKindColor(std::uint8_t k, std::uint8_t rgb[3]) {
    using K = gnomon::ShadowQueryKind;
    struct Entry {
        std::uint8_t kind, r, g, b;
    };
    static constexpr Entry kColors[] = {
        {kind(K::kFacesAway), 200, 40, 200},     {kind(K::kOutside), 90, 60, 30},
        {kind(K::kEarlyLit), 60, 210, 80},       {kind(K::kTracedLit), 240, 230, 120},
        {kind(K::kTracedShadowed), 210, 50, 40}, {kind(K::kUnshadowed), 150, 190, 240},
        {kind(K::kCulled), 40, 40, 40},          {kind(K::kSoftTraced), 60, 160, 230},
    };
    if (k == kind(K::kBackground)) {
        std::copy(kBackground, kBackground + 3, rgb);
        return;
    }
    for (const Entry& e : kColors) {
        if (e.kind == k) {
            rgb[0] = e.r;
            rgb[1] = e.g;
            rgb[2] = e.b;
            return;
        }
    }
    rgb[0] = rgb[1] = rgb[2] = 255;
}

void queryKindsToRgba(const std::uint8_t* kinds, std::size_t count, std::uint8_t* rgba) {
    for (std::size_t i = 0; i < count; ++i) {
        std::uint8_t rgb[3];
        queryKindColor(kinds[i], rgb);
        put(rgba + 4 * i, rgb[0], rgb[1], rgb[2]);
    }
}

void highlightKindToRgba(const std::uint8_t* kinds, std::uint8_t highlighted, std::size_t count,
                         std::uint8_t* rgba) {
    std::uint8_t rgb[3];
    queryKindColor(highlighted, rgb);
    for (std::size_t i = 0; i < count; ++i) {
        std::uint8_t* out = rgba + 4 * i;
        if (kinds[i] == kind(gnomon::ShadowQueryKind::kBackground)) {
            putBackground(out);
        } else if (kinds[i] == highlighted) {
            put(out, rgb[0], rgb[1], rgb[2]);
        } else {
            putDim(out);
        }
    }
}

void heatColor(float t, std::uint8_t rgb[3]) {
    t = std::clamp(std::isfinite(t) ? t : 0.0f, 0.0f, 1.0f);
    const auto channel = [t](float from) {
        return static_cast<std::uint8_t>(
            std::lround(255.0f * std::clamp(3.0f * t - from, 0.0f, 1.0f)));
    };
    rgb[0] = channel(0.0f);  // red over the first third
    rgb[1] = channel(1.0f);  // then green (-> yellow)
    rgb[2] = channel(2.0f);  // then blue (-> white)
}

std::uint32_t cellRefsToRgba(const std::uint16_t* refs, const std::uint8_t* kinds,
                             std::size_t count, std::uint8_t* rgba) {
    using K = gnomon::ShadowQueryKind;
    const auto hasCell = [](std::uint8_t k) {
        return k == kind(K::kEarlyLit) || k == kind(K::kTracedLit) || k == kind(K::kTracedShadowed);
    };
    std::uint32_t top = 0;
    for (std::size_t i = 0; i < count; ++i) {
        if (hasCell(kinds[i])) top = std::max<std::uint32_t>(top, refs[i]);
    }
    for (std::size_t i = 0; i < count; ++i) {
        std::uint8_t* out = rgba + 4 * i;
        if (kinds[i] == kind(K::kBackground)) {
            putBackground(out);
        } else if (!hasCell(kinds[i])) {
            putDim(out);
        } else {
            std::uint8_t rgb[3];
            // Never fully black: an empty cell stays told apart from the dim "no cell".
            heatColor(0.08f + 0.92f * logScale(refs[i], top), rgb);
            put(out, rgb[0], rgb[1], rgb[2]);
        }
    }
    return top;
}

std::uint32_t eyeTilesToRgba(const std::uint32_t* tiles, std::size_t tileCount,
                             std::uint32_t tilesX, std::uint32_t tileSize, std::uint32_t width,
                             std::uint32_t height, std::uint8_t* rgba) {
    std::uint32_t top = 0;
    for (std::size_t t = 0; t < tileCount; ++t)
        top = std::max(top, tiles[t]);
    for (std::uint32_t y = 0; y < height; ++y) {
        for (std::uint32_t x = 0; x < width; ++x) {
            std::uint8_t* out = rgba + 4 * (std::size_t(y) * width + x);
            const std::size_t t =
                tileSize == 0 ? tileCount : std::size_t(y / tileSize) * tilesX + x / tileSize;
            if (t >= tileCount) {
                putBackground(out);
                continue;
            }
            std::uint8_t rgb[3];
            heatColor(logScale(tiles[t], top), rgb);
            // Tile borders a little darker, so the grid itself shows.
            const bool border = x % tileSize == 0 || y % tileSize == 0;
            put(out, border ? rgb[0] / 2 : rgb[0], border ? rgb[1] / 2 : rgb[1],
                border ? rgb[2] / 2 : rgb[2]);
        }
    }
    return top;
}

}  // namespace gnomon::walkthrough
