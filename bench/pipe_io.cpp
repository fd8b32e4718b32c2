#include "pipe_io.h"

#include <cerrno>

#include <unistd.h>

namespace gnomon::bench {

bool writeAll(int fd, const void* data, std::size_t size) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    while (size > 0) {
        const ssize_t n = ::write(fd, p, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n;
        size -= std::size_t(n);
    }
    return true;
}

bool readAll(int fd, void* data, std::size_t size) {
    auto* p = static_cast<std::uint8_t*>(data);
    while (size > 0) {
        const ssize_t n = ::read(fd, p, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n;
        size -= std::size_t(n);
    }
    return true;
}

bool sendMessage(int fd, MessageType type, const std::vector<std::uint8_t>& payload) {
    const std::uint32_t header[3] = {std::uint32_t(type), std::uint32_t(payload.size()),
                                     std::uint32_t(std::uint64_t(payload.size()) >> 32)};
    return writeAll(fd, header, sizeof header) &&
           (payload.empty() || writeAll(fd, payload.data(), payload.size()));
}

bool receiveMessage(int fd, MessageType& type, std::vector<std::uint8_t>& payload) {
    std::uint32_t header[3];
    if (!readAll(fd, header, sizeof header)) return false;
    type = MessageType(header[0]);
    const std::uint64_t size = std::uint64_t(header[1]) | (std::uint64_t(header[2]) << 32);
    if (size > (std::uint64_t(1) << 34)) return false;  // 16 GiB: a corrupt header, not a scene
    payload.resize(std::size_t(size));
    return size == 0 || readAll(fd, payload.data(), payload.size());
}

}  // namespace gnomon::bench
