#pragma once
// bench.json: every measured figure, per scene, thread count, side and mode, with the targets.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_run.h"
#include "targets.h"

namespace gnomon::bench {

nlohmann::json jsonReport(const BenchResults& results, const std::vector<TargetResult>& targets);

/// Writes `report` to `path`; empty on success, else one line naming the file.
std::string writeJsonFile(const std::filesystem::path& path, const nlohmann::json& report);

}  // namespace gnomon::bench
