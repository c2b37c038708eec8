// Scene flags: every bad value is refused with a message naming flag, value and what is accepted.
#include <gtest/gtest.h>

#include "cli/scene_flags.h"
#include "cli/usage_error.h"

namespace phonglab {
namespace {

Scene parse(const std::vector<std::string>& args) {
    return sceneFromArgs(args);
}

struct BadValue {
    std::string flag;
    std::string value;
    std::string accepted;  // a piece of what the message must say is accepted
};

class BadSceneFlag : public ::testing::TestWithParam<BadValue> {};

TEST_P(BadSceneFlag, IsRefusedWithFlagValueAndWhatIsAccepted) {
    const BadValue& bad = GetParam();
    try {
        parse({bad.flag, bad.value});
        FAIL() << bad.flag << " " << bad.value << " was accepted";
    } catch (const UsageError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(bad.flag), std::string::npos) << msg;
        EXPECT_NE(msg.find("\"" + bad.value + "\""), std::string::npos) << msg;
        EXPECT_NE(msg.find(bad.accepted), std::string::npos) << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Table, BadSceneFlag,
    ::testing::Values(
        BadValue{"--size", "0x600", "1..16384"}, BadValue{"--size", "800x16385", "1..16384"},
        BadValue{"--size", "800", "WxH"}, BadValue{"--size", "80.5x60", "whole number"},
        BadValue{"--size", "-4x4", "WxH"}, BadValue{"--camera", "1,2", "X,Y,Z"},
        BadValue{"--camera", "1,2,3,4", "X,Y,Z"}, BadValue{"--camera", "1,nan,3", "X,Y,Z"},
        BadValue{"--camera", "1,inf,3", "X,Y,Z"}, BadValue{"--camera", "1,,3", "X,Y,Z"},
        BadValue{"--target", "a,b,c", "X,Y,Z"}, BadValue{"--target", "1e9,0,0", "[-10000, 10000]"},
        BadValue{"--fov", "0", "(0, 180)"}, BadValue{"--fov", "180", "(0, 180)"},
        BadValue{"--fov", "45deg", "(0, 180)"}, BadValue{"--light-pos", "1,2", "X,Y,Z"},
        BadValue{"--light-color", "1,-0.1,1", "[0, 10]"},
        BadValue{"--light-color", "11,1,1", "[0, 10]"},
        BadValue{"--object-color", "1.5,0,0", "[0, 1]"},
        BadValue{"--background", "0,0,-1", "[0, 1]"}, BadValue{"--ambient", "-0.1", "[0, 10]"},
        BadValue{"--ambient", "0.5x", "[0, 10]"}, BadValue{"--diffuse", "11", "[0, 10]"},
        BadValue{"--specular", "nan", "[0, 10]"}, BadValue{"--shininess", "0", "(0, 4096]"},
        BadValue{"--shininess", "4097", "(0, 4096]"}, BadValue{"--shininess", "-3", "(0, 4096]"},
        BadValue{"--shading", "phongg", "phong, gouraud, blinn, flat"},
        BadValue{"--shading", "PHONG", "phong, gouraud, blinn, flat"},
        BadValue{"--space", "model", "world or view"},
        BadValue{"--scale", "0,1,1", "[0.001, 1000]"},
        BadValue{"--scale", "-1,1,1", "[0.001, 1000]"}, BadValue{"--scale", "1,1", "X,Y,Z"},
        BadValue{"--rotate", "45,0,0,0", "non-zero length"},
        BadValue{"--rotate", "45,0,1", "DEG,AX,AY,AZ"},
        BadValue{"--rotate", "1e9,0,1,0", "[-36000, 36000]"},
        BadValue{"--translate", "0,0,inf", "X,Y,Z"}, BadValue{"--time", "soon", "seconds"},
        BadValue{"--time", "1e300", "seconds"}, BadValue{"--specular-guard", "yes", "on or off"}));

TEST(SceneFlags, DefaultsAreTheChaptersValues) {
    const Scene s = parse({});
    EXPECT_EQ(s.width, 800);
    EXPECT_EQ(s.height, 600);
    EXPECT_EQ(s.phong.ambientStrength, 0.5f);
    EXPECT_EQ(s.phong.diffuseStrength, 1.0f);
    EXPECT_EQ(s.phong.specularStrength, 0.5f);
    EXPECT_EQ(s.phong.shininess, 32.0f);
    EXPECT_EQ(s.objectColor, glm::vec3(1.0f, 0.5f, 0.31f));
    EXPECT_EQ(s.light.color, glm::vec3(1.0f));
    EXPECT_EQ(s.light.position, glm::vec3(1.2f, 1.0f, 2.0f));
    EXPECT_EQ(s.camera.position, glm::vec3(3.4f, 1.8f, 3.2f));
    EXPECT_EQ(s.camera.target, glm::vec3(0.3f, 0.3f, 0.5f));
    EXPECT_EQ(s.camera.fovDegrees, 45.0f);
    EXPECT_EQ(s.background, glm::vec3(0.1f));
    EXPECT_TRUE(s.phong.specularGuard);
    EXPECT_TRUE(s.showLightCube);
    EXPECT_FALSE(s.time.has_value());
}

TEST(SceneFlags, GoodValuesAreApplied) {
    const Scene s = parse({"--size", "320x200", "--shading", "gouraud", "--space", "view",
                           "--scale", "0.6,1.4,1.6", "--rotate", "30,0,2,0", "--shininess", "+4096",
                           "--time", "1.5", "--specular-guard", "off", "--no-light-cube"});
    EXPECT_EQ(s.width, 320);
    EXPECT_EQ(s.height, 200);
    EXPECT_EQ(s.shading, ShadingModel::Gouraud);
    EXPECT_EQ(s.space, LightingSpace::View);
    EXPECT_EQ(s.object.scale, glm::vec3(0.6f, 1.4f, 1.6f));
    EXPECT_EQ(s.object.rotateDegrees, 30.0f);
    EXPECT_EQ(s.phong.shininess, 4096.0f);
    ASSERT_TRUE(s.time.has_value());
    EXPECT_EQ(*s.time, 1.5);
    EXPECT_FALSE(s.phong.specularGuard);
    EXPECT_FALSE(s.showLightCube);
}

TEST(SceneFlags, MeshNormalMatrixAndTheLastOfARepeatedFlag) {
    const Scene s =
        parse({"--mesh", "sphere", "--normal-matrix", "off", "--size", "10x10", "--size", "20x30"});
    EXPECT_EQ(s.mesh, MeshKind::Sphere);
    EXPECT_FALSE(s.useNormalMatrix);
    EXPECT_EQ(s.width, 20);
    EXPECT_EQ(s.height, 30);
}

TEST(SceneFlags, TheCommandKeepsEveryBitOfFloatsAndTime) {
    Scene s;
    s.camera.position = {3.14159274f, -0.1f, 1.0f / 3.0f};
    s.time = 1234.567890123456789;
    s.mesh = MeshKind::Sphere;
    s.useNormalMatrix = false;
    std::istringstream in(renderCommandFor(s, "o.png"));
    std::vector<std::string> words;
    for (std::string w; in >> w;) words.push_back(w);
    const Scene back = parse(std::vector<std::string>(words.begin() + 4, words.end()));
    EXPECT_EQ(back.camera.position, s.camera.position);
    EXPECT_EQ(*back.time, *s.time);
    EXPECT_EQ(back.mesh, MeshKind::Sphere);
    EXPECT_FALSE(back.useNormalMatrix);
}

TEST(SceneFlags, CameraOnTheTargetOrLookingStraightDownIsRefused) {
    EXPECT_THROW(parse({"--camera", "1,1,1", "--target", "1,1,1"}), UsageError);
    EXPECT_THROW(parse({"--camera", "0,5,0", "--target", "0,0,0"}), UsageError);
}

TEST(SceneFlags, TheCommandForASceneGivesTheSceneBack) {
    const std::vector<std::string> args = {
        "--size",          "640x480",          "--camera",    "2,3,4",   "--fov",     "60",
        "--light-color",   "1,0.9,0.8",        "--ambient",   "0.1",     "--shading", "blinn",
        "--rotate",        "30,1,0,0",         "--translate", "0.5,0,0", "--time",    "2.25",
        "--no-light-cube", "--specular-guard", "off"};
    const Scene s = parse(args);
    const std::string command = renderCommandFor(s, "out.png");
    EXPECT_EQ(command.rfind("phonglab render -o out.png", 0), 0u) << command;
    // Split the command back into arguments, skipping "phonglab render -o out.png".
    std::vector<std::string> words;
    std::istringstream in(command);
    for (std::string w; in >> w;) words.push_back(w);
    const std::vector<std::string> flags(words.begin() + 4, words.end());
    const Scene back = parse(flags);
    EXPECT_EQ(renderCommandFor(back, "out.png"), command);
    EXPECT_EQ(back.width, 640);
    EXPECT_EQ(back.shading, ShadingModel::Blinn);
    EXPECT_EQ(back.light.color, s.light.color);
    EXPECT_FALSE(back.showLightCube);
    EXPECT_EQ(renderCommandFor(Scene{}, "x.png"), "phonglab render -o x.png");
}

}  // namespace
}  // namespace phonglab
