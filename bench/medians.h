#pragma once
// Medians: the statistic of every reported figure, because a shared machine's speed drifts
// (up to 2x within minutes) and a mean would follow a single slow frame.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "phase_times.h"

namespace gnomon::bench {

/// Median of the finite values (the mean of the middle two for an even count); NaN if none.
inline double median(std::vector<double> values) {
    values.erase(
        std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
        values.end());
    if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
    const std::size_t mid = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + mid, values.end());
    const double upper = values[mid];
    if (values.size() % 2 == 1) return upper;
    const double lower = *std::max_element(values.begin(), values.begin() + mid);
    return 0.5 * (lower + upper);
}

/// `numerator / denominator` for two times, NaN unless both are positive: the per-round
/// ratios the report takes medians of.
inline double ratio(double numerator, double denominator) {
    if (!(numerator > 0.0) || !(denominator > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    return numerator / denominator;
}

/// Field-by-field median of frame timings (ray counts from the first frame: they do not vary).
inline PhaseTimes medianTimes(const std::vector<PhaseTimes>& frames) {
    PhaseTimes out;
    if (frames.empty()) return out;
    auto field = [&](double PhaseTimes::*member) {
        std::vector<double> v;
        v.reserve(frames.size());
        for (const PhaseTimes& f : frames)
            v.push_back(f.*member);
        return median(std::move(v));
    };
    out.buildMs = field(&PhaseTimes::buildMs);
    out.eyeMs = field(&PhaseTimes::eyeMs);
    out.shadowMs = field(&PhaseTimes::shadowMs);
    out.shadeMs = field(&PhaseTimes::shadeMs);
    out.frameMs = field(&PhaseTimes::frameMs);
    out.eyeRays = frames.front().eyeRays;
    out.shadowRays = frames.front().shadowRays;
    return out;
}

}  // namespace gnomon::bench
