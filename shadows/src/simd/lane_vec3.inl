// Included inside an ISA namespace by the kernel translation units; no includes of its own.
// Three-component vectors of N lanes for the grid-setup kernels, with glm's operations in glm's
// order (cross, dot) and geometry/triangle_setup.h's edgeNormal, so every lane computes what the
// scalar setup computes, bit for bit (contraction is off in these translation units).

template <int N>
struct LaneVec3 {
    typename Simd<N>::F x, y, z;
};

template <int N>
LaneVec3<N> operator-(const LaneVec3<N>& a, const LaneVec3<N>& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <int N>
LaneVec3<N> operator+(const LaneVec3<N>& a, const LaneVec3<N>& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <int N>
LaneVec3<N> operator-(const LaneVec3<N>& a) {
    return {-a.x, -a.y, -a.z};
}
template <int N>
LaneVec3<N> operator*(const LaneVec3<N>& a, typename Simd<N>::F k) {
    return {a.x * k, a.y * k, a.z * k};
}
/// glm::cross, operation for operation.
template <int N>
LaneVec3<N> cross(const LaneVec3<N>& a, const LaneVec3<N>& b) {
    return {a.y * b.z - b.y * a.z, a.z * b.x - b.z * a.x, a.x * b.y - b.x * a.y};
}
/// glm::dot's order: (x x' + y y') + z z'.
template <int N>
typename Simd<N>::F dot(const LaneVec3<N>& a, const LaneVec3<N>& b) {
    return (a.x * b.x + a.y * b.y) + a.z * b.z;
}
template <int N>
typename Simd<N>::F dot(const LaneVec3<N>& a, const glm::vec3& b) {
    return (a.x * b.x + a.y * b.y) + a.z * b.z;
}
/// m ? a : b, lane by lane.
template <int N>
LaneVec3<N> select(typename Simd<N>::I m, const LaneVec3<N>& a, const LaneVec3<N>& b) {
    return {m ? a.x : b.x, m ? a.y : b.y, m ? a.z : b.z};
}
/// edgeNormal (geometry/triangle_setup.h): base x (other - base) from the lexicographically
/// smaller end.
template <int N>
LaneVec3<N> edgeNormal(const LaneVec3<N>& p, const LaneVec3<N>& q) {
    using I = typename Simd<N>::I;
    const I pFirst = I(p.x != q.x) ? I(p.x < q.x) : (I(p.y != q.y) ? I(p.y < q.y) : I(p.z < q.z));
    return select<N>(pFirst, cross(p, q - p), -cross(q, p - q));
}
