// gnomon-simd-bench: our Simd<N> kernels (per-ISA objects, CPUID table) against the same kernels
// written once in Google Highway (dynamic dispatch), on the same seeded inputs. Before any
// timing every variant's output is checked bit for bit against the plain loops of
// simd_reference.cpp; a mismatch prints where and exits 1. `--verify-only` stops after the
// check (the ctest entry). Results and verdict: docs/simd.md.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "simd_anyhit_isa.h"
#include "simd_bench_inputs.h"
#include "simd_hwy_kernels.h"
#include "simd_reference.h"
// The module's per-ISA eye entry points are declared in trace/eye_raster.h, or, since the tile
// pass was moved into kernels (issue 3), in trace/tile_kernels.h: same names and signature.
#if __has_include("trace/tile_kernels.h")
#include "trace/tile_kernels.h"
#else
#include "trace/eye_raster.h"
#endif

namespace gnomon::bench {
namespace {

using detail::KernelIsa;

// The module's eye entry point type (declared as a TileKernels member or as EyeRasterFn,
// depending on the module's version).
using EyeFn = void (*)(const detail::EyeTriangle& et, std::uint32_t id,
                       const detail::TileRect& rect, std::uint32_t stride, float* t,
                       std::uint32_t* tri);

EyeFn moduleEyeRaster(KernelIsa isa) {
    switch (isa) {
        case KernelIsa::kScalar:
            return detail::scalar::rasterizeEyeTriangle;
        case KernelIsa::kSse2:
            return detail::sse2::rasterizeEyeTriangle;
        case KernelIsa::kAvx2:
            return detail::avx2::rasterizeEyeTriangle;
        case KernelIsa::kAvx512:
            return detail::avx512::rasterizeEyeTriangle;
    }
    return detail::scalar::rasterizeEyeTriangle;
}

constexpr std::uint32_t kEyeTriangles = 512;
constexpr std::uint32_t kPackets = 1024;

struct EyeBuffers {
    std::vector<float> t;
    std::vector<std::uint32_t> tri;
    explicit EyeBuffers(std::uint32_t pixels) : t(pixels), tri(pixels) {}
    void clear() {
        std::fill(t.begin(), t.end(), std::numeric_limits<float>::infinity());
        std::fill(tri.begin(), tri.end(), ~0u);
    }
};

void runEyeTile(const EyeTileInput& in, EyeFn fn, EyeBuffers& out) {
    out.clear();
    for (std::uint32_t id = 0; id < in.triangles.size(); ++id)
        fn(in.triangles[id], id, in.rect, in.stride, out.t.data(), out.tri.data());
}

std::uint64_t runPackets(const ShadowInput& in, detail::OccludedLanesFn fn,
                         std::vector<std::uint32_t>& masks) {
    std::uint64_t blockedRays = 0;
    for (std::size_t p = 0; p < in.packets.size(); ++p) {
        const RayPacket& k = in.packets[p];
        masks[p] =
            fn(k.qx, k.qy, k.qz, k.exclude, in.setup.data(), in.ids.data() + k.first, k.count);
        blockedRays += std::uint64_t(__builtin_popcount(masks[p]));
    }
    return blockedRays;
}

// One kernel variant as the benchmarks see it: our ISA, or a Highway target (0 = what dynamic
// dispatch picks unforced).
struct Variant {
    std::string name;
    EyeFn eye;
    detail::OccludedLanesFn anyhit;
    std::int64_t hwyTarget;  // < 0: ours
};

std::vector<Variant> variants() {
    std::vector<Variant> v;
    const KernelIsa best = detail::detectKernelIsa();
    for (KernelIsa isa :
         {KernelIsa::kScalar, KernelIsa::kSse2, KernelIsa::kAvx2, KernelIsa::kAvx512}) {
        if (isa > best) break;
        v.push_back({std::string("ours/") + detail::kernelIsaName(isa), moduleEyeRaster(isa),
                     detail::occludedLanesFor(isa), -1});
    }
    hwyForceTarget(0);
    const std::vector<std::int64_t> targets = hwyRunnableTargets();
    for (auto it = targets.rbegin(); it != targets.rend(); ++it)
        v.push_back(
            {std::string("hwy/") + hwyTargetName(*it), hwyRasterizeEye, hwyOccludedLanes16, *it});
    v.push_back({"hwy/dynamic", hwyRasterizeEye, hwyOccludedLanes16, 0});
    return v;
}

void select(const Variant& v) {
    if (v.hwyTarget >= 0) hwyForceTarget(v.hwyTarget);
}

bool verify(const std::vector<Variant>& vs, const EyeTileInput& eye, const ShadowInput& shadow) {
    bool ok = true;
    const std::uint32_t pixels = eye.stride * 64;
    EyeBuffers ref(pixels), got(pixels);
    ref.clear();
    referenceEyeTile(eye, ref.t.data(), ref.tri.data());
    std::uint32_t covered = 0;
    for (std::uint32_t i = 0; i < pixels; ++i)
        covered += ref.tri[i] != ~0u;
    std::vector<std::uint32_t> expected(shadow.packets.size()), masks(shadow.packets.size());
    std::uint64_t blocked = 0, rays = 0;
    for (std::size_t p = 0; p < shadow.packets.size(); ++p) {
        expected[p] = referenceOccluded(shadow, shadow.packets[p]);
        blocked += std::uint64_t(__builtin_popcount(expected[p]));
        rays += 16;
    }
    std::printf(
        "inputs: eye tile %u triangles, %u of %u pixels hit; shadow %zu packets, %.1f%% of "
        "rays occluded\n",
        unsigned(eye.triangles.size()), covered, pixels, shadow.packets.size(),
        100.0 * double(blocked) / double(rays));
    for (const Variant& v : vs) {
        select(v);
        runEyeTile(eye, v.eye, got);
        int bad = 0;
        for (std::uint32_t i = 0; i < pixels; ++i) {
            if (std::memcmp(&got.t[i], &ref.t[i], sizeof(float)) != 0 || got.tri[i] != ref.tri[i]) {
                if (bad++ < 3)
                    std::printf("  eye %s: pixel (%u, %u) t %.9g id %u, reference t %.9g id %u\n",
                                v.name.c_str(), i % eye.stride, i / eye.stride, got.t[i],
                                got.tri[i], ref.t[i], ref.tri[i]);
            }
        }
        runPackets(shadow, v.anyhit, masks);
        int badPackets = 0;
        for (std::size_t p = 0; p < masks.size(); ++p) {
            if (masks[p] != expected[p] && badPackets++ < 3)
                std::printf("  anyhit %s: packet %zu mask %04x, reference %04x\n", v.name.c_str(),
                            p, masks[p], expected[p]);
        }
        const char* target = v.hwyTarget >= 0 ? hwyDispatchedTarget() : "";
        std::printf("verify %-14s %s eye %s (%d pixels differ), anyhit %s (%d packets differ)\n",
                    v.name.c_str(), target, bad ? "MISMATCH" : "ok", bad,
                    badPackets ? "MISMATCH" : "ok", badPackets);
        ok = ok && bad == 0 && badPackets == 0;
    }
    hwyForceTarget(0);
    return ok;
}

void benchEye(benchmark::State& state, Variant v, const EyeTileInput* in) {
    select(v);
    EyeBuffers out(in->stride * 64);
    for (auto _ : state) {
        runEyeTile(*in, v.eye, out);
        benchmark::DoNotOptimize(out.t.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(in->triangles.size()));
    hwyForceTarget(0);
}

void benchAnyhit(benchmark::State& state, Variant v, const ShadowInput* in) {
    select(v);
    std::vector<std::uint32_t> masks(in->packets.size());
    for (auto _ : state) {
        benchmark::DoNotOptimize(runPackets(*in, v.anyhit, masks));
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(in->packets.size()));
    hwyForceTarget(0);
}

}  // namespace
}  // namespace gnomon::bench

int main(int argc, char** argv) {
    using namespace gnomon::bench;
    bool verifyOnly = false;
    std::vector<char*> args;
    for (int i = 0; i < argc; ++i) {
        if (std::strcmp(argv[i], "--verify-only") == 0)
            verifyOnly = true;
        else
            args.push_back(argv[i]);
    }
    const EyeTileInput eye = makeEyeTile(1, kEyeTriangles);
    const ShadowInput shadow = makeShadowInput(2, kPackets);
    const std::vector<Variant> vs = variants();
    std::printf("ours: CPUID picks %s; hwy: dynamic dispatch picks %s\n",
                gnomon::detail::kernelIsaName(gnomon::detail::detectKernelIsa()),
                hwyDispatchedTarget());
    if (!verify(vs, eye, shadow)) {
        std::printf("simd-bench: a kernel disagrees with the reference\n");
        return 1;
    }
    if (verifyOnly) return 0;
    for (const Variant& v : vs)
        benchmark::RegisterBenchmark(("eye/" + v.name).c_str(), benchEye, v, &eye);
    for (const Variant& v : vs)
        benchmark::RegisterBenchmark(("anyhit/" + v.name).c_str(), benchAnyhit, v, &shadow);
    benchmark::AddCustomContext("ours_isa",
                                gnomon::detail::kernelIsaName(gnomon::detail::detectKernelIsa()));
    benchmark::AddCustomContext("hwy_dynamic_target", hwyDispatchedTarget());
    int n = int(args.size());
    benchmark::Initialize(&n, args.data());
    if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
