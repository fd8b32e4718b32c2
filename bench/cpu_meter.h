#pragma once
// How much of the machine other processes used while a scene was measured: on a shared machine
// that, not the code, is often why absolute figures and thread scaling fall short, so the report
// states it beside them. Linux /proc accounting, in clock ticks.

#include <sys/types.h>
#include <cstdint>
#include <string>
#include <vector>

namespace gnomon::bench {

struct CpuSample {
    std::uint64_t busy = 0;   ///< all CPUs, every non-idle tick (/proc/stat), steal included
    std::uint64_t total = 0;  ///< all CPUs, every tick
    std::uint64_t ours = 0;   ///< this process and the given children (utime + stime)
};

/// A sample now; `children` are the llvmpipe processes, whose ticks count as ours.
CpuSample sampleCpu(const std::vector<pid_t>& children);

/// Share of the machine's CPU time between two samples that other processes (or the
/// hypervisor, through steal time) took, in [0, 1]; NaN if nothing elapsed.
double foreignShare(const CpuSample& before, const CpuSample& after);

/// /proc/loadavg's 1, 5 and 15-minute load averages, "unknown" if unreadable.
std::string loadAverage();

}  // namespace gnomon::bench
