// courtyard's command line: defaults, values, and one-line rejections.

#include <gtest/gtest.h>

#include <vector>

#include "courtyard_cli.h"

namespace gnomon::walkthrough {
namespace {

CourtyardParse parse(std::vector<const char*> args) {
    args.insert(args.begin(), "courtyard");
    return parseCourtyardCommandLine(int(args.size()), args.data());
}

TEST(CourtyardCli, Defaults) {
    const CourtyardParse p = parse({});
    ASSERT_EQ(p.action, CourtyardParse::Action::kRun);
    EXPECT_FALSE(p.options.headless);
    EXPECT_TRUE(p.options.ui);
    EXPECT_EQ(p.options.shadows, gnomon::ShadowMode::kHard);
    EXPECT_EQ(p.options.samples, 8u);
    EXPECT_EQ(p.options.frames, 0u);
    EXPECT_EQ(p.options.threads, 0u);
    EXPECT_TRUE(p.options.out.empty());
    EXPECT_DOUBLE_EQ(p.options.timeStep, 1.0 / 30.0);
    EXPECT_EQ(p.options.view, DebugView::kColor);
}

TEST(CourtyardCli, EveryFlag) {
    const CourtyardParse p =
        parse({"--scene",   "a.glb",     "--width",    "640",         "--height", "360",
               "--threads", "3",         "--headless", "--frames",    "7",        "--out",
               "shots",     "--ui",      "off",        "--time-step", "0.5",      "--start",
               "12",        "--shadows", "off",        "--view",      "depth",    "--json"});
    ASSERT_EQ(p.action, CourtyardParse::Action::kRun) << p.message;
    EXPECT_EQ(p.options.scene, "a.glb");
    EXPECT_EQ(p.options.width, 640u);
    EXPECT_EQ(p.options.height, 360u);
    EXPECT_EQ(p.options.threads, 3u);
    EXPECT_TRUE(p.options.headless);
    EXPECT_EQ(p.options.frames, 7u);
    EXPECT_EQ(p.options.out, "shots");
    EXPECT_FALSE(p.options.ui);
    EXPECT_DOUBLE_EQ(p.options.timeStep, 0.5);
    EXPECT_DOUBLE_EQ(p.options.start, 12.0);
    EXPECT_EQ(p.options.shadows, gnomon::ShadowMode::kOff);
    EXPECT_EQ(p.options.view, DebugView::kDepth);
    EXPECT_TRUE(p.options.json);
}

TEST(CourtyardCli, SoftShadowsAndDebugViews) {
    const CourtyardParse p = parse({"--shadows", "soft", "--samples", "32", "--view", "cells"});
    ASSERT_EQ(p.action, CourtyardParse::Action::kRun) << p.message;
    EXPECT_EQ(p.options.shadows, gnomon::ShadowMode::kSoft);
    EXPECT_EQ(p.options.samples, 32u);
    EXPECT_EQ(p.options.view, DebugView::kCellOccupancy);
    const struct {
        const char* name;
        DebugView view;
    } views[] = {{"queries", DebugView::kQueryKinds},
                 {"early-out", DebugView::kEarlyOut},
                 {"back-facing", DebugView::kBackFacing},
                 {"tiles", DebugView::kEyeTiles}};
    for (const auto& v : views) {
        const CourtyardParse q = parse({"--view", v.name});
        ASSERT_EQ(q.action, CourtyardParse::Action::kRun) << q.message;
        EXPECT_EQ(q.options.view, v.view) << v.name;
    }
}

TEST(CourtyardCli, RejectsWithOneLineNamingFlagAndValue) {
    const struct {
        std::vector<const char*> args;
        const char* expected;
    } cases[] = {
        {{"--threads", "9"}, "--threads 9"},
        {{"--threads", "0"}, "--threads 0"},
        {{"--width", "0"}, "--width 0"},
        {{"--frames", "x"}, "--frames x"},
        {{"--ui", "yes"}, "--ui yes"},
        {{"--shadows", "blurry"}, "--shadows blurry: expected off, hard or soft"},
        {{"--samples", "0"}, "--samples 0"},
        {{"--samples", "65"}, "--samples 65"},
        {{"--time-step", "-1"}, "--time-step -1"},
        {{"--start", "nan"}, "--start nan"},
        {{"--view", "normals"}, "--view normals"},
        {{"--bogus"}, "--bogus"},
    };
    for (const auto& c : cases) {
        const CourtyardParse p = parse(c.args);
        EXPECT_EQ(p.action, CourtyardParse::Action::kExit) << c.expected;
        EXPECT_EQ(p.exitCode, kExitBadInput) << c.expected;
        EXPECT_NE(p.message.find(c.expected), std::string::npos) << p.message;
        EXPECT_EQ(p.message.find('\n'), std::string::npos) << p.message;
        EXPECT_EQ(p.message.rfind("courtyard: ", 0), 0u) << p.message;
    }
}

TEST(CourtyardCli, HelpExitsZero) {
    const CourtyardParse p = parse({"--help"});
    EXPECT_EQ(p.action, CourtyardParse::Action::kExit);
    EXPECT_EQ(p.exitCode, 0);
    EXPECT_NE(p.helpText.find("--headless"), std::string::npos);
}

}  // namespace
}  // namespace gnomon::walkthrough
