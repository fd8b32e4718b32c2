#include "llvmpipe_side.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "llvmpipe_renderer.h"
#include "pipe_io.h"

namespace gnomon::bench {
namespace {

std::uint32_t threadCount() {
    std::error_code ec;
    std::uint32_t n = 0;
    for (auto it = std::filesystem::directory_iterator("/proc/self/task", ec);
         !ec && it != std::filesystem::directory_iterator(); it.increment(ec))
        ++n;
    return n;
}

// A forked child holds copies of every descriptor of the parent, among them the pipes of the
// children forked before it; closing them lets each child see EOF when the parent goes away.
void closeInheritedDescriptors(int keepA, int keepB) {
    std::vector<int> fds;
    std::error_code ec;
    for (auto it = std::filesystem::directory_iterator("/proc/self/fd", ec);
         !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
        const int fd = std::atoi(it->path().filename().c_str());
        if (fd > 2 && fd != keepA && fd != keepB) fds.push_back(fd);
    }
    for (int fd : fds)
        close(fd);  // includes the directory's own descriptor, already closed: EBADF, harmless
}

void replyError(int fd, const std::string& message) {
    ByteWriter w;
    w.putString(message);
    sendMessage(fd, MessageType::kError, w.bytes);
}

// The child: one OSMesa context for its whole life, serving requests until kQuit or EOF.
// Returns the child's exit status.
int serve(int in, int out, std::uint32_t threads) {
    setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
    setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    const std::uint32_t before = threadCount();
    LlvmpipeRenderer renderer;
    std::string error;
    if (!renderer.createContext(error)) {
        replyError(out, error);
        return 1;
    }
    {
        ByteWriter w;
        w.putString(renderer.rendererName());
        w.put<std::uint32_t>(threadCount() - before);
        if (!sendMessage(out, MessageType::kHello, w.bytes)) return 1;
    }
    std::vector<std::uint8_t> payload;
    MessageType type;
    while (receiveMessage(in, type, payload)) {
        ByteReader r(payload);
        ByteWriter w;
        if (type == MessageType::kQuit) break;
        if (type == MessageType::kScene) {
            RasterScene scene;
            if (!r.get(scene.camera.width) || !r.get(scene.camera.height) ||
                !r.get(scene.shadowMapSize) || !r.get(scene.camera.eye) ||
                !r.get(scene.camera.target) || !r.get(scene.camera.up) ||
                !r.get(scene.camera.fovYDegrees) || !r.get(scene.lightPosition) ||
                !r.get(scene.lightColor) || !r.get(scene.boundsMin) || !r.get(scene.boundsMax) ||
                !r.get(scene.closedTriangles) || !r.getArray(scene.positions) ||
                !r.getArray(scene.alphaTriangles) || !r.getArray(scene.alphaUvs) ||
                !r.getArray(scene.maskWidth) || !r.getArray(scene.maskHeight) ||
                !r.getArray(scene.maskCutoff) || !r.getArray(scene.maskTexels)) {
                replyError(out, "llvmpipe child: malformed scene message");
                continue;
            }
            error.clear();
            if (!renderer.setScene(std::move(scene), error)) {
                replyError(out, error);
                continue;
            }
        } else if (type == MessageType::kRun) {
            std::uint32_t mode = 0, frames = 0;
            if (!r.get(mode) || !r.get(frames)) {
                replyError(out, "llvmpipe child: malformed run message");
                continue;
            }
            std::vector<PhaseTimes> times;
            for (std::uint32_t i = 0; i < frames; ++i)
                times.push_back(renderer.frame(Mode(mode)));
            w.putArray(times.data(), times.size());
        } else if (type == MessageType::kReadMask) {
            renderer.frame(Mode::kHard);
            const std::vector<std::uint8_t> mask = renderer.readMask();
            w.putArray(mask.data(), mask.size());
        } else {
            replyError(out, "llvmpipe child: unknown request");
            continue;
        }
        if (!sendMessage(out, MessageType::kResult, w.bytes)) break;
    }
    return 0;
}

}  // namespace

LlvmpipeProcess::~LlvmpipeProcess() {
    stop();
}

bool LlvmpipeProcess::start(std::uint32_t threads, std::string& error) {
    int down[2], up[2];
    if (pipe(down) != 0 || pipe(up) != 0) {
        error = std::string("llvmpipe: pipe() failed: ") + std::strerror(errno);
        return false;
    }
    const pid_t pid = fork();
    if (pid < 0) {
        error = std::string("llvmpipe: fork() failed: ") + std::strerror(errno);
        return false;
    }
    if (pid == 0) {
        closeInheritedDescriptors(down[0], up[1]);
        // _exit: the parent's objects and stdio buffers were copied by fork and are not ours.
        _exit(serve(down[0], up[1], threads));
    }
    close(down[0]);
    close(up[1]);
    pid_ = pid;
    toChild_ = down[1];
    fromChild_ = up[0];
    threads_ = threads;

    MessageType type;
    std::vector<std::uint8_t> reply;
    if (!receiveMessage(fromChild_, type, reply)) {
        error = "llvmpipe: the child process (LP_NUM_THREADS=" + std::to_string(threads) +
                ") exited before creating its context";
        stop();
        return false;
    }
    ByteReader r(reply);
    if (type == MessageType::kError) {
        r.getString(error);
        stop();
        return false;
    }
    r.getString(renderer_);
    r.get(contextThreads_);
    return true;
}

bool LlvmpipeProcess::request(int type, const std::vector<std::uint8_t>& payload,
                              std::vector<std::uint8_t>& reply, std::string& error) {
    if (pid_ <= 0) {
        error = "llvmpipe: no child process";
        return false;
    }
    MessageType got;
    if (!sendMessage(toChild_, MessageType(type), payload) ||
        !receiveMessage(fromChild_, got, reply)) {
        error = "llvmpipe: the child process (LP_NUM_THREADS=" + std::to_string(threads_) +
                ") stopped answering";
        stop();
        return false;
    }
    if (got == MessageType::kError) {
        ByteReader r(reply);
        r.getString(error);
        return false;
    }
    return true;
}

bool LlvmpipeProcess::setScene(const BenchScene& scene, std::uint32_t shadowMapSize,
                               std::string& error) {
    // Closed triangles first, so the child culls them with one draw call and the other opaque
    // ones with another, then the alpha-tested ones, one draw per mask; the order within each
    // group is the scene's. Alpha-tested triangles are two-sided, as in the module.
    const std::size_t masks = scene.alpha.masks.size();
    auto group = [&](std::size_t t) -> std::size_t {  // 0 closed, 1 open, 2 + m mask m
        if (scene.alphaTested(t)) return 2 + scene.alphaMask[t];
        return (scene.flags[t] & gnomon::kTriangleClosed) != 0 ? 0 : 1;
    };
    std::vector<glm::vec3> positions;
    std::vector<glm::vec2> uvs;
    positions.reserve(scene.positions.size());
    std::vector<std::uint64_t> counts(2 + masks, 0);
    for (std::size_t g = 0; g < counts.size(); ++g) {
        for (std::size_t t = 0; t < scene.triangleCount(); ++t) {
            if (group(t) != g) continue;
            positions.insert(positions.end(), scene.positions.begin() + std::ptrdiff_t(3 * t),
                             scene.positions.begin() + std::ptrdiff_t(3 * t + 3));
            if (g >= 2)
                uvs.insert(uvs.end(), scene.uvs.begin() + std::ptrdiff_t(3 * t),
                           scene.uvs.begin() + std::ptrdiff_t(3 * t + 3));
            ++counts[g];
        }
    }
    std::vector<std::uint32_t> widths, heights;
    std::vector<float> cutoffs;
    std::vector<std::uint8_t> texels;
    for (const gnomon::AlphaMask& m : scene.alpha.masks) {
        widths.push_back(m.width);
        heights.push_back(m.height);
        cutoffs.push_back(m.cutoff);
        texels.insert(texels.end(), m.alpha, m.alpha + std::size_t(m.width) * m.height);
    }
    const std::vector<std::uint64_t> alphaCounts(counts.begin() + 2, counts.end());
    ByteWriter w;
    w.put(scene.camera.width).put(scene.camera.height).put(shadowMapSize);
    w.put(scene.camera.eye).put(scene.camera.target).put(scene.camera.up);
    w.put(scene.camera.fovYDegrees).put(scene.light.position).put(scene.light.color);
    w.put(scene.boundsMin).put(scene.boundsMax).put(counts[0]);
    w.putArray(positions.data(), positions.size());
    w.putArray(alphaCounts.data(), alphaCounts.size());
    w.putArray(uvs.data(), uvs.size());
    w.putArray(widths.data(), widths.size());
    w.putArray(heights.data(), heights.size());
    w.putArray(cutoffs.data(), cutoffs.size());
    w.putArray(texels.data(), texels.size());
    std::vector<std::uint8_t> reply;
    return request(int(MessageType::kScene), w.bytes, reply, error);
}

bool LlvmpipeProcess::runFrames(Mode mode, std::uint32_t frames, std::vector<PhaseTimes>& out,
                                std::string& error) {
    ByteWriter w;
    w.put(std::uint32_t(mode)).put(frames);
    std::vector<std::uint8_t> reply;
    if (!request(int(MessageType::kRun), w.bytes, reply, error)) return false;
    ByteReader r(reply);
    if (!r.getArray(out) || out.size() != frames) {
        error = "llvmpipe: malformed reply to a run request";
        return false;
    }
    return true;
}

bool LlvmpipeProcess::readMask(std::vector<std::uint8_t>& mask, std::string& error) {
    std::vector<std::uint8_t> reply;
    if (!request(int(MessageType::kReadMask), {}, reply, error)) return false;
    ByteReader r(reply);
    if (!r.getArray(mask)) {
        error = "llvmpipe: malformed reply to a mask request";
        return false;
    }
    return true;
}

void LlvmpipeProcess::stop() {
    if (pid_ <= 0) return;
    sendMessage(toChild_, MessageType::kQuit, {});
    close(toChild_);
    close(fromChild_);
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    toChild_ = fromChild_ = -1;
}

}  // namespace gnomon::bench
