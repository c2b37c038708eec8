// The learner's own program (--vertex, --fragment, a scene file's "program") through every
// command that draws a scene, and the fixes around it (explain beside your code, compare's
// tolerance), through the real binary.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/image.h"
#include "image/image_compare.h"
#include "image/png_io.h"
#include "support/run_process.h"
#include "support/test_folder.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;
using test::runPhonglab;

const fs::path kExerciseFiles = fs::path(PHONGLAB_SOURCE_DIR) / "tests/data/exercises";

std::vector<std::string> solutionProgram() {
    return {"--vertex", (kExerciseFiles / "phong.vert").string(), "--fragment",
            (kExerciseFiles / "phong.frag").string()};
}

std::vector<std::string> withMore(std::vector<std::string> args,
                                  const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

Image renderedPng(const fs::path& png, const std::vector<std::string>& flags) {
    const test::ProcessResult r = runPhonglab(withMore({"render", "-o", png.string()}, flags));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return readPng(png);
}

// A scene file's program is found beside the file, from any working folder, and draws what
// the flags draw; --save-scene writes it relative, and the saved scene draws the same again.
TEST(LearnerProgram, ASceneFilesProgramIsFoundBesideItAndDrawsAsTheFlagsDo) {
    const fs::path dir = test::freshTestFolder("program-scene");
    fs::create_directories(dir / "lesson" / "mine");
    fs::copy_file(kExerciseFiles / "phong.vert", dir / "lesson" / "mine" / "a.vert");
    fs::copy_file(kExerciseFiles / "phong.frag", dir / "lesson" / "mine" / "a.frag");
    std::ofstream(dir / "lesson" / "scene.json")
        << R"({"format": "phonglab-scene", "version": 1, "size": [160, 120],)"
        << R"( "program": {"vertex": "mine/a.vert", "fragment": "mine/a.frag"}})";
    const Image byFlags =
        renderedPng(dir / "flags.png", withMore({"--size", "160x120"}, solutionProgram()));
    // Run from another folder: the relative names are the scene file's, not the cwd's.
    const test::ProcessResult r = test::runProcess(
        "/usr/bin/env",
        {"-C", "/", PHONGLAB_BINARY, "render", "--scene", (dir / "lesson" / "scene.json").string(),
         "-o", (dir / "file.png").string(), "--save-scene", (dir / "saved.json").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readPng(dir / "file.png"), byFlags);
    std::ifstream in(dir / "saved.json");
    std::stringstream saved;
    saved << in.rdbuf();
    EXPECT_NE(saved.str().find(R"("vertex": "lesson/mine/a.vert")"), std::string::npos)
        << saved.str();
    EXPECT_EQ(renderedPng(dir / "again.png", {"--scene", (dir / "saved.json").string()}), byFlags);
    // It is the learner's program that draws: the chapter's ambient 0.1, not phonglab's 0.5.
    EXPECT_NE(byFlags, renderedPng(dir / "phonglab.png", {"--size", "160x120"}));
}

// sweep: the cells are render's images with the program; each cell's command says the files;
// a parameter the program cannot read is said to change nothing; --check is refused with it.
TEST(LearnerProgram, SweepDrawsEachCellWithTheProgramAndSaysWhatItCannotRead) {
    const fs::path dir = test::freshTestFolder("program-sweep");
    const test::ProcessResult r = runPhonglab(
        withMore({"sweep", "--cell", "160x120", "--param", "light-pos=1.2,1,2;-1.2,1,2", "-o",
                  (dir / "sheet.png").string(), "--json", (dir / "sheet.json").string()},
                 solutionProgram()));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err.find("every cell is the same image"), std::string::npos) << r.err;
    std::ifstream in(dir / "sheet.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    const std::string command = j["cells"][1]["command"].get<std::string>();
    EXPECT_NE(command.find("--vertex " + (kExerciseFiles / "phong.vert").string()),
              std::string::npos)
        << command;
    // The second cell is what render draws with the same program and light.
    const Image sheet = readPng(dir / "sheet.png");
    const Image cell =
        renderedPng(dir / "cell.png",
                    withMore({"--size", "160x120", "--light-pos", "-1.2,1,2"}, solutionProgram()));
    Image cut(160, 120);
    const int x0 = j["cells"][1]["x"], y0 = j["cells"][1]["y"];
    for (int y = 0; y < 120; ++y) {
        for (int x = 0; x < 160; ++x) cut.at(x, y) = sheet.at(x0 + x, y0 + y);
    }
    EXPECT_EQ(cut, cell);

    const test::ProcessResult same =
        runPhonglab(withMore({"sweep", "--cell", "160x120", "--param", "shininess=2,256", "-o",
                              (dir / "same.png").string()},
                             solutionProgram()));
    ASSERT_EQ(same.exitCode, 0) << same.err;
    EXPECT_NE(same.err.find("every cell is the same image: your program does not read shininess"),
              std::string::npos)
        << same.err;
    const test::ProcessResult checked = runPhonglab(
        withMore({"sweep", "--check", "--param", "shininess=2,256", "-o", (dir / "c.png").string()},
                 solutionProgram()));
    EXPECT_EQ(checked.exitCode, 2);
    EXPECT_NE(checked.err.find("phonglab check EXERCISE"), std::string::npos) << checked.err;
    EXPECT_FALSE(fs::exists(dir / "c.png"));
}

// animate: the program's frames follow the light on exercise 1's path (lightPos each frame);
// the last is render's at that time.
TEST(LearnerProgram, AnimateDrawsEachFrameWithTheProgramAtItsTime) {
    const fs::path dir = test::freshTestFolder("program-animate");
    const test::ProcessResult r =
        runPhonglab(withMore({"animate", "--size", "160x120", "--time", "0:2", "--frames", "3",
                              "-o", (dir / "f%d.png").string()},
                             solutionProgram()));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(readPng(dir / "f0.png"), readPng(dir / "f2.png"));
    EXPECT_EQ(readPng(dir / "f2.png"),
              renderedPng(dir / "t2.png",
                          withMore({"--size", "160x120", "--time", "2"}, solutionProgram())));
}

TEST(LearnerProgram, CommandsThatDrawOnlyPhonglabsProgramsRefuseASceneWithOne) {
    const fs::path dir = test::freshTestFolder("program-refused");
    fs::copy_file(kExerciseFiles / "phong.vert", dir / "a.vert");
    fs::copy_file(kExerciseFiles / "phong.frag", dir / "a.frag");
    std::ofstream(dir / "scene.json")
        << R"({"format": "phonglab-scene", "version": 1, "size": [64, 48],)"
        << R"( "program": {"vertex": "a.vert", "fragment": "a.frag"}})";
    const test::ProcessResult r =
        runPhonglab({"bench", "--frames", "2", "--scene", (dir / "scene.json").string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("is not drawn by bench"), std::string::npos) << r.err;
}

// --gamma srgb encodes phonglab's shading; a program of yours writes its colour as it is, so the
// two are refused together by name (its objects would stay linear beside an sRGB background),
// from the flags and from a scene file, and no image is written.
TEST(LearnerProgram, SrgbIsRefusedWithYourProgramByName) {
    const fs::path dir = test::freshTestFolder("program-srgb");
    const fs::path png = dir / "out.png";
    const test::ProcessResult r =
        runPhonglab(withMore({"render", "--gamma", "srgb", "-o", png.string()}, solutionProgram()));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--gamma: srgb encodes phonglab's own shading"), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(png));
    fs::copy_file(kExerciseFiles / "phong.vert", dir / "a.vert");
    fs::copy_file(kExerciseFiles / "phong.frag", dir / "a.frag");
    std::ofstream(dir / "scene.json")
        << R"({"format": "phonglab-scene", "version": 1, "shading": {"gamma": "srgb"},)"
        << R"( "program": {"vertex": "a.vert", "fragment": "a.frag"}})";
    const test::ProcessResult f =
        runPhonglab({"render", "--scene", (dir / "scene.json").string(), "-o", png.string()});
    EXPECT_EQ(f.exitCode, 2);
    EXPECT_NE(f.err.find("scene.json: /shading/gamma: srgb encodes"), std::string::npos) << f.err;
    EXPECT_FALSE(fs::exists(png));
    // Linear, the default, draws.
    EXPECT_EQ(renderedPng(png, withMore({"--size", "64x48"}, solutionProgram())).width(), 64);
}

// explain beside your own code: your colour against the chapter's model, marked where they
// differ; the solution at the chapter's constants matches and is not marked.
TEST(LearnerProgram, ExplainSetsYourColourBesideTheModelAndMarksWhereTheyDiffer) {
    const std::vector<std::string> pixel = {"explain", "--pixel", "300,340", "--json"};
    const std::vector<std::string> chapter = {"--ambient",        "0.1", "--specular", "0.5",
                                              "--specular-guard", "off"};
    const test::ProcessResult same =
        runPhonglab(withMore(withMore(pixel, chapter), solutionProgram()));
    ASSERT_EQ(same.exitCode, 0) << same.err;
    const nlohmann::json a = nlohmann::json::parse(same.out);
    EXPECT_EQ(a["cpu_model"], "chapter");
    EXPECT_EQ(a["yours"]["by"], "your program");
    EXPECT_FALSE(a["yours"]["differs"].get<bool>()) << a["yours"].dump();
    EXPECT_EQ(a["yours"]["rgb8"], a["rgb8"]);

    // At phonglab's defaults (ambient 0.5, a guard) the chapter's 0.1 differs, and says so.
    const test::ProcessResult text =
        runPhonglab(withMore({"explain", "--pixel", "300,340"}, solutionProgram()));
    ASSERT_EQ(text.exitCode, 0) << text.err;
    EXPECT_NE(text.out.find("your program"), std::string::npos) << text.out;
    const std::size_t row = text.out.find("your program  ");
    ASSERT_NE(row, std::string::npos) << text.out;
    EXPECT_NE(text.out.substr(row, text.out.find('\n', row) - row).find("<- differs"),
              std::string::npos)
        << text.out;

    // --custom: a customLight that lights everything white differs from the chapter's.
    const fs::path dir = test::freshTestFolder("program-explain");
    std::ofstream(dir / "white.glsl")
        << "vec3 customLight(LightSource light, Material m, vec3 fragPos, vec3 normal,\n"
           "                 vec3 viewPos, ShadingRules rules) {\n    return vec3(1.0);\n}\n";
    const test::ProcessResult custom =
        runPhonglab(withMore(pixel, {"--custom", (dir / "white.glsl").string()}));
    ASSERT_EQ(custom.exitCode, 0) << custom.err;
    const nlohmann::json c = nlohmann::json::parse(custom.out);
    EXPECT_EQ(c["yours"]["by"], "your customLight");
    EXPECT_TRUE(c["yours"]["differs"].get<bool>());
    EXPECT_EQ(c["yours"]["rgb8"], nlohmann::json::array({255, 128, 79}));  // white x the colour
}

// compare's default is the GL tests' tolerance: phonglab's own view-space image against its
// world-space one (a driver's rounding apart) is the same within it; --threshold 0 is exact.
TEST(LearnerProgram, CompareHoldsTwoCorrectImagesSameWithinTheTolerance) {
    const fs::path dir = test::freshTestFolder("program-compare");
    const Image world = renderedPng(dir / "world.png", {"--size", "320x240"});
    const Image view = renderedPng(dir / "view.png", {"--size", "320x240", "--space", "view"});
    const test::ProcessResult r =
        runPhonglab({"compare", (dir / "world.png").string(), (dir / "view.png").string()});
    EXPECT_EQ(r.exitCode, 0) << r.out;
    const ImageDifference d = compareImages(world, view);
    if (d.maxDiff > 0) {
        EXPECT_NE(r.out.find("same within tolerance (max " + std::to_string(d.maxDiff) + "/255"),
                  std::string::npos)
            << r.out;
        const test::ProcessResult exact =
            runPhonglab({"compare", (dir / "world.png").string(), (dir / "view.png").string(),
                         "--threshold", "0"});
        EXPECT_EQ(exact.exitCode, 1) << exact.out;
    } else {
        EXPECT_NE(r.out.find("the same"), std::string::npos) << r.out;
    }
    // A real difference is still one: the chapter's ambient against phonglab's.
    renderedPng(dir / "dim.png", {"--size", "320x240", "--ambient", "0.1"});
    const test::ProcessResult over =
        runPhonglab({"compare", (dir / "world.png").string(), (dir / "dim.png").string()});
    EXPECT_EQ(over.exitCode, 1) << over.out;
    EXPECT_NE(over.out.find("over the tolerance"), std::string::npos) << over.out;
}

}  // namespace
}  // namespace phonglab
