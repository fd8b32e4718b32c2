#include "cli_options.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace gnomon::demo {
namespace {

ParseOutcome parse(std::vector<std::string> args) {
    args.insert(args.begin(), "gnomon-render");
    std::vector<const char*> argv;
    for (const auto& a : args)
        argv.push_back(a.c_str());
    return parseCommandLine(static_cast<int>(argv.size()), argv.data());
}

// The outcome of a bad command line: exit 1 and one line starting with the program name and
// naming `mention`.
void expectBad(const std::vector<std::string>& args, const std::string& mention) {
    const ParseOutcome out = parse(args);
    std::string call;
    for (const auto& a : args)
        call += " " + a;
    EXPECT_EQ(out.action, ParseOutcome::Action::kExit) << call;
    EXPECT_EQ(out.exitCode, kExitBadInput) << call;
    EXPECT_EQ(out.message.rfind("gnomon-render: ", 0), 0u) << out.message;
    EXPECT_EQ(out.message.find('\n'), std::string::npos) << out.message;
    EXPECT_NE(out.message.find(mention), std::string::npos) << call << " -> " << out.message;
}

TEST(CliOptions, DefaultsMatchTheContract) {
    const ParseOutcome out = parse({});
    ASSERT_EQ(out.action, ParseOutcome::Action::kRun) << out.message;
    const RenderOptions& o = out.options;
    EXPECT_TRUE(o.scene.empty());
    EXPECT_EQ(o.width, 1920u);
    EXPECT_EQ(o.height, 1200u);
    EXPECT_FALSE(o.eye || o.target || o.up || o.fovYDegrees);
    EXPECT_TRUE(o.lights.empty());
    EXPECT_EQ(o.shadows, ShadowRequest::kHard);
    EXPECT_EQ(o.samples, 8u);
    EXPECT_EQ(o.threads, 0u);
    EXPECT_EQ(o.frames, 1u);
    EXPECT_TRUE(o.outColor.empty() && o.outDepth.empty() && o.outMask.empty());
    EXPECT_FALSE(o.json);
    EXPECT_FALSE(o.timeSeconds);  // the nodes as stored: no animation played
}

TEST(CliOptions, TimePosesTheAnimations) {
    const ParseOutcome out = parse({"--time", "2.5"});
    ASSERT_EQ(out.action, ParseOutcome::Action::kRun) << out.message;
    ASSERT_TRUE(out.options.timeSeconds);
    EXPECT_DOUBLE_EQ(*out.options.timeSeconds, 2.5);
    ASSERT_TRUE(parse({"--time", "0"}).options.timeSeconds);
    expectBad({"--time", "-1"}, "--time -1: expected seconds >= 0");
    expectBad({"--time", "soon"}, "--time soon");
    expectBad({"--time", "inf"}, "--time inf");
}

TEST(CliOptions, EveryFlagIsRead) {
    const ParseOutcome out = parse({"--scene",
                                    "a.obj",
                                    "--width",
                                    "64",
                                    "--height=48",
                                    "--eye",
                                    "-1,2,3.5",
                                    "--target",
                                    "0,0,0",
                                    "--up",
                                    "0,0,1",
                                    "--fov",
                                    "45",
                                    "--light",
                                    "point:0,5,0",
                                    "--light",
                                    "spot:1,2,3:0,-1,0:30:1,0,0",
                                    "--shadows",
                                    "off",
                                    "--samples",
                                    "4",
                                    "--threads",
                                    "2",
                                    "--frames",
                                    "5",
                                    "--out-color",
                                    "c.png",
                                    "--out-depth",
                                    "d.pfm",
                                    "--out-mask",
                                    "m.pgm",
                                    "--json"});
    ASSERT_EQ(out.action, ParseOutcome::Action::kRun) << out.message;
    const RenderOptions& o = out.options;
    EXPECT_EQ(o.scene, "a.obj");
    EXPECT_EQ(o.width, 64u);
    EXPECT_EQ(o.height, 48u);
    EXPECT_EQ(*o.eye, glm::vec3(-1.0f, 2.0f, 3.5f));
    EXPECT_EQ(*o.target, glm::vec3(0.0f));
    EXPECT_EQ(*o.up, glm::vec3(0.0f, 0.0f, 1.0f));
    EXPECT_EQ(*o.fovYDegrees, 45.0f);
    ASSERT_EQ(o.lights.size(), 2u);
    EXPECT_EQ(o.lights[0].form, LightForm::kPoint);
    EXPECT_EQ(o.lights[1].form, LightForm::kSpot);
    EXPECT_EQ(o.lights[1].color, glm::vec3(1.0f, 0.0f, 0.0f));
    EXPECT_EQ(o.lightTexts[1], "spot:1,2,3:0,-1,0:30:1,0,0");
    EXPECT_EQ(o.shadows, ShadowRequest::kOff);
    EXPECT_EQ(o.samples, 4u);
    EXPECT_EQ(o.threads, 2u);
    EXPECT_EQ(o.frames, 5u);
    EXPECT_EQ(o.outColor, "c.png");
    EXPECT_EQ(o.outDepth, "d.pfm");
    EXPECT_EQ(o.outMask, "m.pgm");
    EXPECT_TRUE(o.json);
}

TEST(CliOptions, EachCameraFlagMayComeAlone) {
    const ParseOutcome out = parse({"--fov", "20"});
    ASSERT_EQ(out.action, ParseOutcome::Action::kRun);
    EXPECT_FALSE(out.options.eye || out.options.target || out.options.up);
    EXPECT_EQ(*out.options.fovYDegrees, 20.0f);
}

TEST(CliOptions, BadValuesNameTheFlagAndTheValue) {
    expectBad({"--width", "abc"}, "--width abc");
    expectBad({"--width", "0"}, "--width 0");
    expectBad({"--width", "16385"}, "--width 16385");
    expectBad({"--height", "1.5"}, "--height 1.5");
    expectBad({"--height", "-2"}, "--height -2");
    expectBad({"--threads", "0"}, "--threads 0");
    expectBad({"--frames", "0"}, "--frames 0");
    expectBad({"--samples", "0"}, "--samples 0");
    expectBad({"--fov", "0"}, "--fov 0");
    expectBad({"--fov", "180"}, "--fov 180");
    expectBad({"--fov", "wide"}, "--fov wide");
    expectBad({"--eye", "1,2"}, "--eye 1,2");
    expectBad({"--eye", "1,2,3,4"}, "--eye 1,2,3,4");
    expectBad({"--target", "1,b,3"}, "--target 1,b,3");
    expectBad({"--up", "0,0,0"}, "--up 0,0,0");
    expectBad({"--eye", "1,1,1", "--target", "1,1,1"}, "--eye 1,1,1");
    expectBad({"--shadows", "medium"}, "--shadows medium");
    expectBad({"--light", "spot:0,5,0:0,0,0:45"}, "--light spot:0,5,0:0,0,0:45");
    expectBad({"--light", "point:0,5,0", "--light", "tube:1,2,3"}, "--light tube:1,2,3");
    expectBad({"--out-color", ""}, "--out-color");
    expectBad({"--scene", ""}, "--scene");
    expectBad({"--tile-size", "3"}, "--tile-size 3");
    expectBad({"--light-res", "0"}, "--light-res 0");
    expectBad({"--spot-res", "x"}, "--spot-res x");
    expectBad({"--closed", "maybe"}, "--closed maybe");
}

TEST(CliOptions, GridAndClosureExtensionsAreRead) {
    const ParseOutcome out =
        parse({"--tile-size", "32", "--light-res", "150", "--spot-res", "90", "--closed", "none"});
    ASSERT_EQ(out.action, ParseOutcome::Action::kRun) << out.message;
    EXPECT_EQ(out.options.tileSize, 32u);
    EXPECT_EQ(out.options.cubeResolution, 150u);
    EXPECT_EQ(out.options.spotResolution, 90u);
    EXPECT_EQ(out.options.closure, engine::ClosureOverride::kForceOpen);
    EXPECT_EQ(parse({}).options.closure, engine::ClosureOverride::kAuto);
    EXPECT_FALSE(parse({}).options.tileSize.has_value());
}

TEST(CliOptions, UnknownFlagsAndMissingValuesAreRejected) {
    expectBad({"--bogus"}, "--bogus");
    expectBad({"--width"}, "--width");
    expectBad({"stray"}, "stray");
}

TEST(CliOptions, HelpExitsZeroWithTheUsage) {
    const ParseOutcome out = parse({"--help"});
    EXPECT_EQ(out.action, ParseOutcome::Action::kExit);
    EXPECT_EQ(out.exitCode, 0);
    EXPECT_NE(out.helpText.find("--out-mask"), std::string::npos);
}

TEST(CliOptions, EveryLightFormAndSoftShadowsAreSupported) {
    for (const char* light : {"point:0,1,0", "spot:0,1,0:0,-1,0:40", "dir:0,-1,0",
                              "rect:0,1,0:1,0,0:0,0,1", "disk:0,1,0:0,-1,0:1", "sphere:0,1,0:0.5"})
        EXPECT_EQ(unsupportedRequest(parse({"--light", light, "--shadows", "soft"}).options), "")
            << light;
}

TEST(CliOptions, SoftShadowFlagsParseAndAreRangeChecked) {
    const RenderOptions o =
        parse({"--shadows", "soft", "--samples", "32", "--soft-res", "64", "--soft-slices", "8",
               "--soft-seed", "4000000000", "--denoise", "--temporal", "--soft-regular-grid"})
            .options;
    EXPECT_EQ(o.shadows, ShadowRequest::kSoft);
    EXPECT_EQ(o.samples, 32u);
    EXPECT_EQ(o.softResolution, 64u);
    EXPECT_EQ(o.softSlices, 8u);
    EXPECT_EQ(o.softSeed, 4000000000u);
    EXPECT_TRUE(o.denoise);
    EXPECT_TRUE(o.temporal);
    EXPECT_TRUE(o.softRegularGrid);
    const RenderOptions d = parse({}).options;
    EXPECT_FALSE(d.softResolution || d.softSlices || d.softSeed || d.denoise || d.temporal ||
                 d.softRegularGrid);
    expectBad({"--soft-res", "0"}, "--soft-res 0");
    expectBad({"--soft-slices", "65"}, "--soft-slices 65");
    expectBad({"--soft-seed", "-1"}, "--soft-seed -1");
}

}  // namespace
}  // namespace gnomon::demo
