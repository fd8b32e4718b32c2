#include "json_report.h"

#include <gtest/gtest.h>

namespace gnomon::demo {
namespace {

engine::FrameTimings frame(double frameMs, double eyeMs, double shadowMs) {
    engine::FrameTimings t;
    t.frameMs = frameMs;
    t.module.eyeMs = eyeMs;
    t.module.shadowMs = shadowMs;
    t.module.eyeRays = 2000000;
    t.module.shadowQueries = 3000000;
    return t;
}

TEST(JsonReport, MedianOfOddAndEvenCounts) {
    EXPECT_EQ(median({}), 0.0);
    EXPECT_EQ(median({5.0}), 5.0);
    EXPECT_EQ(median({9.0, 1.0, 4.0}), 4.0);
    EXPECT_EQ(median({9.0, 1.0, 4.0, 2.0}), 3.0);
}

TEST(JsonReport, MediansSkipTheFirstFrameUnlessItIsTheOnlyOne) {
    // The first frame (100 ms) is a warm-up outlier and must not count.
    const std::vector<engine::FrameTimings> frames = {frame(100, 50, 50), frame(10, 4, 2),
                                                      frame(30, 8, 6), frame(20, 2, 4)};
    const MedianTimings m = medianTimings(frames);
    EXPECT_EQ(m.frameMs, 20.0);
    EXPECT_EQ(m.eyeMs, 4.0);
    EXPECT_EQ(m.shadowMs, 4.0);
    EXPECT_EQ(medianTimings({frame(100, 50, 50)}).frameMs, 100.0);
}

TEST(JsonReport, RatesAreRaysPerMedianTimeAndFpsIsItsInverse) {
    RunReport report;
    report.scene = "s.obj";
    report.frames = {frame(100, 50, 50), frame(10, 4, 2), frame(30, 8, 6), frame(20, 2, 4)};
    const nlohmann::ordered_json j = jsonReport(report);
    // 2e6 eye rays in 4 ms = 500 Mrays/s; 3e6 shadow queries in 4 ms = 750 Mrays/s.
    EXPECT_DOUBLE_EQ(j["eye_mrays_per_s"].get<double>(), 500.0);
    EXPECT_DOUBLE_EQ(j["shadow_mrays_per_s"].get<double>(), 750.0);
    EXPECT_DOUBLE_EQ(j["fps"].get<double>(), 50.0);
    EXPECT_EQ(j["frames"], 4);
    EXPECT_EQ(j["frame_ms"], 20.0);
}

TEST(JsonReport, RatesAreNullWhenNoTimeWasMeasured) {
    EXPECT_TRUE(mraysPerSecond(1000, 0.0).is_null());
    RunReport report;
    report.frames = {frame(0, 0, 0)};
    const nlohmann::ordered_json j = jsonReport(report);
    EXPECT_TRUE(j["fps"].is_null());
    EXPECT_TRUE(j["eye_mrays_per_s"].is_null());
}

TEST(JsonReport, DumpIsOneLineWithTheContractKeysFirst) {
    RunReport report;
    report.frames = {frame(1, 1, 1)};
    const std::string line = jsonReport(report).dump();
    EXPECT_EQ(line.find('\n'), std::string::npos);
    const nlohmann::ordered_json j = nlohmann::ordered_json::parse(line);
    const std::vector<std::string> contract = {
        "scene",     "triangles", "width",    "height",          "threads",
        "frames",    "lights",    "shadows",  "build_ms",        "eye_ms",
        "shadow_ms", "shade_ms",  "frame_ms", "eye_mrays_per_s", "shadow_mrays_per_s",
        "fps"};
    std::size_t i = 0;
    for (const auto& item : j.items()) {
        if (i == contract.size()) break;
        EXPECT_EQ(item.key(), contract[i]);
        ++i;
    }
    EXPECT_EQ(i, contract.size());
}

}  // namespace
}  // namespace gnomon::demo
