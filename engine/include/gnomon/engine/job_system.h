#pragma once
// The engine's job system: a fixed pool of worker threads. Gnomon's module receives it through
// gnomon::TaskScheduler; engine code uses parallelFor and TaskGroup directly.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>

#include "gnomon/task_scheduler.h"

namespace gnomon::engine {

namespace detail {
struct JobSystemState;
}

/// N threads of execution: N - 1 background workers plus the thread that created the pool
/// (worker index 0), which runs work while it waits. Threads start in the constructor and stop
/// in the destructor, never per call. Work may be submitted from the owning thread and from
/// inside tasks (nesting never deadlocks: a waiting thread runs queued work). An exception
/// thrown by a task is rethrown to the thread that waits for it (the first one, if several).
class JobSystem final : public gnomon::TaskScheduler {
public:
    /// threadCount 0 means std::thread::hardware_concurrency() (at least 1).
    explicit JobSystem(std::uint32_t threadCount = 0);
    ~JobSystem() override;
    JobSystem(const JobSystem&) = delete;
    JobSystem& operator=(const JobSystem&) = delete;

    /// Threads of execution, including the owner thread.
    std::uint32_t workerCount() const noexcept override;

    /// Calls task(begin, end, worker) over disjoint chunks of at most `grain` indices covering
    /// [0, count) exactly once; returns when all have run. Allocation-free.
    void parallelFor(std::size_t count, std::size_t grain, gnomon::RangeTask task) override;

    /// Index of the calling thread in this pool (0 for the owner and for foreign threads).
    std::uint32_t currentWorker() const noexcept;

private:
    friend class TaskGroup;
    std::unique_ptr<detail::JobSystemState> state_;
};

/// Fork/join: run() queues independent tasks, wait() helps run queued work until all of this
/// group's tasks are done, then rethrows the first exception any of them threw. The destructor
/// waits (and swallows exceptions) if wait() was not called.
class TaskGroup {
public:
    explicit TaskGroup(JobSystem& jobs);
    ~TaskGroup();
    TaskGroup(const TaskGroup&) = delete;
    TaskGroup& operator=(const TaskGroup&) = delete;

    void run(std::function<void()> task);
    void wait();

private:
    struct State;
    JobSystem& jobs_;
    std::unique_ptr<State> state_;
};

}  // namespace gnomon::engine
