#pragma once
// Mesa llvmpipe through OSMesa, one child process per thread count. Mesa reads LP_NUM_THREADS
// once per process, when the first context creates its screen (checked: a second context in the
// same process keeps the first count's rasteriser threads), so each thread count needs its own
// process. The children are forked at start-up, before the parent has any other thread, and
// serve requests over pipes; the parent blocks while a child renders, so sides never overlap.

#include <sys/types.h>
#include <cstdint>
#include <string>
#include <vector>

#include "phase_times.h"
#include "scenes.h"

namespace gnomon::bench {

class LlvmpipeProcess {
public:
    LlvmpipeProcess() = default;
    ~LlvmpipeProcess();
    LlvmpipeProcess(const LlvmpipeProcess&) = delete;
    LlvmpipeProcess& operator=(const LlvmpipeProcess&) = delete;

    /// Forks the child with LP_NUM_THREADS = threads and waits for its context. Call before the
    /// process starts any thread.
    bool start(std::uint32_t threads, std::string& error);
    bool running() const { return pid_ > 0; }
    pid_t pid() const { return pid_; }
    std::uint32_t threads() const { return threads_; }
    const std::string& renderer() const { return renderer_; }
    /// Threads the child gained by creating its context (llvmpipe's rasteriser pool and its
    /// helpers): evidence that LP_NUM_THREADS took effect.
    std::uint32_t contextThreads() const { return contextThreads_; }

    bool setScene(const BenchScene& scene, std::uint32_t shadowMapSize, std::string& error);
    bool runFrames(Mode mode, std::uint32_t frames, std::vector<PhaseTimes>& out,
                   std::string& error);
    /// Renders one hard frame and returns its mask (row 0 at the top).
    bool readMask(std::vector<std::uint8_t>& mask, std::string& error);
    void stop();

private:
    bool request(int type, const std::vector<std::uint8_t>& payload,
                 std::vector<std::uint8_t>& reply, std::string& error);
    pid_t pid_ = -1;
    int toChild_ = -1, fromChild_ = -1;
    std::uint32_t threads_ = 0;
    std::uint32_t contextThreads_ = 0;
    std::string renderer_;
};

}  // namespace gnomon::bench
