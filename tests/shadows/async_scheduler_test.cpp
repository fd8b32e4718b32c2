// The scheduler hook works with a scheduler unlike engine/'s JobSystem (a fixed pool of threads
// with queues, the owner as worker 0, chunks of exactly `grain`): AsyncScheduler starts its
// helpers with std::async on every call, claims chunks from the end of the range, makes them
// half the grain, and hands out worker ids from a small pool in whatever order they come back.
// Frames rendered through it (renderFrame and renderShadowMasks) are byte-identical to
// SerialScheduler's.

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstring>
#include <future>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "gnomon/shadow_system.h"
#include "hybrid_frames.h"
#include "test_scenes.h"

namespace gnomon::testing {
namespace {

class AsyncScheduler final : public TaskScheduler {
public:
    explicit AsyncScheduler(std::uint32_t ids) : ids_(ids) {
        for (std::uint32_t i = 0; i < ids; ++i)
            free_.push_back(ids - 1 - i);  // a stack: id 0 is handed out first, then reused
    }

    std::uint32_t workerCount() const noexcept override { return ids_; }

    void parallelFor(std::size_t count, std::size_t grain, RangeTask task) override {
        if (count == 0) return;
        const std::size_t chunk =
            std::max<std::size_t>(1, (std::max<std::size_t>(1, grain) + 1) / 2);
        const std::size_t chunks = (count + chunk - 1) / chunk;
        std::atomic<std::size_t> left{chunks};  // chunks are claimed from the last one down
        auto run = [&](std::uint32_t id) {
            for (;;) {
                std::size_t k = left.load();
                while (k > 0 && !left.compare_exchange_weak(k, k - 1)) {
                }
                if (k == 0) return;
                const std::size_t begin = (k - 1) * chunk;
                task(begin, std::min(count, begin + chunk), id);
            }
        };

        // The calling thread takes part under an id of its own: the one it holds if it is
        // already inside one of this scheduler's tasks (a nested call), else one from the pool.
        const bool nested = current_ == this;
        const std::uint32_t own = nested ? currentId_ : acquire();
        std::vector<std::future<void>> helpers;
        for (std::size_t h = 1; h < chunks; ++h) {
            std::uint32_t id;
            if (!tryAcquire(id)) break;  // every id busy: the threads that hold them do the work
            try {
                helpers.push_back(std::async(std::launch::async, [this, &run, id] {
                    current_ = this;
                    currentId_ = id;
                    run(id);
                    release(id);
                }));
            } catch (const std::system_error&) {
                release(id);  // no thread for it: the others take its share
                break;
            }
        }
        const AsyncScheduler* outer = current_;
        const std::uint32_t outerId = currentId_;
        current_ = this;
        currentId_ = own;
        run(own);
        current_ = outer;
        currentId_ = outerId;
        for (std::future<void>& f : helpers)
            f.get();
        if (!nested) release(own);
    }

private:
    std::uint32_t acquire() {
        std::unique_lock<std::mutex> lock(mutex_);
        available_.wait(lock, [&] { return !free_.empty(); });
        const std::uint32_t id = free_.back();
        free_.pop_back();
        return id;
    }
    bool tryAcquire(std::uint32_t& id) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (free_.empty()) return false;
        id = free_.back();
        free_.pop_back();
        return true;
    }
    void release(std::uint32_t id) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            free_.push_back(id);
        }
        available_.notify_one();
    }

    const std::uint32_t ids_;
    std::mutex mutex_;
    std::condition_variable available_;
    std::vector<std::uint32_t> free_;
    static thread_local const AsyncScheduler* current_;
    static thread_local std::uint32_t currentId_;
};
thread_local const AsyncScheduler* AsyncScheduler::current_ = nullptr;
thread_local std::uint32_t AsyncScheduler::currentId_ = 0;

// The contract of gnomon/task_scheduler.h, checked from inside the tasks.
struct ContractProbe {
    explicit ContractProbe(std::size_t count, std::uint32_t workers) : seen(count), busy(workers) {}
    std::vector<std::atomic<int>> seen;
    std::vector<std::atomic<bool>> busy;
    std::atomic<int> longChunks{0}, badIds{0}, sharedIds{0};

    void run(std::size_t b, std::size_t e, std::uint32_t w, std::size_t grain) {
        if (w >= busy.size()) {
            ++badIds;
            return;
        }
        if (busy[w].exchange(true)) ++sharedIds;
        if (e - b > std::max<std::size_t>(1, grain)) ++longChunks;
        for (std::size_t i = b; i < e; ++i)
            ++seen[i];
        std::this_thread::yield();  // gives a concurrent chunk the chance to collide
        busy[w] = false;
    }
    void expectCovered() const {
        for (std::size_t i = 0; i < seen.size(); ++i)
            ASSERT_EQ(seen[i].load(), 1) << "index " << i;
        EXPECT_EQ(longChunks.load(), 0);
        EXPECT_EQ(badIds.load(), 0);
        EXPECT_EQ(sharedIds.load(), 0);
    }
};

TEST(AsyncScheduler, CoversEveryIndexOnceWithDistinctConcurrentWorkerIds) {
    for (const std::uint32_t ids : {1u, 3u, 5u}) {
        AsyncScheduler scheduler(ids);
        for (const std::size_t grain : {std::size_t(0), std::size_t(1), std::size_t(7),
                                        std::size_t(64), std::size_t(100000)}) {
            ContractProbe probe(10007, ids);
            scheduler.parallelFor(10007, grain, [&](std::size_t b, std::size_t e, std::uint32_t w) {
                probe.run(b, e, w, grain);
            });
            probe.expectCovered();
        }
    }
}

TEST(AsyncScheduler, NestedCallsFinishAndKeepTheContract) {
    AsyncScheduler scheduler(3);
    ContractProbe probe(64 * 101, 3);
    // The grid builds run nested inside the per-light parallelFor. An inner call runs on the
    // outer chunk's thread under that chunk's id (the outer chunk only waits meanwhile), plus
    // helpers under free ids: the running inner chunks never share an id.
    scheduler.parallelFor(64, 1, [&](std::size_t b, std::size_t, std::uint32_t) {
        scheduler.parallelFor(101, 10, [&](std::size_t ib, std::size_t ie, std::uint32_t iw) {
            probe.run(b * 101 + ib, b * 101 + ie, iw, 10);
        });
    });
    probe.expectCovered();
}

template <class T>
void expectSameBytes(const std::vector<T>& a, const std::vector<T>& b, const std::string& what) {
    ASSERT_EQ(a.size(), b.size()) << what;
    if (std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0) return;
    std::size_t i = 0;
    while (std::memcmp(&a[i], &b[i], sizeof(T)) == 0)
        ++i;
    ADD_FAILURE() << what << " differs from SerialScheduler's at element " << i << " of "
                  << a.size();
}

TEST(AsyncScheduler, FramesAreByteIdenticalToSerial) {
    AsyncScheduler async(3);
    SerialScheduler serial;
    Options options;
    options.eyeTileSize = 16;  // many tiles, so the tile pass really runs in parallel
    std::size_t frames = 0, lit = 0, shadowed = 0;
    for (const std::string& name : generatedSceneNames()) {
        const TestScene scene = generatedScene(name);
        const TriangleInput triangles = scene.input();
        for (std::size_t v = 0; v < std::min<std::size_t>(2, scene.views.size()); ++v) {
            Camera camera = scene.views[v];
            camera.width = 83;  // partial tiles on both axes
            camera.height = 61;
            const std::string what = name + " view " + std::to_string(v);
            ShadowSystem a(options), b(options);
            const FullFrame ref = renderFull(a, triangles, camera, scene.lights, serial);
            const FullFrame got = renderFull(b, triangles, camera, scene.lights, async);
            ASSERT_TRUE(ref.result.ok()) << ref.result.message;
            ASSERT_TRUE(got.result.ok()) << got.result.message;
            expectSameBytes(ref.color, got.color, what + ": colour");
            expectSameBytes(ref.depth, got.depth, what + ": depth");
            expectSameBytes(ref.ids, got.ids, what + ": triangle ids");
            expectSameBytes(ref.masks, got.masks, what + ": masks");
            EXPECT_EQ(ref.stats.shadowRaysTraced, got.stats.shadowRaysTraced) << what;

            // Hybrid frames from the serial frame's own depth, with and without normals.
            const std::vector<glm::vec3> normals = geometricNormals(triangles, ref.ids);
            for (const bool withNormals : {true, false}) {
                const HybridInput in = hybridInput(triangles, camera, scene.lights, ref.depth,
                                                   withNormals ? &normals : nullptr);
                RenderResult ra, rb;
                const std::vector<std::uint8_t> ma = renderMasks(a, in, serial, &ra);
                const std::vector<std::uint8_t> mb = renderMasks(b, in, async, &rb);
                ASSERT_TRUE(ra.ok()) << ra.message;
                ASSERT_TRUE(rb.ok()) << rb.message;
                expectSameBytes(ma, mb,
                                what + (withNormals ? ": hybrid masks"
                                                    : ": hybrid masks, "
                                                      "derived normals"));
            }
            ++frames;
            for (std::uint8_t m : ref.masks) {
                lit += m == 255;
                shadowed += m == 0;
            }
        }
    }
    // The comparison must be about something.
    EXPECT_GE(frames, generatedSceneNames().size());
    EXPECT_GT(lit, 1000u);
    EXPECT_GT(shadowed, 1000u);
}

}  // namespace
}  // namespace gnomon::testing
