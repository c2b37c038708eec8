// `phonglab check`: the project's own solutions of the chapter's exercises pass, and mutants of
// them (one change each) fail with the right diagnosis or pass with the constants they changed,
// through the real binary.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/image.h"
#include "image/png_io.h"
#include "support/run_process.h"
#include "support/test_folder.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;
using test::runPhonglab;

const fs::path kData = fs::path(PHONGLAB_SOURCE_DIR) / "tests/data/exercises";

std::string exerciseText(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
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

struct MistakeMutant {
    const char* name;
    const char* file;
    const char* from;
    const char* to;
    const char* mistake;
};
constexpr MistakeMutant kMistakeMutants[] = {
    {"no-normal-matrix", "phong.vert", "mat3(transpose(inverse(model))) * aNormal",
     "mat3(model) * aNormal", "no-normal-matrix"},
    {"reversed-light", "phong.frag", "normalize(lightPos - FragPos)",
     "normalize(FragPos - lightPos)", "reversed-light"},
    {"reflect-sign", "phong.frag", "reflect(-lightDir, norm)", "reflect(lightDir, norm)",
     "reflect-sign"},
    // view-reversed draws the same images as reflect-sign (-R.V either way): named second.
    {"view-reversed", "phong.frag", "normalize(viewPos - FragPos)", "normalize(FragPos - viewPos)",
     "reflect-sign"},
    {"view-pos-origin", "phong.frag", "uniform vec3 viewPos;", "uniform vec3 viewPosition;",
     "view-pos-origin"},
};

TEST(Check, EachClassicMistakeIsNamed) {
    for (const MistakeMutant& m : kMistakeMutants) {
        fs::path vert = kData / "phong.vert", frag = kData / "phong.frag";
        (std::string(m.file) == "phong.vert" ? vert : frag) = mutant(m.name, m.file, m.from, m.to);
        if (std::string(m.name) == "view-pos-origin") {
            std::string text = exerciseText(frag);
            text.replace(text.find("viewPos - FragPos"), 7, "viewPosition");
            std::ofstream(frag) << text;
        }
        const nlohmann::json j = check("specular", vert, frag, 1);
        ASSERT_TRUE(j.is_object()) << m.name;
        EXPECT_FALSE(j["passed"].get<bool>()) << m.name;
        ASSERT_TRUE(j["diagnosis"].is_object()) << m.name;
        EXPECT_EQ(j["diagnosis"]["mistake"], m.mistake) << m.name << ": " << j["diagnosis"].dump(1);
    }
}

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

TEST(Check, BadUsageIsNamed) {
    const test::ProcessResult r =
        runPhonglab({"check", "phong", "--vertex", "a", "--fragment", "b"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("EXERCISE \"phong\": expected one of diffuse"), std::string::npos)
        << r.err;
    const test::ProcessResult half =
        runPhonglab({"check", "specular", "--vertex", (kData / "phong.vert").string()});
    EXPECT_EQ(half.exitCode, 2);
    EXPECT_NE(half.err.find("--vertex is given without --fragment"), std::string::npos) << half.err;
}

}  // namespace
}  // namespace phonglab
