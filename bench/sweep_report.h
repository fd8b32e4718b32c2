#pragma once
// The --sweep-defaults report: a Markdown section on stdout and the "sweep" object of
// bench.json, in the style and with the writers of the comparison's report.

#include <iosfwd>

#include <nlohmann/json.hpp>

#include "sweep_run.h"

namespace gnomon::bench {

void writeSweepMarkdown(std::ostream& out, const SweepResults& results);
nlohmann::json sweepJson(const SweepResults& results);

}  // namespace gnomon::bench
