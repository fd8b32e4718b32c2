#include "phase_times.h"

namespace gnomon::bench {

const char* sideName(Side side) {
    switch (side) {
        case Side::kGnomon:
            return "gnomon";
        case Side::kEmbree:
            return "embree";
        case Side::kLlvmpipe:
            return "llvmpipe";
    }
    return "?";
}

const char* modeName(Mode mode) {
    return mode == Mode::kEye ? "eye" : "hard";
}

const char* phaseName(Phase phase) {
    switch (phase) {
        case Phase::kBuild:
            return "build";
        case Phase::kEye:
            return "eye";
        case Phase::kShadow:
            return "shadow";
        case Phase::kShade:
            return "shade";
        case Phase::kFrame:
            return "frame";
    }
    return "?";
}

double phaseMs(const PhaseTimes& t, Phase phase) {
    switch (phase) {
        case Phase::kBuild:
            return t.buildMs;
        case Phase::kEye:
            return t.eyeMs;
        case Phase::kShadow:
            return t.shadowMs;
        case Phase::kShade:
            return t.shadeMs;
        case Phase::kFrame:
            return t.frameMs;
    }
    return 0.0;
}

}  // namespace gnomon::bench
