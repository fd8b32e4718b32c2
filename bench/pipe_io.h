#pragma once
// Framed messages over a pipe between gnomon-bench and its llvmpipe child processes, and a
// byte writer/reader for the plain structs they carry. Both ends are this same program, so
// values travel in native byte order.

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace gnomon::bench {

enum class MessageType : std::uint32_t {
    kHello = 1,  ///< child -> parent: context created; renderer name and thread counts
    kScene,      ///< parent -> child: triangles, view, light
    kRun,        ///< parent -> child: mode and frame count; reply kResult with PhaseTimes
    kReadMask,   ///< parent -> child: render one hard frame, reply kResult with the mask
    kQuit,       ///< parent -> child
    kResult,     ///< child -> parent
    kError,      ///< child -> parent: one line
};

/// Whole-buffer write and read, retrying on EINTR and short transfers; false on EOF or error.
bool writeAll(int fd, const void* data, std::size_t size);
bool readAll(int fd, void* data, std::size_t size);

bool sendMessage(int fd, MessageType type, const std::vector<std::uint8_t>& payload);
bool receiveMessage(int fd, MessageType& type, std::vector<std::uint8_t>& payload);

class ByteWriter {
public:
    template <class T>
    ByteWriter& put(const T& value) {
        static_assert(std::is_trivially_copyable_v<T>);
        append(&value, sizeof(T));
        return *this;
    }
    template <class T>
    ByteWriter& putArray(const T* values, std::size_t count) {
        static_assert(std::is_trivially_copyable_v<T>);
        put<std::uint64_t>(count);
        append(values, count * sizeof(T));
        return *this;
    }
    ByteWriter& putString(const std::string& s) { return putArray(s.data(), s.size()); }
    std::vector<std::uint8_t> bytes;

private:
    // resize + memcpy rather than insert: GCC 12 misreads a byte-range insert as an overflow.
    void append(const void* data, std::size_t size) {
        if (size == 0) return;
        const std::size_t at = bytes.size();
        bytes.resize(at + size);
        std::memcpy(bytes.data() + at, data, size);
    }
};

class ByteReader {
public:
    explicit ByteReader(const std::vector<std::uint8_t>& bytes) : bytes_(bytes) {}
    template <class T>
    bool get(T& value) {
        static_assert(std::is_trivially_copyable_v<T>);
        if (bytes_.size() - pos_ < sizeof(T)) return false;
        std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        return true;
    }
    template <class T>
    bool getArray(std::vector<T>& values) {
        std::uint64_t count = 0;
        if (!get(count) || count > (bytes_.size() - pos_) / sizeof(T)) return false;
        values.resize(count);
        if (count) std::memcpy(values.data(), bytes_.data() + pos_, count * sizeof(T));
        pos_ += count * sizeof(T);
        return true;
    }
    bool getString(std::string& s) {
        std::vector<char> chars;
        if (!getArray(chars)) return false;
        s.assign(chars.begin(), chars.end());
        return true;
    }

private:
    const std::vector<std::uint8_t>& bytes_;
    std::size_t pos_ = 0;
};

}  // namespace gnomon::bench
