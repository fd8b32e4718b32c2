#include "cpu_meter.h"

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace gnomon::bench {
namespace {

// utime + stime of /proc/<pid>/stat (fields 14 and 15; the command name may hold spaces, so
// fields are counted after its closing parenthesis).
std::uint64_t processTicks(const std::string& statPath) {
    std::ifstream file(statPath);
    std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    const auto close = text.rfind(')');
    if (close == std::string::npos) return 0;
    std::istringstream fields(text.substr(close + 2));
    std::string skip;
    for (int i = 3; i < 14; ++i)
        fields >> skip;
    std::uint64_t utime = 0, stime = 0;
    fields >> utime >> stime;
    return utime + stime;
}

}  // namespace

CpuSample sampleCpu(const std::vector<pid_t>& children) {
    CpuSample s;
    std::ifstream stat("/proc/stat");
    std::string cpu;
    stat >> cpu;              // "cpu": the sum over CPUs
    std::uint64_t v[8] = {};  // user nice system idle iowait irq softirq steal
    for (std::uint64_t& x : v)
        stat >> x;
    s.total = v[0] + v[1] + v[2] + v[3] + v[4] + v[5] + v[6] + v[7];
    s.busy = s.total - v[3] - v[4];
    s.ours = processTicks("/proc/self/stat");
    for (pid_t pid : children)
        s.ours += processTicks("/proc/" + std::to_string(pid) + "/stat");
    return s;
}

double foreignShare(const CpuSample& before, const CpuSample& after) {
    if (after.total <= before.total) return std::numeric_limits<double>::quiet_NaN();
    const double total = double(after.total - before.total);
    const double busy = double(after.busy - before.busy);
    const double ours = double(after.ours >= before.ours ? after.ours - before.ours : 0);
    return std::clamp((busy - ours) / total, 0.0, 1.0);
}

std::string loadAverage() {
    std::ifstream file("/proc/loadavg");
    std::string one, five, fifteen;
    file >> one >> five >> fifteen;
    return one.empty() ? "unknown" : one + " " + five + " " + fifteen;
}

}  // namespace gnomon::bench
