#pragma once
// The targets Gnomon is judged against, evaluated on a run's results. Each names the scene,
// thread count and quantity it reads; "n/a" when the run did not measure it.

#include <string>
#include <vector>

#include "bench_run.h"

namespace gnomon::bench {

struct TargetResult {
    std::string id;         ///< stable key for the JSON, e.g. "courtyard_hard_fps_2t"
    std::string target;     ///< what is asked, e.g. "Courtyard, eye + hard shadows, 2 threads"
    std::string goal;       ///< e.g. ">= 60 fps"
    double measured = 0.0;  ///< NaN when not measured
    std::string unit;       ///< "fps", "x", "Mray/s", "%"
    std::string status;     ///< "pass", "miss" or "n/a"
    std::string note;       ///< why n/a, or how it was computed
};

std::vector<TargetResult> evaluateTargets(const BenchResults& results);

/// Frames per second from a frame time.
double fps(const PhaseTimes& t);
/// The paper's Table 1 rate: every ray of the frame (eye plus shadow) over the whole frame.
double frameMraysPerSecond(const PhaseTimes& t);
/// Build time as a percentage of the frame.
double buildPercent(const PhaseTimes& t);

}  // namespace gnomon::bench
