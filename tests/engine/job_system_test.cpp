// JobSystem: coverage, worker identity, nesting, exceptions and shutdown, at 1, 2, 3, 8 and 64
// threads (64 oversubscribes the machine on purpose: preemption mid-chunk shakes out races).

#include "gnomon/engine/job_system.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <limits>
#include <memory>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

// Heap allocations made by any thread while counting is on: the parallelFor path must make
// none (the counter replaces operator new for this binary).
#include "count_allocations.h"

namespace gnomon::engine {
namespace {

using namespace std::chrono_literals;

// A hang is a failure, not a stuck test run: the body runs on its own thread (which therefore
// owns any pool it creates) and the process exits if it has not finished in a generous time.
template <class Body>
void withWatchdog(Body body) {
    auto done = std::async(std::launch::async, body);
    if (done.wait_for(120s) != std::future_status::ready) {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::fprintf(stderr, "FAILED: %s.%s hung (watchdog expired)\n", info->test_suite_name(),
                     info->name());
        std::fflush(stderr);
        std::_Exit(EXIT_FAILURE);
    }
    done.get();
}

class JobSystemTest : public ::testing::TestWithParam<std::uint32_t> {
protected:
    std::uint32_t threads() const { return GetParam(); }
};

TEST_P(JobSystemTest, ReportsRequestedWorkerCountAndOwnerIsWorkerZero) {
    withWatchdog([&] {
        JobSystem jobs(threads());
        EXPECT_EQ(jobs.workerCount(), threads());
        EXPECT_EQ(jobs.currentWorker(), 0u);
    });
}

TEST_P(JobSystemTest, EveryIndexRunsExactlyOnceInChunksOfAtMostGrain) {
    withWatchdog([&] {
        JobSystem jobs(threads());
        const std::size_t counts[] = {0, 1, 2, 3, 7, 63, 64, 65, 1000, 4097};
        const std::size_t grains[] = {0, 1, 2, 3, 64, 1000, 5000};
        for (std::size_t count : counts) {
            for (std::size_t grain : grains) {
                std::vector<std::atomic<int>> hits(count);
                std::atomic<int> badChunks{0};
                const std::size_t maxLen = std::max<std::size_t>(grain, 1);
                jobs.parallelFor(count, grain, [&](std::size_t b, std::size_t e, std::uint32_t) {
                    if (b >= e || e > count || e - b > maxLen) {
                        badChunks.fetch_add(1);
                        return;
                    }
                    for (std::size_t i = b; i < e; ++i)
                        hits[i].fetch_add(1);
                });
                EXPECT_EQ(badChunks.load(), 0) << "count " << count << " grain " << grain;
                std::size_t wrong = 0;
                for (auto& h : hits)
                    wrong += h.load() != 1;
                EXPECT_EQ(wrong, 0u) << "count " << count << " grain " << grain;
            }
        }
    });
}

// Chunk bounds near SIZE_MAX: begin + grain must not wrap around.
TEST_P(JobSystemTest, GrainNearSizeMaxSplitsWithoutOverflow) {
    withWatchdog([&] {
        JobSystem jobs(threads());
        constexpr std::size_t kMax = std::numeric_limits<std::size_t>::max();
        std::mutex mutex;
        std::vector<std::pair<std::size_t, std::size_t>> chunks;
        jobs.parallelFor(kMax, kMax - 1, [&](std::size_t b, std::size_t e, std::uint32_t) {
            std::lock_guard lock(mutex);
            chunks.emplace_back(b, e);
        });
        std::sort(chunks.begin(), chunks.end());
        const std::vector<std::pair<std::size_t, std::size_t>> expected = {{0, kMax - 1},
                                                                           {kMax - 1, kMax}};
        EXPECT_EQ(chunks, expected);
    });
}

TEST_P(JobSystemTest, ConcurrentChunksNeverShareAWorkerIndex) {
    withWatchdog([&] {
        JobSystem jobs(threads());
        const std::uint32_t n = jobs.workerCount();
        std::vector<std::atomic<bool>> busy(n);
        std::atomic<int> outOfRange{0}, shared{0}, wrongIdentity{0};
        for (int round = 0; round < 20; ++round) {
            jobs.parallelFor(512, 1, [&](std::size_t, std::size_t, std::uint32_t w) {
                if (w >= n) {
                    outOfRange.fetch_add(1);
                    return;
                }
                if (jobs.currentWorker() != w) wrongIdentity.fetch_add(1);
                if (busy[w].exchange(true)) shared.fetch_add(1);
                std::this_thread::yield();  // widen the window for an overlapping chunk
                busy[w].store(false);
            });
        }
        EXPECT_EQ(outOfRange.load(), 0);
        EXPECT_EQ(shared.load(), 0);
        EXPECT_EQ(wrongIdentity.load(), 0);
    });
}

// A barrier inside the chunks: it only opens if all N threads run a chunk at the same time,
// so it proves the pool really has N concurrent threads of execution with distinct indices.
TEST_P(JobSystemTest, AllThreadsRunConcurrently) {
    withWatchdog([&] {
        JobSystem jobs(threads());
        const std::uint32_t n = jobs.workerCount();
        std::atomic<std::uint32_t> arrived{0};
        std::vector<std::atomic<int>> seen(n);
        jobs.parallelFor(n, 1, [&](std::size_t, std::size_t, std::uint32_t w) {
            seen[w].fetch_add(1);
            arrived.fetch_add(1);
            while (arrived.load() < n)
                std::this_thread::yield();
        });
        for (std::uint32_t w = 0; w < n; ++w)
            EXPECT_EQ(seen[w].load(), 1) << "worker " << w;
    });
}

// Locality: the chunks are cut into one contiguous block per thread and each thread starts at
// the front of its own, so passes over the same array give a thread the same part of it. The
// barrier in each thread's first chunk keeps every block unspent until all threads claimed.
TEST_P(JobSystemTest, EachThreadStartsAtTheFrontOfItsOwnBlock) {
    if (threads() > 16) GTEST_SKIP() << "beyond 16 threads blocks are shared";
    withWatchdog([&] {
        JobSystem jobs(threads());
        const std::uint32_t n = jobs.workerCount();
        constexpr std::size_t kPerThread = 4;
        std::atomic<std::uint32_t> arrived{0};
        std::vector<std::size_t> first(n, std::numeric_limits<std::size_t>::max());
        jobs.parallelFor(n * kPerThread, 1, [&](std::size_t b, std::size_t, std::uint32_t w) {
            if (first[w] != std::numeric_limits<std::size_t>::max()) return;
            first[w] = b;
            arrived.fetch_add(1);
            while (arrived.load() < n)
                std::this_thread::yield();
        });
        for (std::uint32_t w = 0; w < n; ++w)
            EXPECT_EQ(first[w], w * kPerThread) << "worker " << w;
    });
}

// A thread stuck in one chunk of its block does not strand the rest of the block: the others
// take it over (the chunk at index 0 waits until every other chunk has run).
TEST_P(JobSystemTest, OtherThreadsTakeOverTheBlockOfAThreadThatIsBusy) {
    if (threads() < 2) GTEST_SKIP() << "one thread runs the chunks in order";
    withWatchdog([&] {
        JobSystem jobs(threads());
        constexpr std::size_t kChunks = 1000;
        std::atomic<std::size_t> done{0};
        jobs.parallelFor(kChunks, 1, [&](std::size_t b, std::size_t, std::uint32_t) {
            if (b == 0)
                while (done.load() < kChunks - 1)
                    std::this_thread::yield();
            done.fetch_add(1);
        });
        EXPECT_EQ(done.load(), kChunks);
    });
}

TEST_P(JobSystemTest, ParallelSumOfTenMillionIndicesMatchesClosedForm) {
    withWatchdog([&] {
        JobSystem jobs(threads());
        constexpr std::uint64_t kCount = 10'000'000;
        // Per-worker partial sums without atomics: relies on the index-exclusivity contract.
        std::vector<std::uint64_t> partial(jobs.workerCount(), 0);
        jobs.parallelFor(kCount, 4096, [&](std::size_t b, std::size_t e, std::uint32_t w) {
            std::uint64_t s = 0;
            for (std::size_t i = b; i < e; ++i)
                s += i;
            partial[w] += s;
        });
        std::uint64_t total = 0;
        for (std::uint64_t p : partial)
            total += p;
        EXPECT_EQ(total, kCount * (kCount - 1) / 2);
    });
}

TEST_P(JobSystemTest, NestedParallelForCompletes) {
    withWatchdog([&] {
        JobSystem jobs(threads());
        constexpr std::size_t kOuter = 24, kMid = 9, kInner = 37;
        std::vector<std::atomic<int>> hits(kOuter * kMid * kInner);
        jobs.parallelFor(kOuter, 1, [&](std::size_t ob, std::size_t oe, std::uint32_t) {
            for (std::size_t o = ob; o < oe; ++o) {
                jobs.parallelFor(kMid, 2, [&](std::size_t mb, std::size_t me, std::uint32_t) {
                    for (std::size_t m = mb; m < me; ++m) {
                        jobs.parallelFor(kInner, 5,
                                         [&](std::size_t b, std::size_t e, std::uint32_t) {
                                             for (std::size_t i = b; i < e; ++i)
                                                 hits[(o * kMid + m) * kInner + i].fetch_add(1);
                                         });
                    }
                });
            }
        });
        std::size_t wrong = 0;
        for (auto& h : hits)
            wrong += h.load() != 1;
        EXPECT_EQ(wrong, 0u);
    });
}

TEST_P(JobSystemTest, TaskGroupRunsEveryTaskOnceAndIsReusable) {
    withWatchdog([&] {
        JobSystem jobs(threads());
        TaskGroup group(jobs);
        group.wait();  // nothing queued: returns at once
        for (int round = 0; round < 3; ++round) {
            std::vector<std::atomic<int>> hits(300);
            for (std::size_t i = 0; i < hits.size(); ++i)
                group.run([&hits, i] { ++hits[i]; });
            group.wait();
            std::size_t wrong = 0;
            for (auto& h : hits)
                wrong += h.load() != 1;
            EXPECT_EQ(wrong, 0u) << "round " << round;
        }
    });
}

TEST_P(JobSystemTest, TaskGroupInsideParallelForAndParallelForInsideTaskGroup) {
    withWatchdog([&] {
        JobSystem jobs(threads());
        constexpr std::size_t kOuter = 16, kTasks = 5, kInner = 50;
        std::vector<std::atomic<int>> a(kOuter * kTasks), b(kTasks * kInner);
        jobs.parallelFor(kOuter, 1, [&](std::size_t ob, std::size_t oe, std::uint32_t) {
            for (std::size_t o = ob; o < oe; ++o) {
                TaskGroup group(jobs);
                for (std::size_t t = 0; t < kTasks; ++t)
                    group.run([&, o, t] { ++a[o * kTasks + t]; });
                group.wait();
            }
        });
        TaskGroup group(jobs);
        for (std::size_t t = 0; t < kTasks; ++t) {
            group.run([&, t] {
                jobs.parallelFor(kInner, 3, [&, t](std::size_t ib, std::size_t ie, std::uint32_t) {
                    for (std::size_t i = ib; i < ie; ++i)
                        ++b[t * kInner + i];
                });
            });
        }
        group.wait();
        std::size_t wrong = 0;
        for (auto& h : a)
            wrong += h.load() != 1;
        for (auto& h : b)
            wrong += h.load() != 1;
        EXPECT_EQ(wrong, 0u);
    });
}

// Recursive fork/join over nested groups (a tree of about 2,000 tasks), checked against the
// iterative Fibonacci value.
std::uint64_t fibTasks(JobSystem& jobs, unsigned n) {
    if (n < 2) return n;
    std::uint64_t left = 0;
    TaskGroup group(jobs);
    group.run([&] { left = fibTasks(jobs, n - 1); });
    const std::uint64_t right = fibTasks(jobs, n - 2);
    group.wait();
    return left + right;
}

TEST_P(JobSystemTest, RecursiveTaskGroupsComplete) {
    withWatchdog([&] {
        JobSystem jobs(threads());
        std::uint64_t a = 0, b = 1;
        for (int i = 0; i < 16; ++i)
            b = std::exchange(a, b) + b;
        EXPECT_EQ(fibTasks(jobs, 16), a);
        EXPECT_EQ(a, 987u);
    });
}

TEST_P(JobSystemTest, ChunkExceptionReachesCallerAfterInFlightChunksAndPoolStaysUsable) {
    withWatchdog([&] {
        JobSystem jobs(threads());
        std::atomic<int> inFlight{0}, stillRunningAtThrow{0};
        try {
            jobs.parallelFor(1000, 4, [&](std::size_t b, std::size_t e, std::uint32_t) {
                struct Guard {
                    std::atomic<int>& n;
                    ~Guard() { n.fetch_sub(1); }
                } guard{inFlight};
                inFlight.fetch_add(1);
                std::this_thread::yield();
                if (b <= 537 && 537 < e) throw std::runtime_error("chunk 537");
            });
            ADD_FAILURE() << "parallelFor returned normally";
        } catch (const std::runtime_error& e) {
            EXPECT_STREQ(e.what(), "chunk 537");
            stillRunningAtThrow = inFlight.load();
        }
        EXPECT_EQ(stillRunningAtThrow.load(), 0);

        // Several chunks throw: exactly one of their exceptions arrives.
        try {
            jobs.parallelFor(64, 1, [](std::size_t b, std::size_t, std::uint32_t) {
                if (b % 3 == 0) throw std::runtime_error(std::to_string(b));
            });
            ADD_FAILURE() << "parallelFor returned normally";
        } catch (const std::runtime_error& e) {
            EXPECT_EQ(std::stoul(e.what()) % 3, 0u);
        }

        std::vector<std::atomic<int>> hits(777);
        jobs.parallelFor(hits.size(), 10, [&](std::size_t b, std::size_t e, std::uint32_t) {
            for (std::size_t i = b; i < e; ++i)
                ++hits[i];
        });
        std::size_t wrong = 0;
        for (auto& h : hits)
            wrong += h.load() != 1;
        EXPECT_EQ(wrong, 0u);
    });
}

TEST_P(JobSystemTest, NestedExceptionPropagatesThroughOuterParallelFor) {
    withWatchdog([&] {
        JobSystem jobs(threads());
        EXPECT_THROW(jobs.parallelFor(8, 1,
                                      [&](std::size_t ob, std::size_t, std::uint32_t) {
                                          jobs.parallelFor(
                                              16, 1,
                                              [ob](std::size_t b, std::size_t, std::uint32_t) {
                                                  if (ob == 5 && b == 11)
                                                      throw std::logic_error("inner");
                                              });
                                      }),
                     std::logic_error);
    });
}

TEST_P(JobSystemTest, TaskExceptionReachesWaitAndDestructorSwallows) {
    withWatchdog([&] {
        JobSystem jobs(threads());
        std::atomic<int> ran{0};
        {
            TaskGroup group(jobs);
            for (int i = 0; i < 20; ++i) {
                group.run([&ran, i] {
                    ++ran;
                    if (i == 13) throw std::runtime_error("task 13");
                });
            }
            try {
                group.wait();
                ADD_FAILURE() << "wait() returned normally";
            } catch (const std::runtime_error& e) {
                EXPECT_STREQ(e.what(), "task 13");
            }
            EXPECT_EQ(ran.load(), 20);  // the other tasks were not dropped
            group.run([&ran] { ++ran; });
            group.wait();  // the error was consumed by the first wait()
            EXPECT_EQ(ran.load(), 21);
        }
        {
            TaskGroup group(jobs);
            group.run([&ran] {
                ++ran;
                throw std::runtime_error("never observed");
            });
        }  // destructor waits and swallows
        EXPECT_EQ(ran.load(), 22);
    });
}

TEST_P(JobSystemTest, ParallelForFromForeignThreadCompletes) {
    withWatchdog([&] {
        JobSystem jobs(threads());
        std::vector<std::atomic<int>> hits(1000);
        std::atomic<std::uint32_t> foreignWorker{99};
        std::thread foreign([&] {
            foreignWorker = jobs.currentWorker();
            jobs.parallelFor(hits.size(), 7, [&](std::size_t b, std::size_t e, std::uint32_t) {
                for (std::size_t i = b; i < e; ++i)
                    ++hits[i];
            });
            TaskGroup group(jobs);
            group.run([&] { ++hits[0]; });
            group.wait();
        });
        foreign.join();
        EXPECT_EQ(foreignWorker.load(), 0u);
        std::size_t wrong = hits[0].load() != 2;
        for (std::size_t i = 1; i < hits.size(); ++i)
            wrong += hits[i].load() != 1;
        EXPECT_EQ(wrong, 0u);
    });
}

// Worker identity belongs to one pool: a background worker of `a` is a foreign thread to `b`.
TEST_P(JobSystemTest, WorkerIdentityIsScopedToItsPool) {
    withWatchdog([&] {
        JobSystem a(threads());
        JobSystem b(2);
        std::atomic<int> wrong{0};
        a.parallelFor(64, 1, [&](std::size_t, std::size_t, std::uint32_t w) {
            if (a.currentWorker() != w || b.currentWorker() != 0) wrong.fetch_add(1);
        });
        EXPECT_EQ(wrong.load(), 0);
    });
}

TEST_P(JobSystemTest, SteadyStateParallelForDoesNotAllocate) {
    if (!testing::kCountsAllocations) GTEST_SKIP() << "sanitizer build: operator new not counted";
    withWatchdog([&] {
        JobSystem jobs(threads());
        std::vector<std::atomic<int>> hits(10'000);
        auto body = [&](std::size_t b, std::size_t e, std::uint32_t) {
            for (std::size_t i = b; i < e; ++i)
                hits[i].fetch_add(1, std::memory_order_relaxed);
        };
        jobs.parallelFor(hits.size(), 64, body);  // warm-up
        testing::AllocationCount::begin();
        for (int round = 0; round < 50; ++round)
            jobs.parallelFor(hits.size(), 64, body);
        EXPECT_EQ(testing::AllocationCount::end(), 0u);
        EXPECT_EQ(hits[0].load(), 51);
        EXPECT_EQ(hits.back().load(), 51);
    });
}

TEST_P(JobSystemTest, DestructorWithIdleWorkersReturns) {
    withWatchdog([&] {
        for (int i = 0; i < 10; ++i) {
            JobSystem idle(threads());  // never used
        }
        for (int i = 0; i < 10; ++i) {
            JobSystem used(threads());
            std::atomic<int> n{0};
            used.parallelFor(100, 1, [&](std::size_t, std::size_t, std::uint32_t) { ++n; });
            EXPECT_EQ(n.load(), 100);
        }
    });
}

INSTANTIATE_TEST_SUITE_P(Threads, JobSystemTest, ::testing::Values(1u, 2u, 3u, 8u, 64u),
                         [](const ::testing::TestParamInfo<std::uint32_t>& info) {
                             return "T" + std::to_string(info.param);
                         });

TEST(JobSystemDefault, ZeroMeansHardwareThreads) {
    withWatchdog([] {
        JobSystem jobs;
        EXPECT_EQ(jobs.workerCount(), std::max(1u, std::thread::hardware_concurrency()));
    });
}

}  // namespace
}  // namespace gnomon::engine
