#pragma once
// The Markdown report gnomon-bench prints on stdout.

#include <iosfwd>
#include <vector>

#include "bench_run.h"
#include "targets.h"

namespace gnomon::bench {

/// "- Machine: CPU, cores (hardware threads), kernel", the first line under every report's title.
void writeMachineLine(std::ostream& out, const MachineInfo& machine);

void writeMarkdownReport(std::ostream& out, const BenchResults& results,
                         const std::vector<TargetResult>& targets);

}  // namespace gnomon::bench
