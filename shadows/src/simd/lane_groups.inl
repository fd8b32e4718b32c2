// Included inside an ISA namespace by the kernel translation units; no includes of its own.
// Per-lane fields of the triangle (or cell) each lane of a vector holds, loaded as a few
// broadcasts instead of a gather when the lanes hold few distinct ones. A row of N pixels crosses
// one triangle in the common case and two or three at its edges; the 16-lane gathers were the
// resolve and shade kernels' cost on the courtyard (the instruction after each gather took
// 6-8% of the shade kernel's samples, perf at 1 thread). Every lane gets the same value as the
// gather would give it, so results are bit for bit the same.
//
// kMaxGroups distinct triangles are broadcast, more are gathered: the best count is the
// kernel's. Courtyard 1920x1200, 16 lanes, non-empty vectors: 48% hold one triangle, 26% two,
// 12% three, 5% four, 9% more. Interleaved rounds against 4: the shade kernel at 2 / 3 / 6 / 8
// groups +0.29 / +0.15 / +0.76 / +0.68 ms at 1 thread; the resolve at 1 +2.2 ms, at 2 -0.54
// (1 thread) and -0.32 (2 threads), Sponza -0.21 (2 threads). Each group costs a compare and
// a bit scan per vector, and a select per field; the resolve reads 21 fields, the shade 18
// but often none (flat attributes, shade/shade_kernel.inl).
//
// kEveryGroup: field() selects from all kMaxGroups groups whether used or not (the unused read
// the first group's triangle), so it does not branch on how many there are. Resolve at 2
// groups -0.17 to -0.26 ms (1 thread, two runs); the shade at 2 / 3 / 4 groups +0.45 / +0.34 /
// +0.41, as most of its vectors hold one triangle.

template <int N, int kMaxGroups, bool kEveryGroup = false>
class LaneGroups {
    using S = Simd<N>;
    using F = typename S::F;
    using I = typename S::I;
    using U = typename S::U;
    using M = typename S::M;

public:
    /// `ids` of the lanes in `active`; the other lanes take the first active lane's id (0 when
    /// none is active), so they cost nothing and read valid data.
    LaneGroups(U ids, M active) {
        std::uint32_t lanes[N];
        std::memcpy(lanes, &ids, sizeof ids);
        const std::uint32_t activeBits = S::bitsOf(active);
        const std::uint32_t first = activeBits ? lanes[__builtin_ctz(activeBits)] : 0u;
        ids_ = S::select(active, ids, S::splat(first));
        // After the first group only active lanes are left, whose ids are as given.
        M rest = S::firstLanes(N);
        while (groups_ < kMaxGroups) {
            const std::uint32_t id = groups_ == 0 ? first : lanes[__builtin_ctz(S::bitsOf(rest))];
            const M match = S::eq(ids_, S::splat(id));
            id_[groups_] = id;
            match_[groups_] = match;
            ++groups_;
            rest = S::andNotOf(match, rest);
            if (!S::anyOf(rest)) {
                // The groups not used read the first one's triangle and no lane selects it.
                for (int g = groups_; g < kMaxGroups; ++g)
                    id_[g] = id_[0];
                return;
            }
        }
        gather_ = true;
    }

    /// True when every lane holds one triangle, first(); then field() is one broadcast, and a
    /// kernel may as well do per-triangle work in scalar.
    bool single() const { return groups_ == 1; }
    std::uint32_t first() const { return id_[0]; }

    /// Lane i = base[ids[i] * stride + k].
    F field(const float* base, int stride, int k) const {
        if (gather_) return S::gather(base + k, I(ids_) * stride);
        F v = S::splat(base[std::size_t(id_[0]) * std::size_t(stride) + std::size_t(k)]);
        for (int g = 1; g < (kEveryGroup ? kMaxGroups : groups_); ++g)
            v = S::select(
                match_[g],
                S::splat(base[std::size_t(id_[g]) * std::size_t(stride) + std::size_t(k)]), v);
        return v;
    }

private:
    U ids_{};
    M match_[kMaxGroups]{};
    std::uint32_t id_[kMaxGroups]{};
    int groups_ = 0;
    bool gather_ = false;
};
