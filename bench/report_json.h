#pragma once
// bench.json: every measured figure, per scene, thread count, side and mode, with the targets.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_run.h"
#include "targets.h"

namespace gnomon::bench {

/// What every bench.json starts with: tool, format_version, command, machine, settings.
nlohmann::json jsonRunHeader(const BenchOptions& options, const MachineInfo& machine);
/// One frame's (or median's) phases, rays and derived rates; NaN becomes null.
nlohmann::json jsonTimes(const PhaseTimes& times);
nlohmann::json jsonNumber(double v);  ///< null for NaN or infinity

nlohmann::json jsonReport(const BenchResults& results, const std::vector<TargetResult>& targets);

/// Writes `report` to `path`; empty on success, else one line naming the file.
std::string writeJsonFile(const std::filesystem::path& path, const nlohmann::json& report);

}  // namespace gnomon::bench
