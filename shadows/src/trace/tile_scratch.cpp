#include <algorithm>

#include "trace/tile_tracer.h"

namespace gnomon::detail {

void TileScratch::resize(std::uint32_t tileSize, std::size_t lightCount) {
    stride = (tileSize + 15u) & ~15u;
    const std::size_t pixels = std::size_t(stride) * tileSize;
    t.resize(pixels);
    tri.resize(pixels);
    for (std::vector<float>* v :
         {&pointX, &pointY, &pointZ, &normalX, &normalY, &normalZ, &pointError, &bary1, &bary2})
        v->resize(pixels);
    lit.resize(pixels * std::max<std::size_t>(1, lightCount));
}

void TileScratch::resetCounters() {
    eyeSeconds = shadowSeconds = shadeSeconds = 0.0;
    shadowQueries = shadowTraced = shadowEarlyLit = shadowBackFacing = alphaTests = 0;
    soft.resetCounters();
    minIntensity = INFINITY;
    maxIntensity = -INFINITY;
}

TileRect tileRect(const TileFrame& frame, std::uint32_t tile) {
    const EyeGrid& g = *frame.eyeGrid;
    const std::uint32_t tx = tile % g.tilesX(), ty = tile / g.tilesX();
    TileRect r;
    r.tile = tile;
    r.x0 = tx * g.tileSize();
    r.y0 = ty * g.tileSize();
    r.x1 = std::min(frame.view->width, r.x0 + g.tileSize());
    r.y1 = std::min(frame.view->height, r.y0 + g.tileSize());
    return r;
}

}  // namespace gnomon::detail
