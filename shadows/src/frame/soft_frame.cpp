#include "frame/soft_frame.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <string>

#include "geometry/area_light.h"
#include "grid/grow.h"
#include "shade/soft_denoise.h"

namespace gnomon::detail {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// What decides the frame's soft shadows: if it is bitwise the same as last frame's, the scene
// is still and temporal accumulation may continue.
class Signature {
public:
    void add(const void* data, std::size_t bytes) {
        const unsigned char* b = static_cast<const unsigned char*>(data);
        std::size_t i = 0;
        for (; i + 4 <= bytes; i += 4) {
            std::uint32_t w;
            std::memcpy(&w, b + i, 4);
            mix(w);
        }
        for (; i < bytes; ++i)
            mix(b[i]);
    }
    template <class T>
    void add(const T& value) {
        add(&value, sizeof value);
    }
    std::uint64_t value() const { return h_; }

private:
    void mix(std::uint32_t w) {
        h_ = (h_ ^ w) * 0x100000001b3ull;
        h_ ^= h_ >> 29;
    }
    std::uint64_t h_ = 0xcbf29ce484222325ull;
};

std::uint64_t frameSignature(const TriangleInput& triangles, std::span<const Light> lights,
                             const Options& o, const EyeView& view) {
    Signature s;
    s.add(view.eye);
    s.add(view.right);
    s.add(view.up);
    s.add(view.forward);
    s.add(view.pixelSize);
    s.add(view.width);
    s.add(view.height);
    for (const Light& l : lights) {  // field by field: the struct has padding
        s.add(l.type);
        s.add(l.position);
        s.add(l.direction);
        s.add(l.coneAngleDegrees);
        s.add(l.color);
        s.add(l.range);
        s.add(l.shape);
        s.add(l.edgeU);
        s.add(l.edgeV);
        s.add(l.areaNormal);
        s.add(l.radius);
    }
    s.add(o.softSamples);
    s.add(o.softGridResolution);
    s.add(o.softGridSlices);
    s.add(o.softSeed);
    s.add(triangles.count);
    if (triangles.count > 0) s.add(triangles.positions, 3 * triangles.count * sizeof(glm::vec3));
    return s.value();
}

std::uint8_t maskByte(float v) {
    return std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

}  // namespace

void SoftFrame::plan(std::span<const Light> lights, std::span<LightPlan> plans,
                     const Options& options) {
    used_ = 0;
    slotLight_.clear();
    if (options.shadows != ShadowMode::kSoft) return;
    for (std::size_t i = 0; i < lights.size(); ++i) {
        if (plans[i].cost != LightCost::kTraced || !hasArea(lights[i])) continue;
        plans[i].soft = true;
        plans[i].grid = std::uint32_t(used_++);
        slotLight_.push_back(std::uint32_t(i));
    }
}

std::string SoftFrame::build(const TriangleInput& triangles, std::span<const Light> lights,
                             std::span<const LightPlan> plans, const Box& receivers,
                             const Options& options, const EyeView& view, TaskScheduler& scheduler,
                             std::span<LightStats> lightStats) {
    (void)plans;
    post_ = false;
    if (used_ == 0) {
        accumulated_ = 0;
        return {};
    }
    if (grids_.size() < used_) grids_.resize(used_);
    if (regular_.size() < used_) regular_.resize(used_);
    if (regularFace_.size() < used_) regularFace_.resize(used_);
    if (slots_.size() < used_) slots_.resize(used_);
    for (std::size_t k = 0; k < used_; ++k) {
        const std::uint32_t i = slotLight_[k];
        const Clock::time_point t0 = Clock::now();
        SoftGrid& g = grids_[k];
        if (!g.build(triangles, makeAreaLight(lights[i]), receivers, options.softGridResolution,
                     options.softGridSlices, scheduler, options.maxGridReferences))
            return "lights[" + std::to_string(i) + "]: its soft-shadow grid would hold " +
                   std::to_string(g.references()) +
                   " references, over options.maxGridReferences (" +
                   std::to_string(options.maxGridReferences) +
                   "); lower options.softGridResolution or softGridSlices";
        slots_[k] = SoftLightInputs{};
        slots_[k].grid = &g;
        if (options.softRegularGridStats) {
            regular_[k].reset(g.casterBox(), g.activeCells());
            regularFace_[k].reset(g.casterBox(), g.cellsPerFace());
            slots_[k].regular = &regular_[k];
            slots_[k].regularFace = &regularFace_[k];
        }
        if (i < lightStats.size()) {
            LightStats& ls = lightStats[i];
            ls.cells = SoftGrid::kFaces * g.cellsPerFace();
            ls.triangleRefs = g.references();
            ls.gridBytes = g.memoryBytes();
            ls.buildMs = msSince(t0);
        }
    }

    denoise_ = options.softDenoise;
    temporal_ = options.softTemporal;
    post_ = denoise_ || temporal_;
    const bool resized = width_ != view.width || height_ != view.height;
    width_ = view.width;
    height_ = view.height;
    eye_ = view.eye;
    pixelSize_ = view.pixelSize;
    if (temporal_) {
        const std::uint64_t sig = frameSignature(triangles, lights, options, view);
        accumulated_ = (sig == signature_ && !resized && accumulated_ > 0) ? accumulated_ + 1 : 1;
        signature_ = sig;
    } else {
        accumulated_ = 0;
    }
    inputs_.lights = slots_.data();
    inputs_.samples = options.softSamples;
    // Each still frame draws new samples; without accumulation the seed stays, and with it the
    // noise (screen-stable).
    inputs_.seed = options.softSeed + (accumulated_ > 0 ? accumulated_ - 1 : 0u);
    if (!post_) return {};

    const std::size_t pixels = std::size_t(width_) * height_;
    resizeWithHeadroom(raw_, used_ * pixels);
    if (denoise_) resizeWithHeadroom(penumbra_, used_ * pixels);
    if (temporal_) resizeWithHeadroom(history_, used_ * pixels);
    resizeWithHeadroom(filtered_, used_ * pixels);
    resizeWithHeadroom(tmp_, pixels);
    if (denoise_) resizeWithHeadroom(sigma_, pixels);
    resizeWithHeadroom(lit_, lights.size() * pixels);
    resizeWithHeadroom(guidePoint_, pixels);
    resizeWithHeadroom(guideNormal_, pixels);
    for (std::size_t k = 0; k < used_; ++k) {
        slots_[k].raw = raw_.data() + k * pixels;
        if (denoise_) slots_[k].penumbra = penumbra_.data() + k * pixels;
    }
    return {};
}

void SoftFrame::capture(const TileFrame& frame, const TileRect& rect, const TileScratch& s) {
    const std::size_t pixels = std::size_t(width_) * height_;
    const std::size_t tilePixels = std::size_t(s.stride) * frame.eyeGrid->tileSize();
    const std::uint32_t w = rect.x1 - rect.x0;
    for (std::uint32_t y = 0; y < rect.y1 - rect.y0; ++y) {
        const std::size_t row = std::size_t(rect.y0 + y) * width_ + rect.x0;
        const std::size_t tileRow = std::size_t(y) * s.stride;
        for (std::size_t l = 0; l < frame.lights.size(); ++l)
            std::copy_n(s.lit.data() + l * tilePixels + tileRow, w, lit_.data() + l * pixels + row);
        for (std::uint32_t x = 0; x < w; ++x) {
            const bool surface = s.tri[tileRow + x] != kNoTriangle;
            guidePoint_[row + x] = s.point(std::uint32_t(tileRow + x));
            guideNormal_[row + x] =
                surface ? s.normal(std::uint32_t(tileRow + x)) : glm::vec3(0.0f);
        }
    }
}

void SoftFrame::finish(const TileFrame& frame, TaskScheduler& scheduler,
                       std::span<TileScratch> scratch, std::uint32_t tileCount) {
    const Clock::time_point t0 = Clock::now();
    const std::size_t pixels = std::size_t(width_) * height_;
    DenoiseGuide guide;
    guide.point = guidePoint_.data();
    guide.normal = guideNormal_.data();
    guide.width = width_;
    guide.height = height_;
    guide.eye = eye_;
    guide.pixelSize = pixelSize_;
    std::uint8_t* masks = frame.output->masks;
    for (std::size_t k = 0; k < used_; ++k) {
        const float* v = raw_.data() + k * pixels;
        if (temporal_) {
            float* h = history_.data() + k * pixels;
            accumulateVisibility(v, h, pixels, accumulated_, scheduler);
            v = h;
        }
        float* out = filtered_.data() + k * pixels;
        if (denoise_)
            denoiseVisibility(guide, penumbra_.data() + k * pixels, v, tmp_.data(), sigma_.data(),
                              out, scheduler);
        else
            std::copy_n(v, pixels, out);
        const std::size_t l = slotLight_[k];
        std::uint8_t* lit = lit_.data() + l * pixels;
        std::uint8_t* mask = masks ? masks + l * pixels : nullptr;
        scheduler.parallelFor(pixels, 16384, [&](std::size_t b, std::size_t e, std::uint32_t) {
            for (std::size_t p = b; p < e; ++p) {
                if (guideNormal_[p] == glm::vec3(0.0f)) continue;  // background keeps 128
                lit[p] = maskByte(out[p]);
                if (mask) mask[p] = lit[p];
            }
        });
    }

    // Shading needs the tile's hits again: the eye pass is cheap enough to repeat (paper 5.2:
    // re-casting primary rays is particularly inexpensive with the perspective grid).
    if (frame.shade)
        scheduler.parallelFor(
            tileCount, 1, [&](std::size_t b, std::size_t e, std::uint32_t worker) {
                TileScratch& s = scratch[worker];
                const std::size_t tilePixels = std::size_t(s.stride) * frame.eyeGrid->tileSize();
                for (std::size_t tile = b; tile < e; ++tile) {
                    const TileRect rect = tileRect(frame, std::uint32_t(tile));
                    traceEyeTile(frame, rect, s);
                    const std::uint32_t w = rect.x1 - rect.x0;
                    for (std::uint32_t y = 0; y < rect.y1 - rect.y0; ++y) {
                        const std::size_t row = std::size_t(rect.y0 + y) * width_ + rect.x0;
                        for (std::size_t l = 0; l < frame.lights.size(); ++l)
                            std::copy_n(lit_.data() + l * pixels + row, w,
                                        s.lit.data() + l * tilePixels + std::size_t(y) * s.stride);
                    }
                    shadeTile(frame, rect, s);
                }
            });
    filterMs_ = msSince(t0);
}

void SoftFrame::addStats(std::span<const TileScratch> scratch, FrameStats& st) const {
    for (const TileScratch& s : scratch) {
        st.softRays += s.soft.rays;
        st.softCellVisits += s.soft.cellVisits;
        st.softTraversalSteps += s.soft.steps;
        st.softTriangleTests += s.soft.tests;
        st.softRegularCellVisits += s.soft.regularCells;
        st.softRegularFaceCellVisits += s.soft.regularFaceCells;
    }
    for (std::size_t k = 0; k < used_; ++k) {
        st.softGridCells += grids_[k].activeCells();
        if (slots_[k].regular) st.softRegularCells += slots_[k].regular->cellCount();
        if (slots_[k].regularFace) st.softRegularFaceCells += slots_[k].regularFace->cellCount();
    }
    st.softLights = std::uint32_t(used_);
    st.softAccumulated = accumulated_;
    st.softFilterMs = post_ ? filterMs_ : 0.0;
    st.gridBytes += memoryBytes();
}

std::size_t SoftFrame::memoryBytes() const {
    std::size_t bytes = (raw_.capacity() + penumbra_.capacity() + history_.capacity() +
                         filtered_.capacity() + tmp_.capacity() + sigma_.capacity()) *
                            sizeof(float) +
                        lit_.capacity() +
                        (guidePoint_.capacity() + guideNormal_.capacity()) * sizeof(glm::vec3);
    for (const SoftGrid& g : grids_)
        bytes += g.memoryBytes();
    return bytes;
}

}  // namespace gnomon::detail
