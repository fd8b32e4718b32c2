#include "machine_info.h"

#include <algorithm>
#include <fstream>
#include <set>
#include <thread>
#include <utility>

#include <embree3/rtcore_config.h>
#include <sys/utsname.h>

namespace gnomon::bench {
namespace {

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

}  // namespace

MachineInfo queryMachine() {
    MachineInfo m;
    m.hardwareThreads = std::max(1u, std::thread::hardware_concurrency());
    // Cores are distinct (physical id, core id) pairs; without them, one per processor entry.
    std::ifstream cpuinfo("/proc/cpuinfo");
    std::string line, physical = "0";
    std::set<std::pair<std::string, std::string>> cores;
    std::uint32_t processors = 0;
    while (std::getline(cpuinfo, line)) {
        const auto colon = line.find(':');
        if (colon == std::string::npos) continue;
        const std::string key = trim(line.substr(0, colon)), value = trim(line.substr(colon + 1));
        if (key == "model name" && m.cpuModel.empty()) m.cpuModel = value;
        if (key == "processor") ++processors;
        if (key == "physical id") physical = value;
        if (key == "core id") cores.insert({physical, value});
    }
    m.cores = cores.empty() ? processors : std::uint32_t(cores.size());
    if (m.cpuModel.empty()) m.cpuModel = "unknown CPU";
    utsname u{};
    if (uname(&u) == 0) m.kernel = std::string(u.sysname) + " " + u.release;
#if defined(__clang__)
    m.compiler = "clang " __clang_version__;
#elif defined(__GNUC__)
    m.compiler = "g++ " __VERSION__;
#endif
    m.embreeVersion = RTC_VERSION_STRING;
    return m;
}

}  // namespace gnomon::bench
