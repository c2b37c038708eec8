// Scene flags from the schema: every bad value is refused with the flag, the value and what is
// accepted; good ones round-trip through the copy command exactly.
#include <cctype>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "scene/scene_flags.h"
#include "scene/scene_schema.h"
#include "scene/usage_error.h"
#include "support/shading_shorthand.h"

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

void PrintTo(const BadValue& b, std::ostream* os) {
    *os << b.flag << " " << b.value;
}

// Generated from the schema: each flag's type and range give the values it must refuse.
std::vector<BadValue> generatedBadValues() {
    std::vector<BadValue> out;
    for (const SceneFlagInfo& f : sceneFlags()) {
        if (f.spec == nullptr) continue;  // --light, --shading: their own tables below
        for (const std::string& v : refusedTexts(*f.spec)) {
            out.push_back({f.flag, v, acceptedText(*f.spec)});
        }
    }
    return out;
}

// A test name from the flag and the value: "fov_is_1eminus50", "rotate_is_45_0_0_0". gtest
// takes letters, digits and underscores; a name made twice gets the case's number as well.
std::string caseName(const BadValue& b, std::size_t index) {
    std::string name = b.flag.substr(2) + "_is_";
    if (b.value.empty()) name += "empty";
    for (const char c : b.value) {
        if (std::isalnum(static_cast<unsigned char>(c))) {
            name += c;
        } else if (c == '-') {
            name += "minus";
        } else if (c == '+') {
            name += "plus";
        } else if (c == '.') {
            name += "p";
        } else {
            name += '_';  // the commas
        }
    }
    for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    static std::set<std::string> seen;
    if (!seen.insert(name).second) name += "_" + std::to_string(index);
    return name;
}

TEST(GeneratedBadValues, CoverEveryFlagOfTheSchema) {
    std::map<std::string, int> cases;
    for (const BadValue& b : generatedBadValues()) ++cases[b.flag];
    std::set<std::string> ownSyntax;
    for (const SceneFlagInfo& f : sceneFlags()) {
        if (f.spec == nullptr) {
            ownSyntax.insert(f.flag);
        } else {
            EXPECT_GE(cases[f.flag], 3) << f.flag;
        }
    }
    // These have tables or tests of their own in this file (--no-fit is a switch with no value;
    // --preset: APresetSetsItsValuesUnderTheOtherFlags).
    EXPECT_EQ(ownSyntax, (std::set<std::string>{"--light", "--shading", "--no-light-cube",
                                                "--no-fit", "--preset"}));
}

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

INSTANTIATE_TEST_SUITE_P(FromTheSchema, BadSceneFlag, ::testing::ValuesIn(generatedBadValues()),
                         [](const auto& p) { return caseName(p.param, p.index); });

// The values the issue found accepted when they were checked as doubles but stored as floats.
INSTANTIATE_TEST_SUITE_P(CheckedAsStored, BadSceneFlag,
                         ::testing::Values(BadValue{"--fov", "1e-50", "[0.01, 179.99]"},
                                           BadValue{"--fov", "179.999999", "[0.01, 179.99]"},
                                           BadValue{"--shininess", "1e-50", "(0, 4096]"},
                                           BadValue{"--rotate", "30,1e30,1e30,0",
                                                    "non-zero length"},
                                           BadValue{"--scale", "1e-30,1,1", "[0.001, 1000]"}),
                         [](const auto& p) { return caseName(p.param, p.index); });

// A typo of a name gets the name, as a typo of a flag does.
INSTANTIATE_TEST_SUITE_P(
    Typos, BadSceneFlag,
    ::testing::Values(BadValue{"--shading", "gourad", "(did you mean gouraud?)"},
                      BadValue{"--mistake", "no-clmp", "(did you mean no-clamp?)"},
                      BadValue{"--view", "difuse", "(did you mean diffuse?)"},
                      BadValue{"--specular-model", "blin", "(did you mean blinn?)"}),
    [](const auto& p) { return caseName(p.param, p.index); });

// --preset learnopengl: LearnOpenGL's published code's values, which the other flags change
// whatever their order; the seed's are the defaults.
TEST(SceneFlags, APresetSetsItsValuesUnderTheOtherFlags) {
    const Scene l = parse({"--preset", "learnopengl"});
    EXPECT_EQ(l.materials[0].ambient, 0.1f);
    EXPECT_FALSE(l.shading.specularGuard);
    EXPECT_EQ(l.camera.position, glm::vec3(0.0f, 0.0f, 3.0f));
    EXPECT_EQ(l.camera.target, glm::vec3(0.0f));
    EXPECT_EQ(l.materials[0].specular, 0.5f);
    const Scene over = parse({"--ambient", "0.2", "--preset", "learnopengl"});
    EXPECT_EQ(over.materials[0].ambient, 0.2f);
    EXPECT_EQ(parse({"--preset", "seed"}), parse({}));
    EXPECT_EQ(parse({"--preset", "learnopengl", "--preset", "seed"}), parse({}));
    try {
        parse({"--preset", "learnopengel"});
        FAIL() << "accepted";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("(did you mean learnopengl?)"), std::string::npos)
            << e.what();
    }
}

// A scene whose light moves says its camera even at the default: render would otherwise see the
// path from its own camera (cli/scene_flags.h), not this one, and the lab's copied command would
// draw another image.
TEST(SceneFlags, AMovingLightsFlagsSayTheCameraEvenAtTheDefault) {
    Scene s;
    const auto still = flagsFor(s);
    ASSERT_TRUE(still.has_value());
    EXPECT_EQ(std::find(still->begin(), still->end(), "--camera"), still->end());
    s.time = 2.0;
    const auto moving = flagsFor(s);
    ASSERT_TRUE(moving.has_value());
    for (const char* flag : {"--camera", "--target"}) {
        EXPECT_NE(std::find(moving->begin(), moving->end(), flag), moving->end()) << flag;
    }
    EXPECT_EQ(sceneFromArgs(*moving), s);
    s.time.reset();
    s.lightPath = true;
    const auto path = flagsFor(s);
    EXPECT_NE(std::find(path->begin(), path->end(), "--camera"), path->end());
}

TEST(SceneFlags, AValueFarFromEveryNameGetsNoGuess) {
    try {
        parse({"--shading", "zzzzzzzz"});
        FAIL() << "accepted";
    } catch (const UsageError& e) {
        EXPECT_EQ(std::string(e.what()).find("did you mean"), std::string::npos) << e.what();
    }
}

TEST(SceneFlags, EveryOccurrenceOfARepeatedFlagIsChecked) {
    EXPECT_THROW(parse({"--ambient", "bad", "--ambient", "0.9"}), UsageError);
    const Scene s = parse({"--size", "10x10", "--size", "20x30"});
    EXPECT_EQ(s.width, 20);  // the last one wins
    EXPECT_EQ(s.height, 30);
}

TEST(SceneFlags, DefaultsAreTheChaptersValuesAndTheNewView) {
    const Scene s = parse({});
    EXPECT_EQ(s.width, 800);
    EXPECT_EQ(s.height, 600);
    EXPECT_EQ(s.materials[0].ambient, 0.5f);
    EXPECT_EQ(s.materials[0].diffuse, 1.0f);
    EXPECT_EQ(s.materials[0].specular, 0.5f);
    EXPECT_EQ(s.materials[0].shininess, 32.0f);
    EXPECT_EQ(s.materials[0].color, glm::vec3(1.0f, 0.5f, 0.31f));
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_EQ(s.lights[0].kind, LightKind::Point);
    EXPECT_EQ(s.lights[0].position, glm::vec3(1.2f, 1.0f, 2.0f));
    EXPECT_EQ(s.lights[0].attenuation, glm::vec3(1.0f, 0.0f, 0.0f));
    EXPECT_EQ(s.camera.position, glm::vec3(-1.2f, -0.8f, 3.4f));
    EXPECT_EQ(s.camera.target, glm::vec3(0.5f, 0.4f, 0.9f));
    EXPECT_EQ(s.camera.fovDegrees, 45.0f);
    EXPECT_EQ(s.background, glm::vec3(0.1f));
    EXPECT_TRUE(s.shading.specularGuard);
    EXPECT_TRUE(s.lightCubes);
    EXPECT_FALSE(s.time.has_value());
}

TEST(SceneFlags, ShorthandsSetTheirAxesAndAxisFlagsApplyOnTop) {
    for (const ShadingShorthand& h : kShadingShorthands) {
        const Scene s = parse({"--shading", std::string(h.name)});
        EXPECT_EQ(s.shading.evaluate, h.evaluate) << h.name;
        EXPECT_EQ(s.shading.specular, h.specular) << h.name;
        EXPECT_EQ(s.shading.normals, h.normals) << h.name;
        EXPECT_EQ(shorthandOf(s.shading), h.name);
    }
    const Scene gouraudBlinn = parse({"--shading", "gouraud", "--specular-model", "blinn"});
    EXPECT_EQ(gouraudBlinn.shading.evaluate, Evaluate::Vertex);
    EXPECT_EQ(gouraudBlinn.shading.specular, SpecularModel::Blinn);
    EXPECT_FALSE(shorthandOf(gouraudBlinn.shading).has_value());
    EXPECT_EQ(parse({"--evaluate", "vertex", "--specular-model", "blinn"}).shading,
              gouraudBlinn.shading);
}

TEST(SceneFlags, LightsFromTheCommandLineAreExactlyThose) {
    const Scene s =
        parse({"--light", "point:position=1.2,1,2:color=1,1,1:attenuation=1,0.09,0.032", "--light",
               "directional:direction=-0.2,-1,-0.3:color=0.4,0.4,0.4", "--light",
               "spot:position=0,0,3:direction=0,0,-1:cutoff=12.5,17.5:color=1,1,1:"
               "attenuation=1,0.09,0.032"});
    ASSERT_EQ(s.lights.size(), 3u);
    EXPECT_EQ(s.lights[0].attenuation, glm::vec3(1.0f, 0.09f, 0.032f));
    EXPECT_EQ(s.lights[1].kind, LightKind::Directional);
    EXPECT_EQ(s.lights[1].direction, glm::vec3(-0.2f, -1.0f, -0.3f));
    EXPECT_EQ(s.lights[2].kind, LightKind::Spot);
    EXPECT_EQ(s.lights[2].cutoffDegrees, glm::vec2(12.5f, 17.5f));
    // Omitted keys take their defaults.
    const Scene d = parse({"--light", "spot:position=0,0,3"});
    EXPECT_EQ(d.lights[0].color, glm::vec3(1.0f));
    EXPECT_EQ(d.lights[0].attenuation, glm::vec3(1.0f, 0.0f, 0.0f));
    EXPECT_EQ(d.lights[0].cutoffDegrees, glm::vec2(12.5f, 17.5f));
}

struct BadLight {
    std::string name;
    std::vector<std::string> args;
    std::vector<std::string> pieces;  // each must be in the message
};

void PrintTo(const BadLight& b, std::ostream* os) {
    for (const std::string& a : b.args) *os << a << " ";
}

class BadLightFlag : public ::testing::TestWithParam<BadLight> {};

TEST_P(BadLightFlag, NamesTheLightTheKeyTheValueAndWhatIsAccepted) {
    try {
        parse(GetParam().args);
        FAIL() << "accepted";
    } catch (const UsageError& e) {
        const std::string msg = e.what();
        for (const std::string& piece : GetParam().pieces) {
            EXPECT_NE(msg.find(piece), std::string::npos) << piece << " not in: " << msg;
        }
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Table, BadLightFlag,
    ::testing::Values(
        BadLight{"unknown_kind",
                 {"--light", "lamp:position=1,2,3"},
                 {"--light 0", "lamp", "point, directional or spot"}},
        BadLight{"unknown_key_on_light_1",
                 {"--light", "point", "--light", "spot:cutof=10,20"},
                 {"--light 1", "cutof",
                  "position, direction, color, attenuation, ambient, diffuse, specular, "
                  "ambient-falloff, follow-camera, cutoff"}},
        BadLight{"position_on_a_directional_light",
                 {"--light", "directional:position=1,2,3"},
                 {"--light 0", "position", "a directional light takes direction, color"}},
        BadLight{"negative_attenuation",
                 {"--light", "point:attenuation=1,-2,0"},
                 {"--light 0: attenuation", "\"1,-2,0\"", "[0, 1000]"}},
        BadLight{"zero_attenuation",
                 {"--light", "point:attenuation=0,0,0"},
                 {"--light 0: attenuation", "not all zero"}},
        BadLight{"cutoff_inner_above_outer",
                 {"--light", "spot:cutoff=20,10"},
                 {"--light 0: cutoff", "inner less than outer"}},
        BadLight{
            "cutoff_beyond_90", {"--light", "spot:cutoff=10,95"}, {"--light 0: cutoff", "[0, 90]"}},
        BadLight{"zero_direction",
                 {"--light", "spot:direction=0,0,0"},
                 {"--light 0: direction", "not all zero"}},
        BadLight{
            "color_of_two_numbers", {"--light", "point:color=1,1"}, {"--light 0: color", "R,G,B"}},
        BadLight{"key_without_value", {"--light", "point:color"}, {"--light 0", "KEY=VALUE"}},
        // The second had silently won.
        BadLight{"key_given_twice",
                 {"--light", "point:color=1,0,0:color=0,1,0"},
                 {"--light 0", "\"color\"", "given twice"}},
        // "not all zero" alone had called 1e-30 what it is not.
        BadLight{"direction_too_short",
                 {"--light", "spot:direction=1e-30,0,0"},
                 {"--light 0: direction", "a length of at least 1e-06"}},
        // Inner is less than outer here; what is wrong is that their cosines are equal.
        BadLight{"cutoff_too_close",
                 {"--light", "spot:cutoff=0,1e-7"},
                 {"--light 0: cutoff", "cosines differ", "0.02 apart"}},
        // Exercise 1's path moves a position: the time had been taken and done nothing.
        BadLight{"time_with_a_directional_light",
                 {"--light", "directional", "--time", "3"},
                 {"--time", "directional light", "no position"}},
        BadLight{"nine_lights",
                 {"--light", "point", "--light", "point", "--light", "point", "--light", "point",
                  "--light", "point", "--light", "point", "--light", "point", "--light", "point",
                  "--light", "point"},
                 {"at most 8 lights", "got 9"}},
        BadLight{"light_pos_on_a_directional_light",
                 {"--light", "directional", "--light-pos", "1,2,3"},
                 {"--light-pos", "directional light", "no position"}}),
    [](const auto& p) { return p.param.name; });

TEST(SceneFlags, CameraOnTheTargetOrLookingStraightDownIsRefused) {
    EXPECT_THROW(parse({"--camera", "1,1,1", "--target", "1,1,1"}), UsageError);
    EXPECT_THROW(parse({"--camera", "0,5,0", "--target", "0,0,0"}), UsageError);
}

std::vector<std::string> commandWords(const std::string& command) {
    std::vector<std::string> words;
    std::istringstream in(command);
    for (std::string w; in >> w;) words.push_back(w);
    return std::vector<std::string>(words.begin() + 4, words.end());  // after "... -o FILE"
}

TEST(SceneFlags, TheCommandForASceneGivesTheSceneBackBitForBit) {
    Scene s =
        parse({"--size",    "640x480",       "--camera",  "2,3,4",           "--fov",
               "60",        "--light-color", "1,0.9,0.8", "--ambient",       "0.1",
               "--shading", "blinn",         "--rotate",  "30,1,0,0",        "--translate",
               "0.5,0,0",   "--time",        "2.25",      "--no-light-cube", "--specular-guard",
               "off",       "--mesh",        "sphere",    "--normal-matrix", "off"});
    s.camera.position = {3.14159274f, -0.1f, 1.0f / 3.0f};
    s.time = 1234.567890123456789;
    const auto command = renderCommandFor(s, "out.png");
    ASSERT_TRUE(command.has_value());
    EXPECT_EQ(command->rfind("phonglab render -o out.png", 0), 0u) << *command;
    const Scene back = parse(commandWords(*command));
    EXPECT_EQ(back, s) << *command;
    EXPECT_EQ(renderCommandFor(Scene{}, "x.png"), "phonglab render -o x.png");
}

TEST(SceneFlags, SeveralLightsGoIntoTheCommandAsLightFlags) {
    Scene s;
    s.lights = {Light{}, Light{}};
    s.lights[1].kind = LightKind::Spot;
    s.lights[1].attenuation = {1.0f, 0.09f, 0.032f};
    s.lights[1].cutoffDegrees = {10.0f, 20.0f};
    const auto command = renderCommandFor(s, "o.png");
    ASSERT_TRUE(command.has_value());
    EXPECT_EQ(parse(commandWords(*command)), s) << *command;
}

TEST(SceneFlags, ScenesFlagsCannotSayHaveNoCommand) {
    Scene s;
    s.objects.push_back(Object{});
    EXPECT_FALSE(renderCommandFor(s, "o.png").has_value());
    Scene m;
    m.materials.push_back(MaterialSpec{});
    EXPECT_FALSE(renderCommandFor(m, "o.png").has_value());
}

}  // namespace
}  // namespace phonglab

namespace phonglab {
namespace {

TEST(GridFlags, TheGridAndTheOtherObjectsMayNotPassTheLimit) {
    EXPECT_EQ(parse({"--grid", "100,100,10"}).grid, glm::ivec3(100, 100, 10));
    try {
        parse({"--grid", "100,100,11"});
        FAIL() << "110,000 copies were accepted";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("--grid"), std::string::npos) << e.what();
    }
    // In a scene file, with a second object beside the grid.
    Scene s;
    s.grid = {100, 100, 10};
    s.objects.push_back(Object{});
    try {
        validateScene(s, "scene.json");
        FAIL() << "100,001 objects were accepted";
    } catch (const UsageError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("/grid"), std::string::npos) << msg;
        EXPECT_NE(msg.find("100000"), std::string::npos) << msg;
    }
}

}  // namespace
}  // namespace phonglab

namespace phonglab {
namespace {

// Each light key is taken by exactly the kinds whose traits (lighting/light_terms.h) have what
// it sets: the schema's masks are made from that one table.
TEST(LightKinds, EachKeyBelongsToTheKindsWhoseTraitsHaveIt) {
    for (std::size_t k = 0; k < kLightKindNames.size(); ++k) {
        const LightKind kind = static_cast<LightKind>(k);
        const LightKindTraits t = kLightKindTraits[k];
        for (const Param<Light>& p : lightParams()) {
            bool expected = true;
            if (p.spec.key == "position" || p.spec.key == "attenuation" ||
                p.spec.key == "ambient-falloff" || p.spec.key == "follow-camera")
                expected = t.positioned;
            if (p.spec.key == "direction") expected = t.aimed;
            if (p.spec.key == "cutoff") expected = t.cone;
            EXPECT_EQ(hasKey(p, kind), expected) << kLightKindNames[k] << " " << p.spec.key;
        }
        EXPECT_EQ(hasPosition(kind), t.positioned) << kLightKindNames[k];
    }
    // Every kind's bit, and none beyond the table.
    for (std::size_t k = 0; k < kLightKindNames.size(); ++k)
        EXPECT_TRUE((kAllLightKinds >> k) & 1u);
    EXPECT_EQ(kAllLightKinds >> kLightKindNames.size(), 0u);
}

}  // namespace
}  // namespace phonglab
