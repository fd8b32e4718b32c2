#pragma once
// Buffers whose size varies from frame to frame (references move with the lights and the eye)
// grow with headroom, so that a steady-state frame does not reallocate when a light moves a
// little and a few more references appear.

#include <cstddef>
#include <vector>

namespace gnomon::detail {

template <class T>
void resizeWithHeadroom(std::vector<T>& v, std::size_t n) {
    if (n > v.capacity()) v.reserve(n + n / 2);
    v.resize(n);
}

}  // namespace gnomon::detail
