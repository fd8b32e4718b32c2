#include "light_spec.h"

#include <gtest/gtest.h>

namespace gnomon::demo {
namespace {

LightSpec parsed(const std::string& text) {
    LightSpec spec;
    const std::string error = parseLightSpec(text, spec);
    EXPECT_EQ(error, "") << text;
    return spec;
}

std::string errorOf(const std::string& text) {
    LightSpec spec;
    return parseLightSpec(text, spec);
}

TEST(LightSpec, PointWithAndWithoutColour) {
    const LightSpec a = parsed("point:1,-2.5,3e1");
    EXPECT_EQ(a.form, LightForm::kPoint);
    EXPECT_EQ(a.position, glm::vec3(1.0f, -2.5f, 30.0f));
    EXPECT_EQ(a.color, glm::vec3(1.0f));
    const LightSpec b = parsed("point:0,5,0:0.5,2,0");
    EXPECT_EQ(b.color, glm::vec3(0.5f, 2.0f, 0.0f));
}

TEST(LightSpec, SpotKeepsDirectionUnnormalisedAndFullConeAngle) {
    const LightSpec s = parsed("spot:0,5,0:0,-2,0:45:1,1,0.25");
    EXPECT_EQ(s.form, LightForm::kSpot);
    EXPECT_EQ(s.position, glm::vec3(0.0f, 5.0f, 0.0f));
    EXPECT_EQ(s.direction, glm::vec3(0.0f, -2.0f, 0.0f));
    EXPECT_EQ(s.coneAngleDegrees, 45.0f);
    EXPECT_EQ(s.color, glm::vec3(1.0f, 1.0f, 0.25f));
    EXPECT_EQ(parsed("spot:0,5,0:0,-1,0:170").coneAngleDegrees, 170.0f);  // upper bound inclusive
}

TEST(LightSpec, DirRectDiskParseFully) {
    const LightSpec d = parsed("dir:1,-1,0");
    EXPECT_EQ(d.form, LightForm::kDirectional);
    EXPECT_EQ(d.direction, glm::vec3(1.0f, -1.0f, 0.0f));
    const LightSpec r = parsed("rect:0,4,0:2,0,0:0,0,1:3,3,3");
    EXPECT_EQ(r.form, LightForm::kRect);
    EXPECT_EQ(r.edgeU, glm::vec3(2.0f, 0.0f, 0.0f));
    EXPECT_EQ(r.edgeV, glm::vec3(0.0f, 0.0f, 1.0f));
    EXPECT_EQ(r.color, glm::vec3(3.0f));
    const LightSpec k = parsed("disk:0,4,0:0,-1,0:0.25");
    EXPECT_EQ(k.form, LightForm::kDisk);
    EXPECT_EQ(k.normal, glm::vec3(0.0f, -1.0f, 0.0f));
    EXPECT_EQ(k.radius, 0.25f);
}

TEST(LightSpec, MalformedSpecsAreRejectedWithAReason) {
    for (const char* bad : {"",
                            "point",
                            "point:",
                            "point:1,2",
                            "point:1,2,3,4",
                            "point:1,,3",
                            "point:1,2,x",
                            "point:1,2,3:",
                            "point:1,2,3:1,1",
                            "point:1,2,3:1,1,1:0",
                            "point:nan,0,0",
                            "point:inf,0,0",
                            "point: 1,2,3",
                            "point:1,2,3 ",
                            "spot:0,5,0:0,0,0:45",
                            "spot:0,5,0:0,-1,0:0",
                            "spot:0,5,0:0,-1,0:-10",
                            "spot:0,5,0:0,-1,0:170.5",
                            "spot:0,5,0:0,-1,0",
                            "spot:0,5,0:0,-1,0:a",
                            "dir:0,0,0",
                            "rect:0,0,0:1,0,0:2,0,0",
                            "rect:0,0,0:0,0,0:0,0,1",
                            "disk:0,0,0:0,1,0:0",
                            "disk:0,0,0:0,1,0:-1",
                            "disk:0,0,0:0,0,0:1",
                            "point:0,5,0:-1,1,1",
                            "POINT:1,2,3",
                            "cone:1,2,3",
                            "sphere"}) {
        EXPECT_NE(errorOf(bad), "") << "'" << bad << "' was accepted";
    }
}

TEST(LightSpec, ReasonsSayWhatIsWrong) {
    EXPECT_NE(errorOf("cone:1,2,3").find("unknown light form 'cone'"), std::string::npos);
    EXPECT_NE(errorOf("point:1,2").find("expected 3 comma-separated numbers, got 2"),
              std::string::npos);
    EXPECT_NE(errorOf("spot:0,5,0:0,0,0:45").find("direction is zero"), std::string::npos);
    EXPECT_NE(errorOf("disk:0,0,0:0,1,0:-1").find("radius"), std::string::npos);
    EXPECT_NE(errorOf("spot:1,2,3").find("spot:X,Y,Z:DX,DY,DZ:ANGLE_DEG"), std::string::npos);
}

TEST(LightSpec, EveryFormMapsToTheModule) {
    gnomon::Light light;
    EXPECT_EQ(toModuleLight(parsed("point:1,2,3:4,5,6"), light), "");
    EXPECT_EQ(light.type, gnomon::LightType::kPoint);
    EXPECT_EQ(light.position, glm::vec3(1.0f, 2.0f, 3.0f));
    EXPECT_EQ(light.color, glm::vec3(4.0f, 5.0f, 6.0f));

    EXPECT_EQ(toModuleLight(parsed("spot:1,2,3:0,0,-3:30"), light), "");
    EXPECT_EQ(light.type, gnomon::LightType::kSpot);
    EXPECT_EQ(light.direction, glm::vec3(0.0f, 0.0f, -3.0f));
    EXPECT_EQ(light.coneAngleDegrees, 30.0f);

    EXPECT_EQ(toModuleLight(parsed("dir:0,-2,1:0.5,0.5,0.5"), light), "");
    EXPECT_EQ(light.type, gnomon::LightType::kDirectional);
    EXPECT_EQ(light.direction, glm::vec3(0.0f, -2.0f, 1.0f));
    EXPECT_EQ(light.color, glm::vec3(0.5f));
    // Area lights are point lights with a shape (hard shadows: the point at the centre).
    EXPECT_EQ(toModuleLight(parsed("rect:0,4,0:1,0,0:0,0,2:2,2,2"), light), "");
    EXPECT_EQ(light.type, gnomon::LightType::kPoint);
    EXPECT_EQ(light.shape, gnomon::AreaShape::kRect);
    EXPECT_EQ(light.position, glm::vec3(0.0f, 4.0f, 0.0f));
    EXPECT_EQ(light.edgeU, glm::vec3(1.0f, 0.0f, 0.0f));
    EXPECT_EQ(light.edgeV, glm::vec3(0.0f, 0.0f, 2.0f));
    EXPECT_EQ(light.color, glm::vec3(2.0f));
    EXPECT_EQ(toModuleLight(parsed("disk:0,4,0:0,-1,0:1"), light), "");
    EXPECT_EQ(light.shape, gnomon::AreaShape::kDisk);
    EXPECT_EQ(light.areaNormal, glm::vec3(0.0f, -1.0f, 0.0f));
    EXPECT_EQ(light.radius, 1.0f);
    EXPECT_EQ(toModuleLight(parsed("sphere:1,2,3:0.5"), light), "");
    EXPECT_EQ(light.type, gnomon::LightType::kPoint);
    EXPECT_EQ(light.shape, gnomon::AreaShape::kSphere);
    EXPECT_EQ(light.position, glm::vec3(1.0f, 2.0f, 3.0f));
    EXPECT_EQ(light.radius, 0.5f);
}

TEST(LightSpec, SphereParsesAndRejectsABadRadius) {
    const LightSpec s = parsed("sphere:0,4,0:0.25:1,0.5,0");
    EXPECT_EQ(s.form, LightForm::kSphere);
    EXPECT_EQ(s.radius, 0.25f);
    EXPECT_EQ(s.color, glm::vec3(1.0f, 0.5f, 0.0f));
    EXPECT_NE(errorOf("sphere:0,4,0:0").find("radius"), std::string::npos);
    EXPECT_NE(errorOf("sphere:0,4,0:x").find("radius"), std::string::npos);
    EXPECT_NE(errorOf("sphere:0,4,0").find("sphere:X,Y,Z:RADIUS"), std::string::npos);
}

}  // namespace
}  // namespace gnomon::demo
