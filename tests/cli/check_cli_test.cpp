// `phonglab check`: the project's own solutions of the chapter's exercises pass, and mutants of
// them (one change each) fail with the right diagnosis or pass with the constants they changed,
// through the real binary.
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/image.h"
#include "image/png_io.h"
#include "support/exercise_cases.h"
#include "support/run_process.h"
#include "support/test_folder.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;
using test::runPhonglab;

const fs::path kData = fs::path(PHONGLAB_SOURCE_DIR) / "tests/data/exercises";

std::string exerciseText(const fs::path& p) {
    return test::fileText(p);
}

// The solution `file` with `from` replaced by `to` (which must be there), written to a folder.
fs::path mutant(const std::string& name, const std::string& file, const std::string& from,
                const std::string& to) {
    std::string text = exerciseText(kData / file);
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << file << " has no " << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    const fs::path dir = test::freshTestFolder("check-" + name);
    const fs::path out = dir / fs::path(file).filename();
    std::ofstream(out) << text;
    return out;
}

nlohmann::json check(const std::string& exercise, const fs::path& vert, const fs::path& frag,
                     int expectedExit, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"check",      exercise,      "--vertex", vert.string(),
                                     "--fragment", frag.string(), "--json"};
    args.insert(args.end(), extra.begin(), extra.end());
    const test::ProcessResult r = runPhonglab(args);
    EXPECT_EQ(r.exitCode, expectedExit) << r.out << r.err;
    try {
        return nlohmann::json::parse(r.out);
    } catch (const std::exception&) {
        ADD_FAILURE() << "not JSON: " << r.out << r.err;
        return {};
    }
}

struct Solution {
    const char* exercise;
    const char* vert;
    const char* frag;
};
constexpr Solution kSolutions[] = {{"diffuse", "phong.vert", "diffuse.frag"},
                                   {"specular", "phong.vert", "phong.frag"},
                                   {"blinn", "phong.vert", "blinn.frag"},
                                   {"view-space", "view_space.vert", "view_space.frag"},
                                   {"gouraud", "gouraud.vert", "gouraud.frag"}};

TEST(Check, TheProjectsOwnSolutionsPassWithTheChaptersConstants) {
    for (const Solution& s : kSolutions) {
        const nlohmann::json j = check(s.exercise, kData / s.vert, kData / s.frag, 0);
        ASSERT_TRUE(j.is_object()) << s.exercise;
        EXPECT_TRUE(j["passed"].get<bool>()) << s.exercise << j.dump(1);
        EXPECT_GE(j["scenes"].size(), 12u);
        EXPECT_NEAR(j["found"]["ambient"].get<double>(), 0.1, 0.005) << s.exercise;
        EXPECT_NEAR(j["found"]["diffuse"].get<double>(), 1.0, 0.01) << s.exercise;
        if (std::string(s.exercise) != "diffuse") {
            EXPECT_NEAR(j["found"]["shininess"].get<double>(), 32.0, 0.5) << s.exercise;
        }
        EXPECT_TRUE(j["diagnosis"].is_null());
    }
}

TEST(Check, AChangedStrengthOrShininessPassesWithTheNewValueFound) {
    const fs::path frag =
        mutant("constants", "phong.frag", "ambientStrength = 0.1", "ambientStrength = 0.25");
    std::string text = exerciseText(frag);
    text.replace(text.find("0.0), 32.0)"), 11, "0.0), 64.0)");
    std::ofstream(frag) << text;
    const nlohmann::json j = check("specular", kData / "phong.vert", frag, 0);
    EXPECT_NEAR(j["found"]["ambient"].get<double>(), 0.25, 0.005);
    EXPECT_NEAR(j["found"]["shininess"].get<double>(), 64.0, 1.0);
}

TEST(Check, SwappedColourUniformsPassWhereTheProductIsTheSame) {
    // (a + d + s) * lightColor * objectColor: the chapter's formula is symmetric in the two.
    const fs::path frag =
        mutant("swapped", "phong.frag", "uniform vec3 lightColor;\nuniform vec3 objectColor;",
               "uniform vec3 objectColor;\nuniform vec3 lightColor;");
    std::string text = exerciseText(frag);
    for (std::size_t at = 0; (at = text.find("lightColor", at)) != std::string::npos;) {
        text.replace(at, 10, "LIGHTCOLOR");
    }
    for (std::size_t at = 0; (at = text.find("objectColor", at)) != std::string::npos;) {
        text.replace(at, 11, "lightColor");
    }
    for (std::size_t at = 0; (at = text.find("LIGHTCOLOR", at)) != std::string::npos;) {
        text.replace(at, 10, "objectColor");
    }
    std::ofstream(frag) << text;
    EXPECT_TRUE(check("specular", kData / "phong.vert", frag, 0)["passed"].get<bool>());
}

// One change to a solution (a few edits where one mistake needs them, as view-pos-origin's
// renamed uniform), and what the check must say of it: passed, or failed with the mistake named.
struct Edit {
    const char* file;  // which of the pair: "vert" or "frag"
    const char* from;
    const char* to;
};
struct Mutant {
    const char* name;
    const char* exercise;
    const char* vert;
    const char* frag;
    std::vector<Edit> edits;
    const char* mistake;  // the named mistake, or nullptr
    // Without a mistake: the terms' verdicts it must get (it fails), or none (it passes).
    std::vector<std::pair<const char*, const char*>> terms = {};
};

const std::vector<Mutant>& mutants() {
    static const std::vector<Mutant> table = {
        {"specular-no-normal-matrix",
         "specular",
         "phong.vert",
         "phong.frag",
         {{"vert", "mat3(transpose(inverse(model))) * aNormal", "mat3(model) * aNormal"}},
         "no-normal-matrix"},
        {"specular-reversed-light",
         "specular",
         "phong.vert",
         "phong.frag",
         {{"frag", "normalize(lightPos - FragPos)", "normalize(FragPos - lightPos)"}},
         "reversed-light"},
        {"specular-reflect-sign",
         "specular",
         "phong.vert",
         "phong.frag",
         {{"frag", "reflect(-lightDir, norm)", "reflect(lightDir, norm)"}},
         "reflect-sign"},
        // view-reversed draws the same images as reflect-sign (-R.V either way): named second.
        {"specular-view-reversed",
         "specular",
         "phong.vert",
         "phong.frag",
         {{"frag", "normalize(viewPos - FragPos)", "normalize(FragPos - viewPos)"}},
         "reflect-sign"},
        {"specular-view-pos-never-set",
         "specular",
         "phong.vert",
         "phong.frag",
         {{"frag", "uniform vec3 viewPos;", "uniform vec3 viewPosition;"},
          {"frag", "viewPos - FragPos", "viewPosition - FragPos"}},
         "view-pos-origin"},
        {"specular-no-clamp",
         "specular",
         "phong.vert",
         "phong.frag",
         {{"frag", "max(dot(norm, lightDir), 0.0)", "dot(norm, lightDir)"}},
         "no-clamp"},
        {"specular-unnormalized",
         "specular",
         "phong.vert",
         "phong.frag",
         {{"frag", "normalize(Normal)", "Normal"},
          {"frag", "normalize(lightPos - FragPos)", "(lightPos - FragPos)"}},
         "unnormalized"},
        // The surface taken to view space in the vertex shader, the light and the camera left in
        // world space in the fragment shader.
        {"specular-mixed-spaces",
         "specular",
         "phong.vert",
         "phong.frag",
         {{"vert", "vec3(model * vec4(aPos, 1.0))", "vec3(view * model * vec4(aPos, 1.0))"},
          {"vert", "mat3(transpose(inverse(model)))", "mat3(transpose(inverse(view * model)))"},
          {"vert", "projection * view * vec4(FragPos, 1.0)", "projection * vec4(FragPos, 1.0)"}},
         "mixed-spaces"},
        // Exercise 3 with the light never taken to view space: not one of the eight, the view
        // space exercise's slip.
        {"view-space-light-in-world",
         "view-space",
         "view_space.vert",
         "view_space.frag",
         {{"vert", "LightPos = vec3(view * vec4(lightPos, 1.0));", "LightPos = lightPos;"}},
         "light-left-in-world-space"},
        // A normalize() missing on one vector: not the unnormalized mistake (both), so the terms
        // are named: the normal's length scales diffuse and highlight, not the ambient.
        {"specular-normal-not-normalized",
         "specular",
         "phong.vert",
         "phong.frag",
         {{"frag", "normalize(Normal)", "Normal"}},
         nullptr,
         {{"ambient", "ok"}, {"diffuse", "wrong"}}},
        {"specular-light-direction-not-normalized",
         "specular",
         "phong.vert",
         "phong.frag",
         {{"frag", "normalize(lightPos - FragPos)", "(lightPos - FragPos)"}},
         nullptr,
         {{"diffuse", "wrong"}}},
        {"gouraud-no-normal-matrix",
         "gouraud",
         "gouraud.vert",
         "gouraud.frag",
         {{"vert", "mat3(transpose(inverse(model))) * aNormal", "mat3(model) * aNormal"}},
         "no-normal-matrix"},
        {"gouraud-reversed-light",
         "gouraud",
         "gouraud.vert",
         "gouraud.frag",
         {{"vert", "normalize(lightPos - Position)", "normalize(Position - lightPos)"}},
         "reversed-light"},
        {"diffuse-no-clamp",
         "diffuse",
         "phong.vert",
         "diffuse.frag",
         {{"frag", "max(dot(norm, lightDir), 0.0)", "dot(norm, lightDir)"}},
         "no-clamp"},
        {"blinn-view-reversed",
         "blinn",
         "phong.vert",
         "blinn.frag",
         {{"frag", "normalize(viewPos - FragPos)", "normalize(FragPos - viewPos)"}},
         "view-reversed"},
        // Constants changed: they pass, with the new values found (checked below).
        {"gouraud-shininess-8",
         "gouraud",
         "gouraud.vert",
         "gouraud.frag",
         {{"vert", "0.0), 32.0)", "0.0), 8.0)"}},
         nullptr},
        {"diffuse-ambient-0.3",
         "diffuse",
         "phong.vert",
         "diffuse.frag",
         {{"frag", "ambientStrength = 0.1", "ambientStrength = 0.3"}},
         nullptr},
        {"blinn-specular-1",
         "blinn",
         "phong.vert",
         "blinn.frag",
         {{"frag", "specularStrength = 0.5", "specularStrength = 1.0"}},
         nullptr},
    };
    return table;
}

// The mutant's two files, in a folder of its own.
std::pair<fs::path, fs::path> mutantFiles(const Mutant& m) {
    const fs::path dir = test::freshTestFolder("check-" + std::string(m.name));
    std::string vert = exerciseText(kData / m.vert), frag = exerciseText(kData / m.frag);
    for (const Edit& e : m.edits) {
        std::string& text = std::string(e.file) == "vert" ? vert : frag;
        const std::size_t at = text.find(e.from);
        EXPECT_NE(at, std::string::npos) << m.name << ": no " << e.from;
        if (at != std::string::npos) text.replace(at, std::string(e.from).size(), e.to);
    }
    std::ofstream(dir / m.vert) << vert;
    std::ofstream(dir / m.frag) << frag;
    return {dir / m.vert, dir / m.frag};
}

// A gtest name for a case: its letters and digits, '_' for the rest.
std::string caseName(std::string n) {
    for (char& c : n) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    return n;
}

class CheckMutant : public testing::TestWithParam<Mutant> {};

TEST_P(CheckMutant, FailsWithItsMistakeNamedOrPassesWithItsConstantsFound) {
    const Mutant& m = GetParam();
    const auto [vert, frag] = mutantFiles(m);
    const std::string name = m.name;
    const bool fails = m.mistake != nullptr || !m.terms.empty();
    const nlohmann::json j = check(m.exercise, vert, frag, fails ? 1 : 0);
    ASSERT_TRUE(j.is_object());
    EXPECT_EQ(j["passed"].get<bool>(), !fails) << j.dump(1);
    if (fails) {
        // The first wrong line: one the mutant changed, in the file it changed.
        const nlohmann::json& line = j["diagnosis"]["line"];
        ASSERT_TRUE(line.is_object()) << j["diagnosis"].dump(1);
        bool edited = false;
        for (const Edit& e : m.edits) {
            const fs::path file = std::string(e.file) == "vert" ? vert : frag;
            edited = edited || (line["file"] == file.string() && std::string(e.to).size() > 0 &&
                                line["code"].get<std::string>().find(e.to) != std::string::npos);
        }
        // Mixed spaces: the vertex stage's values are right in view space; the first wrong one
        // is where the fragment stage mixes them with world-space uniforms.
        if (m.mistake != nullptr && std::string(m.mistake) == "mixed-spaces") {
            edited =
                line["relation"].get<std::string>().find("different spaces") != std::string::npos;
        }
        EXPECT_TRUE(edited) << line.dump(1);
    }
    if (m.mistake != nullptr) {
        ASSERT_TRUE(j["diagnosis"].is_object());
        EXPECT_EQ(j["diagnosis"]["mistake"], m.mistake) << j["diagnosis"].dump(1);
        // The constants are the solution's, found under the mistake.
        EXPECT_NEAR(j["found"]["ambient"].get<double>(), 0.1, 0.005) << j["found"].dump();
    } else if (fails) {
        ASSERT_TRUE(j["diagnosis"].is_object());
        EXPECT_TRUE(j["diagnosis"]["mistake"].is_null()) << j["diagnosis"].dump(1);
        for (const auto& [term, verdict] : m.terms) {
            EXPECT_EQ(j["diagnosis"]["terms"][term], verdict) << term << j["diagnosis"].dump(1);
        }
    } else if (name == "gouraud-shininess-8") {
        EXPECT_NEAR(j["found"]["shininess"].get<double>(), 8.0, 0.5) << j["found"].dump();
        EXPECT_NEAR(j["found"]["specular"].get<double>(), 1.0, 0.01) << j["found"].dump();
    } else if (name == "diffuse-ambient-0.3") {
        EXPECT_NEAR(j["found"]["ambient"].get<double>(), 0.3, 0.005) << j["found"].dump();
    } else if (name == "blinn-specular-1") {
        EXPECT_NEAR(j["found"]["specular"].get<double>(), 1.0, 0.01) << j["found"].dump();
    }
}

INSTANTIATE_TEST_SUITE_P(Mutants, CheckMutant, testing::ValuesIn(mutants()),
                         [](const testing::TestParamInfo<Mutant>& p) {
                             return caseName(p.param.name);
                         });

TEST(Check, APerFragmentProgramGivenToGouraudIsNamedAsSuch) {
    const nlohmann::json j = check("gouraud", kData / "phong.vert", kData / "phong.frag", 1);
    EXPECT_NE(j["diagnosis"]["message"].get<std::string>().find("per fragment"), std::string::npos)
        << j["diagnosis"].dump(1);
}

TEST(Check, AWorldSpaceProgramPassesViewSpaceWithAHint) {
    const nlohmann::json j = check("view-space", kData / "phong.vert", kData / "phong.frag", 0);
    ASSERT_EQ(j["hints"].size(), 1u);
    EXPECT_NE(j["hints"][0].get<std::string>().find("world space"), std::string::npos);
}

TEST(Check, TheSpecularProgramFailsTheDiffuseExerciseOnItsSpecularTerm) {
    const nlohmann::json j = check("diffuse", kData / "phong.vert", kData / "phong.frag", 1);
    EXPECT_EQ(j["diagnosis"]["terms"]["specular"], "wrong") << j["diagnosis"].dump(1);
    EXPECT_EQ(j["diagnosis"]["terms"]["ambient"], "ok") << j["diagnosis"].dump(1);
}

TEST(Check, ACompileErrorNamesTheFileAndLineAndExitsTwo) {
    const fs::path frag = mutant("syntax", "phong.frag", "float ambientStrength = 0.1;",
                                 "float ambientStrength = 0.1");
    const test::ProcessResult r =
        runPhonglab({"check", "specular", "--vertex", (kData / "phong.vert").string(), "--fragment",
                     frag.string()});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find(frag.string() + ":16:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("ambientStrength"), std::string::npos) << r.err;  // the line quoted
}

TEST(Check, AFailingCheckWritesYoursExpectedAndTheDifference) {
    const fs::path frag =
        mutant("images", "phong.frag", "reflect(-lightDir, norm)", "reflect(lightDir, norm)");
    const fs::path out = test::freshTestFolder("check-images-out");
    check("specular", kData / "phong.vert", frag, 1, {"-o", out.string()});
    for (const char* f : {"yours.png", "expected.png", "difference.png"}) {
        ASSERT_TRUE(fs::is_regular_file(out / f)) << f;
    }
    // The images of a wrong program and the reference: both drawn (more than the background),
    // different, and the difference not black everywhere.
    const Image yours = readPng(out / "yours.png"), expected = readPng(out / "expected.png");
    const Image diff = readPng(out / "difference.png");
    EXPECT_NE(yours, expected);
    auto drawn = [](const Image& img) {  // pixels that are not the background's colour
        int n = 0;
        for (int y = 0; y < img.height(); ++y) {
            for (int x = 0; x < img.width(); ++x) n += img.at(x, y) == img.at(0, 0) ? 0 : 1;
        }
        return n;
    };
    EXPECT_GT(drawn(expected), 3000);
    EXPECT_GT(drawn(yours), 3000);
    bool lit = false;
    for (int y = 0; y < diff.height() && !lit; ++y) {
        for (int x = 0; x < diff.width() && !lit; ++x) lit = diff.at(x, y).r + diff.at(x, y).g > 60;
    }
    EXPECT_TRUE(lit) << "the difference image is dark everywhere";
}

// expected.png is what the program should draw: the reference at the constants the shader
// declares (ambientStrength 0.1, specularStrength 0.5, pow's 32), not at what a wrong program's
// images fit (a missing normalize fits "diffuse 2.12"), and the check says which. The chapter's
// own program draws it, to the threshold.
TEST(Check, ExpectedIsDrawnAtTheConstantsTheShaderDeclares) {
    const fs::path frag = mutant("expected-at", "phong.frag", "normalize(Normal)", "Normal");
    const fs::path out = test::freshTestFolder("check-expected-at-out");
    const nlohmann::json j = check("specular", kData / "phong.vert", frag, 1, {"-o", out.string()});
    ASSERT_TRUE(j.is_object());
    EXPECT_NE(j["expected_at"].get<std::string>().find("the constants your shader declares "
                                                       "(ambient 0.1, diffuse 1, specular 0.5, "
                                                       "shininess 32"),
              std::string::npos)
        << j["expected_at"];
    // The failing scene, drawn by the chapter's own program.
    std::string scene;
    std::size_t index = 0;
    for (std::size_t i = 0; i < j["scenes"].size() && scene.empty(); ++i) {
        if (!j["scenes"][i]["passed"].get<bool>()) {
            scene = j["scenes"][i]["name"];
            index = i;
        }
    }
    ASSERT_FALSE(scene.empty());
    const nlohmann::json right = check("specular", kData / "phong.vert", kData / "phong.frag", 0);
    std::string command = right["scenes"][index]["command"].get<std::string>();
    const fs::path chapter = out / "chapter.png";
    command = command.substr(0, command.rfind(" -o ")) + " -o " + chapter.string();
    std::vector<std::string> args;
    std::istringstream words(command.substr(std::string("phonglab ").size()));
    for (std::string w; words >> w;) args.push_back(w);
    const test::ProcessResult r = runPhonglab(args);
    ASSERT_EQ(r.exitCode, 0) << command << r.err;
    // GL against the reference: the GL tests' mean, and the silhouette's pixels (which either
    // side may cover) the only ones over 3 steps.
    const Image a = readPng(chapter), b = readPng(out / "expected.png");
    const ImageDifference d = compareImages(a, b);
    EXPECT_LE(d.worstMean(), 0.5) << scene;
    EXPECT_LT(pixelsOver(a, b, 3), static_cast<std::size_t>(a.width() * a.height()) / 200) << scene;
}

// A starter with its terms still TODOs: no scene passes the exercise (each matches only
// without the terms), the text says which are missing on every scene's line and the JSON too.
TEST(Check, AStartersScenesFailWithTheMissingTermsSaid) {
    const test::ProcessResult r =
        runPhonglab({"check", "specular", "--vertex", (kData / "phong.vert").string(), "--fragment",
                     (test::kExerciseStarters / "specular.frag").string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.out.find("  pass "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(the diffuse and specular terms missing)"), std::string::npos) << r.out;
    const nlohmann::json j =
        check("specular", kData / "phong.vert", test::kExerciseStarters / "specular.frag", 1);
    for (const nlohmann::json& scene : j["scenes"]) {
        EXPECT_FALSE(scene["passed"].get<bool>());
        EXPECT_TRUE(scene["within_thresholds"].get<bool>());
        EXPECT_EQ(scene["missing"], "the diffuse and specular terms");
    }
}

// The JSON says what the text says: a slip named in the message is the diagnosis's mistake
// (kind "slip"), the emission exercise's terms have the emission's verdict, the program's
// warnings are a list, and the terms' sentence is whole.
TEST(Check, TheJsonSaysWhatTheTextSays) {
    const nlohmann::json unused =
        check("lighting-maps", test::kMapsVertex, kData / "lighting_maps_no_specular_map.frag", 1);
    EXPECT_EQ(unused["diagnosis"]["mistake"], "specular-map-unused") << unused["diagnosis"].dump(1);
    EXPECT_EQ(unused["diagnosis"]["mistake_kind"], "slip");
    const nlohmann::json emission =
        check("emission", test::kMapsVertex, kData / "emission_not_added.frag", 1);
    EXPECT_EQ(emission["diagnosis"]["mistake"], "emission-not-added");
    EXPECT_EQ(emission["diagnosis"]["terms"]["emission"], "wrong") << emission.dump(1);
    const nlohmann::json reflect = check(
        "specular", kData / "phong.vert",
        mutant("json-reflect", "phong.frag", "reflect(-lightDir, norm)", "reflect(lightDir, norm)"),
        1);
    EXPECT_EQ(reflect["diagnosis"]["mistake"], "reflect-sign");
    EXPECT_EQ(reflect["diagnosis"]["mistake_kind"], "mistake");
    EXPECT_FALSE(reflect["diagnosis"]["terms"].contains("emission"));
    // A misspelled uniform: warned of as it builds, in the JSON's warnings.
    std::string text = exerciseText(kData / "materials.frag");
    ASSERT_NE(text.find("material.shininess"), std::string::npos);
    text.replace(text.find("material.shininess"), 18, "material.shinyness");
    const std::size_t member = text.find("float shininess;");
    ASSERT_NE(member, std::string::npos);
    text.replace(member, 16, "float shinyness;");
    const fs::path dir = test::freshTestFolder("check-json-warnings");
    std::ofstream(dir / "shinyness.frag") << text;
    const nlohmann::json warned =
        check("materials", kData / "phong.vert", dir / "shinyness.frag", 1);
    ASSERT_FALSE(warned["warnings"].empty()) << warned.dump(1);
    EXPECT_NE(warned["warnings"][0].get<std::string>().find("material.shinyness"),
              std::string::npos)
        << warned["warnings"];
    EXPECT_TRUE(
        check("specular", kData / "phong.vert", kData / "phong.frag", 0)["warnings"].empty());
    // The terms' sentence, whole.
    const test::ProcessResult r =
        runPhonglab({"check", "diffuse", "--vertex", (kData / "phong.vert").string(), "--fragment",
                     mutant("json-sentence", "diffuse.frag", "max(dot(norm, lightDir), 0.0)",
                            "max(dot(norm, lightDir), 0.0) * 0.3 + 0.4")
                         .string()});
    if (r.out.find(" do not") != std::string::npos) {
        EXPECT_NE(r.out.find(" do not match: largest difference"), std::string::npos) << r.out;
    }
}

// With --json every answer is one JSON object on stdout, an error too: {"error": {"kind",
// "message", "exit"}} for a usage error (an unknown exercise, a missing flag, a shader that does
// not compile), the exit status the same as without it.
TEST(Check, ErrorsAreJsonWithJson) {
    struct Case {
        std::vector<std::string> args;
        const char* has;
    };
    const fs::path broken = mutant("json-broken", "phong.frag", "float ambientStrength = 0.1;",
                                   "float ambientStrength = 0.1");
    for (const Case& c :
         {Case{{"check", "no-such-exercise", "--vertex", "a.vert", "--fragment", "b.frag"},
               "EXERCISE \"no-such-exercise\""},
          Case{{"check", "specular", "--vertex", (kData / "phong.vert").string()}, "--fragment"},
          Case{{"check", "specular", "--vertex", (kData / "phong.vert").string(), "--fragment",
                broken.string()},
               ":16:"},
          Case{{"check", "specular", "--no-such-flag"}, "--no-such-flag"},
          // explain --json answers so too.
          Case{{"explain", "--pixel", "9999,1"}, "--pixel"}}) {
        std::vector<std::string> args = c.args;
        args.push_back("--json");
        const test::ProcessResult r = runPhonglab(args);
        EXPECT_EQ(r.exitCode, 2) << r.err;
        nlohmann::json j;
        ASSERT_NO_THROW(j = nlohmann::json::parse(r.out)) << "not JSON: " << r.out << r.err;
        ASSERT_TRUE(j.contains("error")) << j.dump(1);
        EXPECT_EQ(j["error"]["kind"], "usage");
        EXPECT_EQ(j["error"]["exit"], 2);
        EXPECT_NE(j["error"]["message"].get<std::string>().find(c.has), std::string::npos)
            << j.dump(1);
        // The same message on stderr, for a person.
        EXPECT_NE(r.err.find(c.has), std::string::npos) << r.err;
        // Without --json, nothing on stdout.
        const test::ProcessResult plain = runPhonglab(c.args);
        EXPECT_EQ(plain.out, "");
    }
}

// The learner's program draws the objects on either render path; the light cube stays
// phonglab's (the naive path's cube program had been asked for instanced data: no cube).
TEST(Check, YourProgramDrawsTheSameOnBothRenderPaths) {
    const fs::path dir = test::freshTestFolder("check-paths");
    for (const char* path : {"instanced", "naive"}) {
        const test::ProcessResult r = runPhonglab(
            {"render", "--render-path", path, "--size", "320x240", "--vertex",
             (kData / "phong.vert").string(), "--fragment", (kData / "phong.frag").string(), "-o",
             (dir / (std::string(path) + ".png")).string()});
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    const Image a = readPng(dir / "instanced.png"), b = readPng(dir / "naive.png");
    EXPECT_EQ(a, b);
    int white = 0;  // the light cube: white, unlit
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) white += a.at(x, y) == Rgba8{255, 255, 255, 255};
    }
    EXPECT_GT(white, 100);
}

// `phonglab exercise start`: each exercise's starters compile and draw, the check fails them by
// the terms still to write (not "passed" for an image of the ambient term alone), the README
// says how to check and watch them, and a second start into the folder overwrites nothing.
TEST(Check, EachExercisesStarterFilesBuildAndFailTheCheckOnTheMissingTerms) {
    for (const std::string exercise :
         {"diffuse", "specular", "blinn", "view-space", "gouraud", "materials"}) {
        const fs::path dir = test::freshTestFolder("exercise-start") / exercise;
        const test::ProcessResult r = runPhonglab({"exercise", "start", exercise, dir.string()});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const fs::path vert = dir / (exercise + ".vert"), frag = dir / (exercise + ".frag");
        const std::string readme = exerciseText(dir / "README.md");
        EXPECT_NE(readme.find("phonglab check " + exercise + " --vertex " + exercise +
                              ".vert --fragment " + exercise + ".frag"),
                  std::string::npos)
            << readme;
        EXPECT_NE(readme.find("--exercise " + exercise), std::string::npos) << readme;
        EXPECT_TRUE(exerciseText(vert).find("TODO") != std::string::npos ||
                    exerciseText(frag).find("TODO") != std::string::npos)
            << exercise << ": no TODO in the starters";
        const nlohmann::json j = check(exercise, vert, frag, 1);
        ASSERT_TRUE(j.is_object()) << exercise;
        EXPECT_FALSE(j["passed"].get<bool>()) << exercise;
        EXPECT_EQ(j["diagnosis"]["terms"]["diffuse"], "wrong") << exercise << j.dump(1);
        EXPECT_NE(j["diagnosis"]["message"].get<std::string>().find("no diffuse"),
                  std::string::npos)
            << exercise << j["diagnosis"].dump(1);

        // Again into the same folder, after the learner has written in it: nothing changes.
        std::ofstream(frag) << "// my work\n";
        const test::ProcessResult again =
            runPhonglab({"exercise", "start", exercise, dir.string()});
        EXPECT_EQ(again.exitCode, 2);
        EXPECT_NE(again.err.find("already has"), std::string::npos) << again.err;
        EXPECT_EQ(exerciseText(frag), "// my work\n");
    }
    const test::ProcessResult bad = runPhonglab({"exercise", "start", "phong", "x"});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("EXERCISE \"phong\": expected one of diffuse"), std::string::npos)
        << bad.err;
}

// The Materials chapter's shader reads phonglab's `material` and `light`: the chapter's own
// passes with every uniform found used as set; each of its slips fails and is named, with what
// the images have of the uniforms (the exponent at 1/128 of material.shininess).
TEST(Check, TheMaterialsShaderPassesAndItsSlipsAreNamed) {
    const nlohmann::json ok = check("materials", kData / "phong.vert", kData / "materials.frag", 0);
    ASSERT_TRUE(ok.is_object());
    EXPECT_TRUE(ok["passed"].get<bool>()) << ok.dump(1);
    EXPECT_GE(ok["scenes"].size(), 12u);
    for (const char* k : {"ambient", "diffuse", "specular", "shininess"}) {
        EXPECT_NEAR(ok["found"][k].get<double>(), 1.0, 0.01) << k;
    }
    // The table's materials, each scene its own.
    std::set<std::string> names;
    for (const auto& sc : ok["scenes"]) names.insert(sc["name"].get<std::string>());
    EXPECT_EQ(names.size(), ok["scenes"].size());
    EXPECT_NE(ok["scenes"][0]["name"].get<std::string>().find("emerald"), std::string::npos);

    struct Slip {
        const char* file;
        const char* named;
        int line;  // the first wrong line: the slip's
    };
    for (const Slip& slip : {Slip{"materials_swapped.frag", "material-terms-swapped", 30},
                             Slip{"materials_light_swapped.frag", "light-terms-swapped", 30},
                             Slip{"materials_shininess.frag", "shininess-not-times-128", 42}}) {
        const nlohmann::json j = check("materials", kData / "phong.vert", kData / slip.file, 1);
        ASSERT_TRUE(j.is_object()) << slip.file;
        EXPECT_FALSE(j["passed"].get<bool>()) << slip.file;
        const std::string message = j["diagnosis"]["message"].get<std::string>();
        EXPECT_NE(message.find(slip.named), std::string::npos) << slip.file << ": " << message;
        ASSERT_TRUE(j["diagnosis"]["line"].is_object()) << slip.file;
        EXPECT_EQ(j["diagnosis"]["line"]["line"], slip.line) << j["diagnosis"]["line"].dump(1);
    }
    const nlohmann::json flat =
        check("materials", kData / "phong.vert", kData / "materials_shininess.frag", 1);
    EXPECT_NEAR(flat["found"]["shininess"].get<double>(), 1.0 / 128.0, 1e-4);

    // The Basic Lighting chapter's shader reads none of it: not the materials exercise.
    const nlohmann::json basic = check("materials", kData / "phong.vert", kData / "phong.frag", 1);
    EXPECT_FALSE(basic["passed"].get<bool>());

    const test::ProcessResult r = runPhonglab(
        {"check", "materials", "--vertex", (kData / "phong.vert").string(), "--fragment",
         (kData / "materials.frag").string(), "--strengths", "0.1,1,0.5,32"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--strengths \"0.1,1,0.5,32\": expected no constants for the materials"),
              std::string::npos)
        << r.err;
}

// The Lighting maps chapter's shaders: the maps at the units phonglab binds by the chapter's
// names, every scene the reference's; each plumbing slip named; the starters' TODOs found. One
// case a grading run, so that they run side by side (each is about 11 s under the sanitizers).
const fs::path kMapsVert = fs::path(PHONGLAB_SOURCE_DIR) / "exercises/maps.vert";
const fs::path kStarters = fs::path(PHONGLAB_SOURCE_DIR) / "exercises";

class CheckMapsSolution : public testing::TestWithParam<const char*> {};

TEST_P(CheckMapsSolution, PassesWithEveryUniformAsSet) {
    const std::string e = GetParam();
    // Each exercise's solution: its name's file, or the lighting-maps shader (the coloured map
    // is the same code).
    std::string solution = e == "coloured-specular" ? "lighting-maps" : e;
    for (char& c : solution) c = c == '-' ? '_' : c;
    solution += ".frag";
    const nlohmann::json ok = check(e, kMapsVert, kData / solution, 0);
    ASSERT_TRUE(ok.is_object()) << e;
    EXPECT_TRUE(ok["passed"].get<bool>()) << e << ": " << ok.dump(1);
    EXPECT_GE(ok["scenes"].size(), 12u);
    // Within one step of the report's rounding (0.01) of the scale as set: the flashlight's dim
    // highlights fit its specular at 0.99 (0.99 in float is 1e-8 short of it, hence the slack).
    for (const char* k : {"ambient", "diffuse", "specular", "shininess"}) {
        EXPECT_NEAR(ok["found"][k].get<double>(), 1.0, 0.01 + 1e-6) << e << " " << k;
    }
}

INSTANTIATE_TEST_SUITE_P(MapsSolutions, CheckMapsSolution,
                         testing::Values("lighting-maps", "inverted-specular", "coloured-specular",
                                         "emission", "light-casters-directional",
                                         "light-casters-point", "light-casters-spot",
                                         "light-casters-spot-soft", "multiple-lights"),
                         [](const testing::TestParamInfo<const char*>& p) {
                             return caseName(p.param);
                         });

// Each exercise's solution passes with room to spare: its largest difference at most two thirds
// of the threshold (2 of 3 steps) and its mean at most a third of a step (of 0.5), on every
// scene. Multiple lights' six lights sum a map's sharp edge (where the rasterizer's texture
// coordinate and the reference's are a weight step apart) to 3 at a pixel or two: its largest
// difference is held to the threshold only, its mean to the margin.
class CheckSolutions : public testing::TestWithParam<test::ExerciseFiles> {};

TEST_P(CheckSolutions, PassWithRoomToSpare) {
    const test::ExerciseFiles& s = GetParam();
    const nlohmann::json j = check(s.exercise, s.vert, s.frag, 0);
    ASSERT_TRUE(j.is_object()) << s.frag;
    EXPECT_TRUE(j["passed"].get<bool>()) << j.dump(1);
    EXPECT_TRUE(j["diagnosis"].is_null());
    const int most = std::string(s.exercise) == "multiple-lights" ? 3 : 2;
    for (const nlohmann::json& scene : j["scenes"]) {
        EXPECT_LE(scene["max"].get<int>(), most) << scene.dump();
        EXPECT_LE(scene["mean"].get<double>(), 1.0 / 3.0) << scene.dump();
    }
}

INSTANTIATE_TEST_SUITE_P(Solutions, CheckSolutions, testing::ValuesIn(test::exerciseSolutions()),
                         [](const testing::TestParamInfo<test::ExerciseFiles>& p) {
                             return std::string(p.param.name);
                         });

class CheckMapsSlip : public testing::TestWithParam<test::ExerciseFiles> {};

TEST_P(CheckMapsSlip, FailsWithItsSlipNamed) {
    const test::ExerciseFiles& slip = GetParam();
    const nlohmann::json j = check(slip.exercise, slip.vert, slip.frag, 1);
    ASSERT_TRUE(j.is_object()) << slip.frag;
    EXPECT_FALSE(j["passed"].get<bool>()) << slip.frag;
    if (*slip.named == '\0') return;  // failing is all it must do
    const std::string message = j["diagnosis"]["message"].get<std::string>();
    EXPECT_NE(message.find(slip.named), std::string::npos) << slip.frag << ": " << message;
    // The slip's line too, in one of its files.
    const nlohmann::json& line = j["diagnosis"]["line"];
    ASSERT_TRUE(line.is_object()) << j["diagnosis"].dump(1);
    EXPECT_TRUE(line["file"] == slip.frag.string() || line["file"] == slip.vert.string())
        << line.dump(1);
    // A slip's name is the diagnosis's mistake, as the text names it.
    if (std::string(slip.named).find(' ') == std::string::npos) {
        EXPECT_EQ(j["diagnosis"]["mistake"], slip.named) << j["diagnosis"].dump(1);
        EXPECT_EQ(j["diagnosis"]["mistake_kind"], "slip");
    }
}

INSTANTIATE_TEST_SUITE_P(MapsSlips, CheckMapsSlip, testing::ValuesIn(test::exerciseSlips()),
                         [](const testing::TestParamInfo<test::ExerciseFiles>& p) {
                             return std::string(p.param.name);
                         });

// An emission colour where the chapter's exercise has a map (the Materials chapter's habit of
// colours): phonglab sets no vec3 material.emission, so the learner is warned as it builds, and
// the check names the emission missing.
TEST(Check, AVec3EmissionIsWarnedOf) {
    std::string text = exerciseText(kData / "emission.frag");
    for (const auto& [from, to] :
         {std::pair<std::string, std::string>{"sampler2D emission;", "vec3 emission;"},
          {"texture(material.emission, TexCoords).rgb;", "material.emission;"}}) {
        const std::size_t at = text.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        text.replace(at, from.size(), to);
    }
    const fs::path dir = test::freshTestFolder("check-vec3-emission");
    std::ofstream(dir / "emission.frag") << text;
    const test::ProcessResult r =
        runPhonglab({"check", "emission", "--vertex",
                     (fs::path(PHONGLAB_SOURCE_DIR) / "exercises/maps.vert").string(), "--fragment",
                     (dir / "emission.frag").string(), "--json"});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("warning: uniform material.emission is declared vec3 in your shader; "
                         "phonglab sets it as a sampler2D, the emission map"),
              std::string::npos)
        << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_NE(j["diagnosis"]["message"].get<std::string>().find("emission-not-added"),
              std::string::npos)
        << j.dump(1);
    // The solution builds with no warning.
    const test::ProcessResult ok =
        runPhonglab({"check", "emission", "--vertex",
                     (fs::path(PHONGLAB_SOURCE_DIR) / "exercises/maps.vert").string(), "--fragment",
                     (kData / "emission.frag").string(), "--json"});
    EXPECT_EQ(ok.exitCode, 0);
    EXPECT_EQ(ok.err.find("warning"), std::string::npos) << ok.err;
}

TEST(Check, BadUsageIsNamed) {
    const test::ProcessResult r =
        runPhonglab({"check", "phong", "--vertex", "a", "--fragment", "b"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("EXERCISE \"phong\": expected one of diffuse"), std::string::npos)
        << r.err;
    const test::ProcessResult typo =
        runPhonglab({"check", "specullar", "--vertex", "a", "--fragment", "b"});
    EXPECT_EQ(typo.exitCode, 2);
    EXPECT_NE(typo.err.find("(did you mean specular?)"), std::string::npos) << typo.err;
    const test::ProcessResult half =
        runPhonglab({"check", "specular", "--vertex", (kData / "phong.vert").string()});
    EXPECT_EQ(half.exitCode, 2);
    EXPECT_NE(half.err.find("--vertex is given without --fragment"), std::string::npos) << half.err;
}

}  // namespace
}  // namespace phonglab

namespace phonglab {
namespace {

// The first wrong line in the JSON, field by field, and first in the text: reflect-sign and
// view-reversed draw the same images (the catalogue names both), their lines tell them apart.
TEST(CheckLines, TheFirstWrongLineIsInTheJsonAndFirstInTheText) {
    struct Case {
        const char* name;
        const char* from;
        const char* to;
        int line;
        const char* variable;
        const char* relation;
    };
    for (const Case c :
         {Case{"reflect-sign", "reflect(-lightDir, norm)", "reflect(lightDir, norm)", 25,
               "reflectDir", "reflect() wants the vector from the light"},
          Case{"view-reversed", "normalize(viewPos - FragPos)", "normalize(FragPos - viewPos)", 24,
               "viewDir", "the view direction reversed"}}) {
        const fs::path frag = mutant(std::string("line-") + c.name, "phong.frag", c.from, c.to);
        const nlohmann::json j = check("specular", kData / "phong.vert", frag, 1);
        ASSERT_TRUE(j["diagnosis"].is_object()) << j.dump(2);
        const nlohmann::json& line = j["diagnosis"]["line"];
        ASSERT_TRUE(line.is_object()) << j.dump(2);
        EXPECT_EQ(line["file"], frag.string());
        EXPECT_EQ(line["line"], c.line);
        EXPECT_EQ(line["variable"], c.variable);
        EXPECT_NE(line["code"].get<std::string>().find(c.to), std::string::npos) << line;
        EXPECT_NE(line["relation"].get<std::string>().find(c.relation), std::string::npos) << line;
        // yours the negation of the expected: a unit vector reversed.
        ASSERT_EQ(line["yours"].size(), 3u);
        ASSERT_EQ(line["expected"].size(), 3u);
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(line["yours"][k].get<double>(), -line["expected"][k].get<double>(), 1e-3);
        }
        // The catalogue keeps its name.
        EXPECT_EQ(j["diagnosis"]["mistake"], "reflect-sign");
        const test::ProcessResult text =
            runPhonglab({"check", "specular", "--vertex", (kData / "phong.vert").string(),
                         "--fragment", frag.string()});
        const std::size_t at = text.out.find("first wrong line: line " + std::to_string(c.line));
        ASSERT_NE(at, std::string::npos) << text.out;
        EXPECT_LT(at, text.out.find("diagnosis:")) << text.out;
    }
    // A passing program names no line.
    const nlohmann::json ok = check("specular", kData / "phong.vert", kData / "phong.frag", 0);
    EXPECT_TRUE(ok["diagnosis"].is_null());
}

// LearnOpenGL 2.1's vertex shader (Normal = aNormal, before the chapter adds the normal matrix)
// checked as diffuse: its line is named, and no highlight is said to be there.
TEST(CheckLines, TheChaptersFirstVertexShaderHasItsNormalLineNamed) {
    const fs::path vert =
        mutant("line-2-1", "phong.vert", "mat3(transpose(inverse(model))) * ", "");
    const nlohmann::json j = check("diffuse", vert, kData / "diffuse.frag", 1);
    const nlohmann::json& line = j["diagnosis"]["line"];
    ASSERT_TRUE(line.is_object()) << j.dump(2);
    EXPECT_EQ(line["line"], 16);
    EXPECT_EQ(line["code"], "Normal = aNormal;");
    EXPECT_NE(line["relation"].get<std::string>().find("the normal matrix is not applied"),
              std::string::npos);
    EXPECT_EQ(j["diagnosis"]["message"].get<std::string>().find("highlight"), std::string::npos)
        << j["diagnosis"]["message"];
}

}  // namespace
}  // namespace phonglab

namespace phonglab {
namespace {

// The key paths of a JSON answer: "a.b", "a[].c" for a list of objects (a list of values is its
// own path).
void keyPaths(const nlohmann::json& j, const std::string& at, std::set<std::string>& out) {
    if (j.is_object()) {
        for (const auto& [k, v] : j.items()) {
            const std::string path = at.empty() ? k : at + "." + k;
            out.insert(path);
            if (path != "diagnosis.line.parts") keyPaths(v, path, out);
        }
    } else if (j.is_array() && !j.empty() && j[0].is_object()) {
        for (const nlohmann::json& e : j) keyPaths(e, at + "[]", out);
    }
}

// docs/reference/check.md's `check --json` list: path -> whether some answers leave it out.
std::map<std::string, bool> documentedKeys() {
    std::ifstream in(fs::path(PHONGLAB_SOURCE_DIR) / "docs/reference/check.md");
    std::map<std::string, bool> out;
    bool inside = false;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("```json-keys", 0) == 0) {
            inside = true;
        } else if (inside && line.rfind("```", 0) == 0) {
            inside = false;
        } else if (inside && !line.empty() && line[0] != ' ') {
            std::string path = line.substr(0, line.find(' '));
            const bool optional = path.back() == '?';
            if (optional) path.pop_back();
            out[path] = optional;
        }
    }
    return out;
}

// check --json's keys are the documented ones, both ways: every key of a passing answer, a
// failing one with a first wrong line and -o, the emission exercise's and an error's is in the
// list, and every key of the list is in each answer that has its parent (the optional ones in
// one answer at least).
TEST(CheckJson, TheKeysAreTheDocumentedOnes) {
    const std::map<std::string, bool> documented = documentedKeys();
    ASSERT_GT(documented.size(), 30u);
    const fs::path out = test::freshTestFolder("check-json-keys-out");
    std::vector<nlohmann::json> answers = {
        check("specular", kData / "phong.vert", kData / "phong.frag", 0),
        check("specular", kData / "phong.vert",
              mutant("json-keys", "phong.frag", "reflect(-lightDir, norm)",
                     "reflect(lightDir, norm)"),
              1, {"-o", out.string()}),
        check("emission", test::kMapsVertex, kData / "emission_not_added.frag", 1)};
    const test::ProcessResult error =
        runPhonglab({"check", "no-such-exercise", "--vertex", "a", "--fragment", "b", "--json"});
    answers.push_back(nlohmann::json::parse(error.out));
    std::set<std::string> seen;
    for (const nlohmann::json& a : answers) {
        std::set<std::string> paths;
        keyPaths(a, "", paths);
        for (const std::string& p : paths) {
            // A parent is documented by its children's paths.
            bool listed = documented.count(p) > 0;
            for (const auto& [d, optional] : documented) {
                listed = listed || d.rfind(p + ".", 0) == 0 || d.rfind(p + "[].", 0) == 0;
            }
            EXPECT_TRUE(listed) << p << " is not in docs/reference/check.md";
            seen.insert(p);
        }
        for (const auto& [p, optional] : documented) {
            if (optional) continue;
            // Required where its parent is there and not null (a passing answer's diagnosis).
            const std::size_t dot = p.rfind('.');
            const std::string parent = dot == std::string::npos ? "" : p.substr(0, dot);
            const nlohmann::json::json_pointer ptr(
                "/" + std::regex_replace(std::regex_replace(parent, std::regex("\\[\\]"), "/0"),
                                         std::regex("\\."), "/"));
            const bool parentThere = parent.empty() || (a.contains(ptr) && a.at(ptr).is_object());
            if (a.contains("error")) continue;  // an error has its own keys
            if (parentThere) {
                EXPECT_TRUE(paths.count(p)) << p << " is missing from " << a.dump(1);
            }
        }
    }
    for (const auto& [p, optional] : documented) {
        EXPECT_TRUE(seen.count(p)) << p << " is documented but no answer has it";
    }
}

}  // namespace
}  // namespace phonglab
