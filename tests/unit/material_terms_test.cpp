// A material's terms as strengths or colours of their own, and the Materials chapter's table:
// the values the chapter prints, the flags and scene keys that give them, what is refused and
// how it is named, and what a scene file writes back.
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/scene_file.h"
#include "scene/material_table.h"
#include "scene/scene_flags.h"
#include "scene/scene_json.h"
#include "scene/usage_error.h"

namespace phonglab {
namespace {

std::string sceneWithMaterial(const std::string& material) {
    return R"({"format": "phonglab-scene", "version": 1, "materials": [)" + material + "]}";
}

// What a scene file's text gives, or the message it is refused with.
std::string refusal(const std::string& text) {
    try {
        (void)parseSceneText(text, "s.json");
    } catch (const UsageError& e) {
        return e.what();
    }
    return "";
}

TEST(MaterialTable, HasTheChaptersTwentyFourWithItsCheckValues) {
    ASSERT_EQ(kMaterialTable.size(), 24u);
    std::set<std::string_view> names(kMaterialTableNames.begin(), kMaterialTableNames.end());
    EXPECT_EQ(names.size(), 24u);
    const TableMaterial& emerald = *findTableMaterial("emerald");
    EXPECT_EQ(emerald.ambient, glm::vec3(0.0215f, 0.1745f, 0.0215f));
    EXPECT_EQ(emerald.diffuse, glm::vec3(0.07568f, 0.61424f, 0.07568f));
    EXPECT_EQ(emerald.specular, glm::vec3(0.633f, 0.727811f, 0.633f));
    EXPECT_FLOAT_EQ(withTableMaterial({}, emerald).shininess, 76.8f);  // 0.6 x 128
    EXPECT_EQ(findTableMaterial("gold")->diffuse, glm::vec3(0.75164f, 0.60648f, 0.22648f));
    const TableMaterial& cyan = *findTableMaterial("cyan-plastic");
    EXPECT_EQ(cyan.ambient, glm::vec3(0.0f, 0.1f, 0.06f));
    EXPECT_EQ(cyan.diffuse, glm::vec3(0.0f, 0.50980392f, 0.50980392f));
    EXPECT_EQ(cyan.specular, glm::vec3(0.50196078f));
    EXPECT_FLOAT_EQ(withTableMaterial({}, cyan).shininess, 32.0f);
    EXPECT_EQ(findTableMaterial("mithril"), nullptr);
}

TEST(MaterialTable, EachEntryIsFoundBackFromItsValuesAndAChangeLosesIt) {
    for (std::size_t i = 0; i < kMaterialTable.size(); ++i) {
        const MaterialSpec m = withTableMaterial(MaterialSpec{}, kMaterialTable[i]);
        EXPECT_EQ(tableMaterialOf(m), i) << kMaterialTable[i].name;
        MaterialSpec changed = m;
        changed.shininess += 1.0f;
        EXPECT_FALSE(tableMaterialOf(changed).has_value());
    }
    EXPECT_FALSE(tableMaterialOf(MaterialSpec{}).has_value());
}

// A strength multiplies the object colour; a colour replaces both, with strength 1.
TEST(MaterialSpec, ResolvesEachTermToItsStrengthAndColour) {
    MaterialSpec s;
    s.color = {0.2f, 0.4f, 0.6f};
    s.ambient = 0.3f;
    s.diffuseColor = glm::vec3(0.7f, 0.1f, 0.0f);
    const Material m = resolveMaterial(s, glm::vec3(0.5f));
    EXPECT_EQ(m.ambient, 0.3f);
    EXPECT_EQ(m.ambientColor, s.color * 0.5f);
    EXPECT_EQ(m.diffuse, 1.0f);
    EXPECT_EQ(m.diffuseColor, glm::vec3(0.35f, 0.05f, 0.0f));
    EXPECT_EQ(m.specular, s.specular);
    EXPECT_EQ(m.specularColor, s.color * 0.5f);
    EXPECT_TRUE(hasTermColours(s));
    EXPECT_FALSE(hasTermColours(MaterialSpec{}));
}

TEST(MaterialFlags, TakeAStrengthOrAColourAndTheTablesName) {
    const Scene s = sceneFromArgs({"--ambient", "0.0215,0.1745,0.0215", "--diffuse", "0.8"});
    EXPECT_EQ(s.materials[0].ambientColor, glm::vec3(0.0215f, 0.1745f, 0.0215f));
    EXPECT_FALSE(s.materials[0].diffuseColor.has_value());
    EXPECT_EQ(s.materials[0].diffuse, 0.8f);
    // A strength after a colour gives the term its strength back.
    const Scene back = sceneFromArgs({"--ambient", "0.1,0.2,0.3", "--ambient", "0.4"});
    EXPECT_FALSE(back.materials[0].ambientColor.has_value());
    EXPECT_EQ(back.materials[0].ambient, 0.4f);
    // The table's material, then the flags after it term by term.
    const Scene gold = sceneFromArgs({"--material", "gold", "--specular", "0.2"});
    EXPECT_EQ(gold.materials[0].diffuseColor, findTableMaterial("gold")->diffuse);
    EXPECT_FALSE(gold.materials[0].specularColor.has_value());
    EXPECT_EQ(gold.materials[0].specular, 0.2f);
    EXPECT_FLOAT_EQ(gold.materials[0].shininess, 51.2f);
}

TEST(MaterialFlags, BadTermsAndNamesAreNamedWithWhatIsAccepted) {
    struct Bad {
        std::vector<std::string> args;
        std::string says;
    };
    const std::vector<Bad> cases = {
        {{"--ambient", "0.1,0.2"}, "--ambient \"0.1,0.2\""},              // two numbers
        {{"--diffuse", "0.1,nan,0.3"}, "--diffuse \"0.1,nan,0.3\""},      // NaN
        {{"--specular", "-0.1,0.2,0.3"}, "--specular \"-0.1,0.2,0.3\""},  // negative
        {{"--specular", "0.1,11,0.3"}, "--specular \"0.1,11,0.3\""},      // past the range
        {{"--material", "gld"}, "did you mean gold?"},
    };
    for (const Bad& b : cases) {
        try {
            (void)sceneFromArgs(b.args);
            ADD_FAILURE() << b.args[1] << " was taken";
        } catch (const UsageError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(b.says), std::string::npos) << what;
            if (b.args[0] != "--material") {
                EXPECT_NE(what.find("or R,G,B"), std::string::npos) << what;
            }
        }
    }
}

TEST(MaterialSceneFile, TakesNumbersOrColoursAndTheTablesName) {
    const Scene s =
        parseSceneText(sceneWithMaterial(R"({"ambient": [0.0215, 0.1745, 0.0215], "diffuse": 1.0},
                             {"material": "jade", "shininess": 20})"),
                       "s.json");
    EXPECT_EQ(s.materials[0].ambientColor, glm::vec3(0.0215f, 0.1745f, 0.0215f));
    EXPECT_EQ(s.materials[0].diffuse, 1.0f);
    // The entry first, its other keys over it, whatever their order in the file.
    EXPECT_EQ(s.materials[1].diffuseColor, findTableMaterial("jade")->diffuse);
    EXPECT_EQ(s.materials[1].shininess, 20.0f);
}

TEST(MaterialSceneFile, BadTermsAreNamedByTheirPath) {
    EXPECT_NE(refusal(sceneWithMaterial(R"({"ambient": [0.1, 0.2]})"))
                  .find("/materials/0/ambient: expected a number in [0, 10] (a strength) or 3 "
                        "numbers in [0, 10] (a colour), got [0.1,0.2]"),
              std::string::npos);
    EXPECT_NE(refusal(sceneWithMaterial(R"({"diffuse": [0.1, -0.2, 0.3]})"))
                  .find("/materials/0/diffuse: expected"),
              std::string::npos);
    EXPECT_NE(refusal(sceneWithMaterial(R"({"specular": "red"})")).find("/materials/0/specular"),
              std::string::npos);
    const std::string name = refusal(sceneWithMaterial(R"({"material": "goldd"})"));
    EXPECT_NE(name.find("/materials/0/material: expected one of emerald"), std::string::npos)
        << name;
    EXPECT_NE(name.find("did you mean gold?"), std::string::npos) << name;
    EXPECT_NE(refusal(sceneWithMaterial(R"({"material": 3})")).find("/materials/0/material"),
              std::string::npos);
}

// --save-scene writes each term as given (a colour as its three numbers, a strength as one), and
// the table's values, not its name; reading it back gives the same scene.
TEST(MaterialSceneFile, WritesWhatWasGivenAndReadsItBack) {
    const Scene s = sceneFromArgs({"--material", "emerald", "--diffuse", "0.9"});
    const std::string text = sceneJsonText(s);
    const nlohmann::json j = nlohmann::json::parse(text);
    const nlohmann::json& m = j["materials"][0];
    EXPECT_EQ(m["ambient"], nlohmann::json::parse("[0.0215, 0.1745, 0.0215]"));
    EXPECT_EQ(m["diffuse"], 0.9);
    EXPECT_EQ(m["specular"], nlohmann::json::parse("[0.633, 0.727811, 0.633]"));
    EXPECT_EQ(m["shininess"], 76.8);
    EXPECT_FALSE(m.contains("material"));
    EXPECT_EQ(parseSceneText(text, "s.json"), s);
    // And the command that draws it says the same.
    const auto flags = flagsFor(s);
    ASSERT_TRUE(flags.has_value());
    EXPECT_EQ(sceneFromArgs(*flags), s);
}

}  // namespace
}  // namespace phonglab
