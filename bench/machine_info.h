#pragma once
// What the figures were measured on, printed with every report.

#include <cstdint>
#include <string>

namespace gnomon::bench {

struct MachineInfo {
    std::string cpuModel;               ///< /proc/cpuinfo "model name" (what lscpu prints)
    std::uint32_t cores = 0;            ///< physical cores (cores per socket x sockets)
    std::uint32_t hardwareThreads = 0;  ///< std::thread::hardware_concurrency()
    std::string kernel;                 ///< uname -sr
    std::string compiler;               ///< the compiler that built gnomon-bench
    std::string embreeVersion;          ///< RTC_VERSION_STRING
};

MachineInfo queryMachine();

}  // namespace gnomon::bench
