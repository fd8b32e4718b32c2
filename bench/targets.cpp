#include "targets.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "medians.h"

namespace gnomon::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const SideResult* sideAt(const BenchResults& r, const std::string& scene, std::uint32_t threads,
                         Side side, Mode mode) {
    const SceneResult* s = r.scene(scene);
    const CellResult* c = s ? s->cell(threads) : nullptr;
    if (!c) return nullptr;
    const SideResult& x = c->at(side, mode);
    return x.ran ? &x : nullptr;
}

double ratioAt(const BenchResults& r, const std::string& scene, std::uint32_t threads, int other,
               Mode mode, Phase phase) {
    const SceneResult* s = r.scene(scene);
    const CellResult* c = s ? s->cell(threads) : nullptr;
    return c ? c->ratios[std::size_t(other)][std::size_t(mode)][std::size_t(phase)] : kNaN;
}

TargetResult make(std::string id, std::string target, std::string goal, double measured,
                  std::string unit, bool atLeast, double threshold, std::string note) {
    TargetResult t{std::move(id),  std::move(target), std::move(goal),
                   measured,       std::move(unit),   "",
                   std::move(note)};
    if (!std::isfinite(measured))
        t.status = "n/a";
    else
        t.status = (atLeast ? measured >= threshold : measured <= threshold) ? "pass" : "miss";
    return t;
}

}  // namespace

double fps(const PhaseTimes& t) {
    return t.frameMs > 0.0 ? 1000.0 / t.frameMs : kNaN;
}

double frameMraysPerSecond(const PhaseTimes& t) {
    return t.frameMs > 0.0 ? double(t.eyeRays + t.shadowRays) / (t.frameMs * 1e3) : kNaN;
}

double buildPercent(const PhaseTimes& t) {
    return t.frameMs > 0.0 ? 100.0 * t.buildMs / t.frameMs : kNaN;
}

std::vector<TargetResult> evaluateTargets(const BenchResults& r) {
    std::vector<TargetResult> out;
    auto value = [&](const std::string& scene, std::uint32_t threads, Mode mode,
                     const std::function<double(const PhaseTimes&)>& f) {
        const SideResult* g = sideAt(r, scene, threads, Side::kGnomon, mode);
        return g ? f(g->median) : kNaN;
    };
    const std::string frameRatio = "median over rounds of (other side's frame / Gnomon's frame)";

    out.push_back(make("courtyard_hard_fps_2t", "Courtyard, eye + hard shadows, 2 threads",
                       ">= 60 fps", value("courtyard", 2, Mode::kHard, fps), "fps", true, 60.0,
                       "one omni point light"));
    out.push_back(make("courtyard_hard_vs_embree_2t",
                       "Courtyard, eye + hard shadows, 2 threads, vs Embree", ">= 4x Embree",
                       ratioAt(r, "courtyard", 2, 0, Mode::kHard, Phase::kFrame), "x", true, 4.0,
                       frameRatio));
    out.push_back(make("sponza_hard_vs_embree_2t",
                       "Dabrovic Sponza, eye + hard shadows, 2 threads, vs Embree", ">= 4x Embree",
                       ratioAt(r, "sponza", 2, 0, Mode::kHard, Phase::kFrame), "x", true, 4.0,
                       frameRatio));
    out.push_back(make("courtyard_eye_fps_2t", "Courtyard, eye only, 2 threads", ">= 120 fps",
                       value("courtyard", 2, Mode::kEye, fps), "fps", true, 120.0,
                       "Gnomon visibility frame: shadows off, depth and triangle ids only"));
    out.push_back(make("courtyard_eye_vs_llvmpipe_2t",
                       "Courtyard, eye only, 2 threads, vs llvmpipe's depth pass", ">= 2x llvmpipe",
                       ratioAt(r, "courtyard", 2, 1, Mode::kEye, Phase::kFrame), "x", true, 2.0,
                       frameRatio + "; llvmpipe's frame is the vertex upload plus the depth pass"));
    out.push_back(make("courtyard_eye_mrays_1t", "Courtyard, eye only, 1 thread", ">= 200 Mray/s",
                       value("courtyard", 1, Mode::kEye, frameMraysPerSecond), "Mray/s", true,
                       200.0, "eye rays / whole frame time (build included), as in Table 1"));
    out.push_back(make("courtyard_hard_mrays_1t", "Courtyard, eye + hard shadows, 1 thread",
                       ">= 100 Mray/s", value("courtyard", 1, Mode::kHard, frameMraysPerSecond),
                       "Mray/s", true, 100.0,
                       "(eye rays + shadow rays) / whole frame time (build included), as in "
                       "Table 1"));
    out.push_back(make("courtyard_build_percent_2t",
                       "Courtyard, eye + hard shadows, 2 threads: build share", "<= 20% of frame",
                       value("courtyard", 2, Mode::kHard, buildPercent), "%", false, 20.0,
                       "eye grid and light cube build / whole frame"));
    // Per round (1 and 2 threads run back to back in every round), then the median.
    const SideResult* b1 = sideAt(r, "courtyard", 1, Side::kGnomon, Mode::kHard);
    const SideResult* b2 = sideAt(r, "courtyard", 2, Side::kGnomon, Mode::kHard);
    std::vector<double> perRound;
    if (b1 && b2)
        for (std::size_t i = 0; i < std::min(b1->roundMedians.size(), b2->roundMedians.size()); ++i)
            if (b2->roundMedians[i].buildMs > 0.0)
                perRound.push_back(b1->roundMedians[i].buildMs / b2->roundMedians[i].buildMs);
    const double buildSpeedup = median(std::move(perRound));
    out.push_back(make("courtyard_build_scaling_2t",
                       "Courtyard, eye + hard shadows: build at 2 threads vs 1", ">= 1.7x faster",
                       buildSpeedup, "x", true, 1.7,
                       "median over rounds of (build ms at 1 thread / at 2 threads)"));

    const bool paperSize = r.options.width == 1920 && r.options.height == 1200;
    for (TargetResult& t : out) {
        if (t.status == "n/a") {
            t.note = "not measured in this run (needs the scene and thread count); " + t.note;
        } else if (!paperSize) {
            t.note = "measured at " + std::to_string(r.options.width) + "x" +
                     std::to_string(r.options.height) +
                     ", targets are set at 1920x1200: indicative only; " + t.note;
        }
    }
    return out;
}

}  // namespace gnomon::bench
