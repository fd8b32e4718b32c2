#include "frame_record.h"

#include <algorithm>
#include <functional>

namespace gnomon::walkthrough {
namespace {

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const std::size_t mid = values.size() / 2;
    return values.size() % 2 == 1 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
}

double mrays(std::uint64_t rays, double ms) {
    return ms > 0.0 ? static_cast<double>(rays) / (ms * 1e3) : 0.0;
}

// Applies `reduce` to each field's values over `frames`.
PhaseSummary summarise(const std::vector<const FrameRecord*>& frames,
                       const std::function<double(std::vector<double>)>& reduce) {
    const auto field = [&](const std::function<double(const FrameRecord&)>& get) {
        std::vector<double> values;
        values.reserve(frames.size());
        for (const FrameRecord* f : frames)
            values.push_back(get(*f));
        return reduce(std::move(values));
    };
    PhaseSummary s;
    s.animateMs = field([](const FrameRecord& f) { return f.trace.animateMs; });
    s.updateMs = field([](const FrameRecord& f) { return f.trace.updateMs; });
    s.skinMs = field([](const FrameRecord& f) { return f.trace.skinMs; });
    s.flattenMs = field([](const FrameRecord& f) { return f.trace.flattenMs; });
    s.buildMs = field([](const FrameRecord& f) { return f.trace.module.buildMs; });
    s.eyeMs = field([](const FrameRecord& f) { return f.trace.module.eyeMs; });
    s.shadowMs = field([](const FrameRecord& f) { return f.trace.module.shadowMs; });
    s.shadeMs = field([](const FrameRecord& f) { return f.trace.module.shadeMs; });
    s.uploadMs = field([](const FrameRecord& f) { return f.uploadMs; });
    s.uiMs = field([](const FrameRecord& f) { return f.uiMs; });
    s.presentMs = field([](const FrameRecord& f) { return f.presentMs; });
    s.frameMs = field([](const FrameRecord& f) { return f.frameMs; });
    s.eyeMraysPerS = field(
        [](const FrameRecord& f) { return mrays(f.trace.module.eyeRays, f.trace.module.eyeMs); });
    s.shadowMraysPerS = field([](const FrameRecord& f) {
        return mrays(f.trace.module.shadowQueries, f.trace.module.shadowMs);
    });
    return s;
}

double mean(std::vector<double> values) {
    if (values.empty()) return 0.0;
    double sum = 0.0;
    for (double v : values)
        sum += v;
    return sum / static_cast<double>(values.size());
}

}  // namespace

void FrameHistory::push(const FrameRecord& record) {
    if (ring_.size() < kCapacity) {
        ring_.push_back(record);
    } else {
        ring_[next_] = record;
    }
    next_ = (next_ + 1) % kCapacity;
    count_ = std::min(count_ + 1, kCapacity);
}

const FrameRecord& FrameHistory::last() const {
    return ring_[(next_ + kCapacity - 1) % kCapacity];
}

PhaseSummary FrameHistory::recentMean(std::size_t frames) const {
    frames = std::min(frames, count_);
    std::vector<const FrameRecord*> recent;
    for (std::size_t i = 0; i < frames; ++i) {
        recent.push_back(&ring_[(next_ + kCapacity - 1 - i) % kCapacity]);
    }
    return summarise(recent, mean);
}

const std::vector<float>& FrameHistory::frameTimes() const {
    times_.clear();
    const std::size_t oldest = count_ < kCapacity ? 0 : next_;
    for (std::size_t i = 0; i < count_; ++i) {
        times_.push_back(static_cast<float>(ring_[(oldest + i) % kCapacity].frameMs));
    }
    return times_;
}

PhaseSummary medianSummary(const std::vector<FrameRecord>& frames) {
    std::vector<const FrameRecord*> used;
    for (std::size_t i = frames.size() > 1 ? 1 : 0; i < frames.size(); ++i)
        used.push_back(&frames[i]);
    return summarise(used, median);
}

}  // namespace gnomon::walkthrough
