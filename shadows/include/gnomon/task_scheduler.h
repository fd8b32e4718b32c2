#pragma once
// The only way Gnomon runs work in parallel: the host engine implements this interface over
// its own job system (the Jolt model: the scheduler is passed per call, no global pool).

#include <cstddef>
#include <cstdint>

#include "gnomon/function_ref.h"

namespace gnomon {

/// Work over the index range [begin, end), run on worker `worker` (< workerCount()).
/// The worker index lets the task use per-worker scratch without locks.
using RangeTask = FunctionRef<void(std::size_t begin, std::size_t end, std::uint32_t worker)>;

/// Implementer's guide:
/// - parallelFor calls `task` on disjoint subranges that together cover [0, count) exactly
///   once, each at most `grain` long (grain 0 means 1), and returns only when all are done;
/// - two subranges running at the same moment never see the same worker index (a thread
///   that waits inside a task may run other subranges under its own index meanwhile, so a
///   task must not hold per-worker scratch across a nested parallelFor);
/// - the calling thread may (and should) run subranges itself while it waits;
/// - tasks passed by Gnomon never throw;
/// - not required, but measured: a frame is a chain of parallelFors over the same triangle
///   arrays with different grains, and a scheduler that gives each thread the same part of
///   the index range in every call (a contiguous block per thread, stolen from only when its
///   owner is done, as gnomon::engine::JobSystem does) keeps those arrays in that thread's
///   cache: at 2 threads on the courtyard the grid build ran 1.2x and the frame 1.13x faster
///   than with chunks handed out in one shared order.
class TaskScheduler {
public:
    virtual ~TaskScheduler() = default;

    /// Number of distinct worker indices tasks may receive; at least 1.
    virtual std::uint32_t workerCount() const noexcept = 0;

    /// Runs task over [0, count) in chunks of at most `grain` indices; blocks until done.
    virtual void parallelFor(std::size_t count, std::size_t grain, RangeTask task) = 0;
};

/// A scheduler that runs everything on the calling thread: the reference for determinism.
class SerialScheduler final : public TaskScheduler {
public:
    std::uint32_t workerCount() const noexcept override { return 1; }
    void parallelFor(std::size_t count, std::size_t grain, RangeTask task) override {
        if (grain == 0) grain = 1;
        for (std::size_t b = 0; b < count; b += grain)
            task(b, b + grain < count ? b + grain : count, 0);
    }
};

}  // namespace gnomon
