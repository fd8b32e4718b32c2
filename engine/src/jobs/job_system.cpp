#include "gnomon/engine/job_system.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

// One mutex-guarded intrusive deque holds all published work. A parallelFor publishes a job
// that lives on the caller's stack (so the frame path never allocates); every thread that
// takes it claims chunks with one fetch_add each, and the mutex is taken only to enter and to
// leave the job, not per chunk. Waiting threads run queued work instead of blocking, which is
// what makes nesting deadlock-free: every wait either runs something or sleeps only while the
// work it waits for is already being run by other threads.

namespace gnomon::engine {
namespace detail {

struct WorkNode {
    enum class Kind : std::uint8_t { kRange, kGroupTask };
    explicit WorkNode(Kind k) noexcept : kind(k) {}
    Kind kind;
    bool queued = false;  // guarded by JobSystemState::mutex, as are prev and next
    WorkNode* prev = nullptr;
    WorkNode* next = nullptr;
};

// One parallelFor call. Its chunks are split into one contiguous block per thread, claimed
// from the block's front; a thread whose block is spent takes chunks from the others' blocks.
// Blocks follow the index range, not the grain, so the passes of a frame over the same
// triangles (flatten, eye setup, light setup, binning) hand each thread the same part of the
// arrays whenever the load allows: at 2 threads the grid build ran each setup chunk at half
// speed when the data it read or overwrote had last been in the other core's cache (measured:
// eye setup 0.68 ms at 2 threads against 0.86 at 1; 0.48 once both caches held their half).
// It stays queued while unclaimed chunks remain; whoever first finds it exhausted unqueues
// it, and it is finished once unqueued with no thread still inside it.
struct RangeJob final : WorkNode {
    // Threads beyond this share blocks (by index modulo), which only costs locality.
    static constexpr std::uint32_t kMaxBlocks = 16;
    struct alignas(64) Block {
        std::atomic<std::size_t> next{0};
        std::size_t end = 0;
    };
    RangeJob(std::size_t n, std::size_t g, std::size_t chunks, std::uint32_t threads,
             gnomon::RangeTask t) noexcept
        : WorkNode(Kind::kRange),
          count(n),
          grain(g),
          blockCount(std::uint32_t(std::min<std::size_t>({threads, kMaxBlocks, chunks}))),
          task(t) {
        for (std::uint32_t b = 0; b < blockCount; ++b) {
            blocks[b].next.store(chunks * b / blockCount, std::memory_order_relaxed);
            blocks[b].end = chunks * (b + 1) / blockCount;
        }
    }
    // Claims a chunk, the thread's own block first; false once every block is spent.
    bool claim(std::uint32_t worker, std::size_t& chunk) noexcept {
        const std::uint32_t home = worker % blockCount;
        for (std::uint32_t k = 0; k < blockCount; ++k) {
            Block& b = blocks[(home + k) % blockCount];
            if (b.next.load(std::memory_order_relaxed) >= b.end) continue;
            chunk = b.next.fetch_add(1, std::memory_order_relaxed);
            if (chunk < b.end) return true;
        }
        return false;
    }
    bool exhausted() const noexcept {
        for (std::uint32_t b = 0; b < blockCount; ++b)
            if (blocks[b].next.load(std::memory_order_relaxed) < blocks[b].end) return false;
        return true;
    }
    const std::size_t count;
    const std::size_t grain;
    const std::uint32_t blockCount;
    const gnomon::RangeTask task;
    std::array<Block, kMaxBlocks> blocks;
    std::atomic<bool> failed{false};  // once set, unclaimed chunks are skipped
    std::exception_ptr error;         // written only by the thread that set `failed`
    std::uint32_t engaged = 0;        // threads other than the caller inside runChunks; guarded
};

// What a TaskGroup shares with the pool; every field is guarded by JobSystemState::mutex.
struct GroupSync {
    std::uint32_t pending = 0;  // tasks queued or running
    std::exception_ptr error;   // the first exception a task threw since the last wait()
};

struct GroupTask final : WorkNode {
    GroupTask(std::function<void()> f, GroupSync* g) noexcept
        : WorkNode(Kind::kGroupTask), fn(std::move(f)), group(g) {}
    std::function<void()> fn;
    GroupSync* group;
};

struct JobSystemState;

namespace {

// Per-thread identity, scoped to one pool: a background worker of pool A is a foreign thread
// (index 0) to pool B. Only background workers set it; owners keep the zero default.
struct ThreadIdentity {
    const JobSystemState* pool = nullptr;
    std::uint32_t index = 0;
};
thread_local ThreadIdentity tIdentity;

}  // namespace

struct JobSystemState {
    std::uint32_t workerCount = 1;
    std::thread::id owner;
    std::vector<std::thread> threads;

    std::mutex mutex;
    std::condition_variable workCv;  // idle background workers sleep here
    std::condition_variable doneCv;  // threads waiting for their own work sleep here
    WorkNode* head = nullptr;        // oldest
    WorkNode* tail = nullptr;        // newest
    std::uint32_t idleWorkers = 0;
    std::uint32_t sleepingWaiters = 0;
    bool stopping = false;
    // Bumped, under the mutex, whenever something a sleeper waits for may have happened: work
    // queued, a thread leaving a job, a group task done. A thread about to sleep first spins
    // on it for a while without the lock (spinUntilEvent): a frame is a chain of short
    // parallelFors, and waking a sleeping thread through the kernel (and, on a VM, the
    // hypervisor) cost more than some of the jobs it woke it for.
    std::atomic<std::uint64_t> events{0};
    // Only while every thread has a core of its own: with more threads than cores a spinner
    // takes the core from a thread with work (8 workers on 2 cores lost 10-20% of a frame).
    bool spin = false;

    void bump() noexcept { events.fetch_add(1, std::memory_order_release); }

    // Releases the lock and spins until `events` moves past `seen` or the spin budget is spent
    // (about 30 us at the pause's latency here); relocks either way. The caller re-checks its
    // condition and sleeps as before if nothing changed.
    void spinUntilEvent(std::unique_lock<std::mutex>& lock, std::uint64_t seen) {
        constexpr int kSpins = 4000;
        lock.unlock();
        for (int i = 0; i < kSpins && events.load(std::memory_order_acquire) == seen; ++i) {
#if defined(__x86_64__) || defined(__i386__)
            _mm_pause();
#else
            std::this_thread::yield();
#endif
        }
        lock.lock();
    }

    std::uint32_t indexOfCaller() const noexcept {
        return tIdentity.pool == this ? tIdentity.index : 0;
    }

    // A foreign thread runs nothing itself while background workers exist: it would run as
    // index 0, which the owner may be using at that moment. With no background workers it
    // must run the work, and index 0 is the only index there is.
    bool callerMayRunWork() const noexcept {
        return tIdentity.pool == this || std::this_thread::get_id() == owner || workerCount == 1;
    }

    void pushBack(WorkNode& node) noexcept {
        node.prev = tail;
        node.next = nullptr;
        (tail ? tail->next : head) = &node;
        tail = &node;
        node.queued = true;
        bump();
    }

    void remove(WorkNode& node) noexcept {
        (node.prev ? node.prev->next : head) = node.next;
        (node.next ? node.next->prev : tail) = node.prev;
        node.prev = node.next = nullptr;
        node.queued = false;
    }

    // Called after unlocking, with counts read under the lock. A worker sleeps only after
    // seeing the queue empty under the lock, so a push either finds some worker awake (it
    // drains the queue before sleeping again) or counts it idle and wakes one: a stale count
    // costs a spare or late wake-up, never a stranded item.
    void wake(std::uint32_t idle, std::uint32_t waiters, std::size_t wanted) {
        if (wanted == 0) return;
        if (wanted >= idle) {
            if (idle > 0) workCv.notify_all();
            // Threads blocked in a wait are otherwise idle cores: let them help.
            if (wanted > idle && waiters > 0) doneCv.notify_all();
        } else {
            for (std::size_t i = 0; i < wanted; ++i)
                workCv.notify_one();
        }
    }

    static void runChunks(RangeJob& job, std::uint32_t worker) noexcept {
        std::size_t chunk;
        while (job.claim(worker, chunk)) {
            if (job.failed.load(std::memory_order_relaxed)) continue;
            const std::size_t begin = chunk * job.grain;
            const std::size_t end = begin + std::min(job.grain, job.count - begin);
            try {
                job.task(begin, end, worker);
            } catch (...) {
                if (!job.failed.exchange(true, std::memory_order_relaxed))
                    job.error = std::current_exception();
            }
        }
    }

    // Runs one piece of queued work. Idle workers take the oldest item (the biggest, for load
    // balance); waiters take the newest, usually their own descendants, which keeps the stack
    // of nested helping shallow. Lock held on entry and on return; released while running.
    void runOne(std::unique_lock<std::mutex>& lock, std::uint32_t worker, bool newest) {
        WorkNode& node = newest ? *tail : *head;
        if (node.kind == WorkNode::Kind::kRange) {
            auto& job = static_cast<RangeJob&>(node);
            if (job.exhausted()) {
                remove(job);
                bump();
                if (job.engaged == 0 && sleepingWaiters > 0) doneCv.notify_all();
                return;
            }
            ++job.engaged;
            lock.unlock();
            runChunks(job, worker);
            lock.lock();
            if (job.queued) remove(job);  // our last claim failed: nothing is left to claim
            bump();
            if (--job.engaged == 0 && sleepingWaiters > 0) doneCv.notify_all();
            // The caller may return (ending the job's life) as soon as the lock is released.
            return;
        }
        auto* task = static_cast<GroupTask*>(&node);
        remove(*task);
        GroupSync* group = task->group;
        lock.unlock();
        std::exception_ptr error;
        try {
            task->fn();
        } catch (...) {
            error = std::current_exception();
        }
        delete task;  // captures are destroyed outside the lock
        lock.lock();
        if (error && !group->error) group->error = std::move(error);
        bump();
        if (--group->pending == 0 && sleepingWaiters > 0) doneCv.notify_all();
    }

    // The task that waits stays suspended on this thread's stack while the thread runs other
    // work under the same worker index, so per-worker scratch must not be held across a
    // nested parallelFor or wait().
    template <class Done>
    void waitUntil(std::unique_lock<std::mutex>& lock, Done done, std::uint32_t worker,
                   bool mayRun) {
        bool spun = false;
        while (!done()) {
            if (mayRun && tail) {
                runOne(lock, worker, /*newest=*/true);
                spun = false;
                continue;
            }
            if (spin && !spun) {
                spun = true;
                spinUntilEvent(lock, events.load(std::memory_order_relaxed));
                continue;
            }
            spun = false;
            ++sleepingWaiters;
            doneCv.wait(lock);
            --sleepingWaiters;
        }
    }

    void workerMain(std::uint32_t index) {
        tIdentity = {this, index};
        std::unique_lock lock(mutex);
        bool spun = false;
        for (;;) {
            if (head) {
                runOne(lock, index, /*newest=*/false);
                spun = false;
                continue;
            }
            if (stopping) return;
            if (spin && !spun) {
                spun = true;
                spinUntilEvent(lock, events.load(std::memory_order_relaxed));
                continue;
            }
            spun = false;
            ++idleWorkers;
            workCv.wait(lock);
            --idleWorkers;
        }
    }

    void stopAndJoin() noexcept {
        {
            std::lock_guard lock(mutex);
            stopping = true;
            bump();
        }
        workCv.notify_all();
        for (std::thread& t : threads)
            t.join();
        threads.clear();
    }
};

}  // namespace detail

JobSystem::JobSystem(std::uint32_t threadCount)
    : state_(std::make_unique<detail::JobSystemState>()) {
    if (threadCount == 0) threadCount = std::max(1u, std::thread::hardware_concurrency());
    detail::JobSystemState& s = *state_;
    s.workerCount = threadCount;
    s.spin = threadCount <= std::max(1u, std::thread::hardware_concurrency());
    s.owner = std::this_thread::get_id();
    s.threads.reserve(threadCount - 1);
    try {
        for (std::uint32_t i = 1; i < threadCount; ++i)
            s.threads.emplace_back([&s, i] { s.workerMain(i); });
    } catch (...) {
        s.stopAndJoin();
        throw;
    }
}

JobSystem::~JobSystem() {
    state_->stopAndJoin();
}

std::uint32_t JobSystem::workerCount() const noexcept {
    return state_->workerCount;
}

std::uint32_t JobSystem::currentWorker() const noexcept {
    return state_->indexOfCaller();
}

void JobSystem::parallelFor(std::size_t count, std::size_t grain, gnomon::RangeTask task) {
    if (count == 0) return;
    if (grain == 0) grain = 1;
    detail::JobSystemState& s = *state_;
    const std::size_t chunks = count / grain + (count % grain != 0 ? 1 : 0);
    const std::uint32_t worker = s.indexOfCaller();
    if (chunks == 1 || s.workerCount == 1) {
        for (std::size_t chunk = 0; chunk < chunks; ++chunk) {
            const std::size_t begin = chunk * grain;  // never past count, so never overflows
            task(begin, begin + std::min(grain, count - begin), worker);
        }
        return;
    }

    detail::RangeJob job(count, grain, chunks, s.workerCount, task);
    const bool mayRun = s.callerMayRunWork();
    std::unique_lock lock(s.mutex);
    s.pushBack(job);
    const std::uint32_t idle = s.idleWorkers;
    const std::uint32_t waiters = s.sleepingWaiters;
    lock.unlock();
    s.wake(idle, waiters, mayRun ? chunks - 1 : chunks);

    if (mayRun) s.runChunks(job, worker);
    lock.lock();
    if (mayRun && job.queued) s.remove(job);
    // Rethrowing before other threads leave their chunks would end `job` under them.
    s.waitUntil(
        lock, [&job] { return !job.queued && job.engaged == 0; }, worker, mayRun);
    lock.unlock();
    if (job.error) std::rethrow_exception(job.error);
}

struct TaskGroup::State : detail::GroupSync {};

TaskGroup::TaskGroup(JobSystem& jobs) : jobs_(jobs), state_(std::make_unique<State>()) {}

TaskGroup::~TaskGroup() {
    try {
        wait();
    } catch (...) {  // NOLINT(bugprone-empty-catch): documented: the destructor swallows
    }
}

void TaskGroup::run(std::function<void()> task) {
    detail::JobSystemState& s = *jobs_.state_;
    auto* node = new detail::GroupTask(std::move(task), state_.get());
    std::unique_lock lock(s.mutex);
    s.pushBack(*node);
    ++state_->pending;
    const std::uint32_t idle = s.idleWorkers;
    const std::uint32_t waiters = s.sleepingWaiters;
    lock.unlock();
    s.wake(idle, waiters, 1);
}

void TaskGroup::wait() {
    detail::JobSystemState& s = *jobs_.state_;
    std::unique_lock lock(s.mutex);
    s.waitUntil(
        lock, [this] { return state_->pending == 0; }, s.indexOfCaller(), s.callerMayRunWork());
    std::exception_ptr error = std::exchange(state_->error, nullptr);
    lock.unlock();
    if (error) std::rethrow_exception(error);
}

}  // namespace gnomon::engine
