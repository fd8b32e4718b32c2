#pragma once
// std::fmin and std::fmax, inlined. Without -ffinite-math-only GCC keeps them as calls into
// libm (minss alone does not ignore a NaN operand); the grid builds call them per projected
// vertex, where the calls were 8% of a light cube's build (callgrind, courtyard). These return
// exactly what glibc's x86-64 fminf/fmaxf return for every non-signalling input: a NaN operand
// is ignored, and on a tie (+0 and -0) the first operand is returned, so a build written with
// them produces the same bits as one written with std::fmin/std::fmax.

namespace gnomon::detail {

inline float minNum(float x, float y) {
    return (x <= y || y != y) ? x : y;
}
inline float maxNum(float x, float y) {
    return (x >= y || y != y) ? x : y;
}

}  // namespace gnomon::detail
