// `phonglab explain` through the real binary: GL and CPU figures agree, add up, and give the
// pixel `render` writes; Gouraud's weights reproduce the GL pixel.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include "lighting/vector_colours.h"

#include "image/png_io.h"
#include "lighting/vector_colours.h"
#include "support/run_process.h"
#include "support/test_folder.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::runPhonglab;

struct ExplainCase {
    std::string name;
    std::vector<std::string> flags;
    int x, y;
};

void PrintTo(const ExplainCase& c, std::ostream* os) {
    *os << c.name;
}

json explain(const ExplainCase& c) {
    std::vector<std::string> args = {"explain", "--json", "--pixel",
                                     std::to_string(c.x) + "," + std::to_string(c.y)};
    args.insert(args.end(), c.flags.begin(), c.flags.end());
    const auto r = runPhonglab(args);
    if (r.exitCode != 0) throw std::runtime_error("explain failed: " + r.err);
    return json::parse(r.out);
}

glm::vec3 v3(const json& j) {
    return {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()};
}

class Explain : public ::testing::TestWithParam<ExplainCase> {};

TEST_P(Explain, GlAndCpuAgreeAddUpAndGiveThePixelRenderWrites) {
    const ExplainCase& c = GetParam();
    const json j = explain(c);
    ASSERT_EQ(j["hit"], "object") << j.dump();
    // GL against the CPU reference, every figure.
    EXPECT_LE(j["max_difference"].get<double>(), 1e-4);
    for (const json* side : {&j, &j["gpu"]}) {
        const json& s = *side;
        // The contributions, already times the light's and the material's colour, add up to
        // the per-fragment colour.
        glm::vec3 sum(0.0f);
        for (const json& l : s["lights"]) {
            sum += v3(l["ambient"]) + v3(l["diffuse"]) + v3(l["specular"]);
            EXPECT_NEAR(glm::length(v3(l["to_light"])), 1.0f, 1e-5f);
        }
        const glm::vec3 fragment = s.contains("fragment_color_unclamped")
                                       ? v3(s["fragment_color_unclamped"])
                                       : v3(s["color_unclamped"]);
        EXPECT_LE(glm::length(sum - fragment), 1e-5f) << c.name;
    }
    // The 8-bit value is the pixel `render` writes with the same flags.
    const fs::path dir = fs::path(PHONGLAB_TEST_TMP) / ("cli-explain-" + c.name);
    fs::create_directories(dir);
    std::vector<std::string> args = {"render", "-o", (dir / "r.png").string()};
    args.insert(args.end(), c.flags.begin(), c.flags.end());
    ASSERT_EQ(runPhonglab(args).exitCode, 0);
    const Rgba8 p = readPng(dir / "r.png").at(c.x, c.y);
    EXPECT_EQ(j["gpu"]["rgb8"], json::array({p.r, p.g, p.b}));
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(j["rgb8"][k].get<int>(), j["gpu"]["rgb8"][k].get<int>(), 1) << k;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, Explain,
    ::testing::Values(
        ExplainCase{"phong_front_face", {"--size", "400x300"}, 115, 210},
        ExplainCase{"blinn_view_space",
                    {"--size", "400x300", "--shading", "blinn", "--space", "view"},
                    115,
                    210},
        ExplainCase{"flat_sphere",
                    {"--size", "400x300", "--shading", "flat", "--mesh", "sphere", "--camera",
                     "0.8,0.6,1.8", "--target", "0,0,0"},
                    200,
                    150},
        ExplainCase{"three_lights",
                    {"--size", "400x300", "--light", "point:attenuation=1,0.09,0.032", "--light",
                     "directional:color=0.3,0.3,0.4", "--light",
                     "spot:position=0,0,3:direction=0,0,-1:cutoff=8,30"},
                    115,
                    210},
        ExplainCase{
            "reversed_light", {"--size", "400x300", "--mistake", "reversed-light"}, 115, 210},
        ExplainCase{"gouraud", {"--size", "400x300", "--shading", "gouraud"}, 115, 210},
        // sRGB: the CPU side's 8-bit value is its colour through the curve, as the pixel is.
        ExplainCase{"srgb", {"--size", "400x300", "--gamma", "srgb"}, 115, 210},
        ExplainCase{
            "srgb_gouraud_view",
            {"--size", "400x300", "--gamma", "srgb", "--shading", "gouraud", "--space", "view"},
            115,
            210}),
    [](const auto& p) { return p.param.name; });

// With lighting maps: both sides sample at the same uv, the texels agree within the GL tests'
// 3/255 (GL filters in 8-bit steps), the contributions with the emission add up to the colour,
// and the 8-bit value is render's pixel.
TEST(ExplainMaps, TheTexelsAndTheUvAreTheReferencesAndAddUpToThePixel) {
    const std::vector<std::string> flags = {"--scene",        "demo:lighting-maps",
                                            "--size",         "400x300",
                                            "--emission-map", "builtin:crate-emission"};
    const fs::path dir = fs::path(PHONGLAB_TEST_TMP) / "cli-explain-maps";
    fs::create_directories(dir);
    std::vector<std::string> args = {"render", "-o", (dir / "r.png").string()};
    args.insert(args.end(), flags.begin(), flags.end());
    ASSERT_EQ(runPhonglab(args).exitCode, 0);
    const Image rendered = readPng(dir / "r.png");
    // On the wood, the steel and an emission line.
    for (const auto& [x, y] : {std::pair(190, 130), std::pair(160, 110), std::pair(205, 170)}) {
        const json j = explain({"maps", flags, x, y});
        ASSERT_TRUE(j.contains("maps") && j["gpu"].contains("maps")) << j.dump();
        const json& cpu = j["maps"];
        const json& gpu = j["gpu"]["maps"];
        for (int k = 0; k < 2; ++k) {
            EXPECT_NEAR(cpu["uv"][k].get<double>(), gpu["uv"][k].get<double>(), 1e-5) << x;
        }
        for (const char* t : {"diffuse_texel", "specular_texel", "emission_texel"}) {
            EXPECT_LE(glm::length(v3(cpu[t]) - v3(gpu[t])), 3.0f / 255.0f * 1.8f) << t << " " << x;
        }
        EXPECT_GT(glm::length(v3(cpu["diffuse_texel"])), 0.1f) << "no diffuse texel at " << x;
        for (const json* side : {&j, &j["gpu"]}) {
            const json& s = *side;
            glm::vec3 sum = v3(s["maps"]["emission_texel"]);
            for (const json& l : s["lights"]) {
                sum += v3(l["ambient"]) + v3(l["diffuse"]) + v3(l["specular"]);
            }
            EXPECT_LE(glm::length(sum - v3(s["color_unclamped"])), 1e-5f) << x;
        }
        const Rgba8 p = rendered.at(x, y);
        EXPECT_EQ(j["gpu"]["rgb8"], json::array({p.r, p.g, p.b})) << x;
    }
}

TEST(ExplainGouraud, WeightsSumToOneAndTheirColourIsTheGlPixel) {
    const json j = explain({"gouraud", {"--size", "400x300", "--shading", "gouraud"}, 120, 200});
    ASSERT_TRUE(j.contains("vertices")) << j.dump();
    const glm::vec3 w = v3(j["barycentric"]);
    EXPECT_NEAR(w.x + w.y + w.z, 1.0f, 1e-6f);
    glm::vec3 weighted(0.0f);
    for (int k = 0; k < 3; ++k) weighted += w[k] * v3(j["vertices"][k]["color"]);
    const glm::vec3 gl = v3(j["gpu"]["color_unclamped"]);
    EXPECT_LE(glm::length(weighted - gl) / glm::length(gl), 1e-4f);
    // And Gouraud is wrong here, in numbers: per-fragment lighting gives another colour.
    EXPECT_GT(glm::length(v3(j["gouraud_error"])), 0.01f);
}

TEST(ExplainCli, NamesWhatThePixelShowsWhenItIsNoObject) {
    const json bg = explain({"bg", {"--size", "400x300"}, 2, 2});
    EXPECT_EQ(bg["hit"], "background");
    EXPECT_EQ(bg["rgb8"], json::array({26, 26, 26}));
    // The light cube of the default view, near the top right.
    const json light = explain({"light", {"--size", "400x300"}, 345, 50});
    EXPECT_EQ(light["hit"], "light") << light.dump();
    EXPECT_EQ(light["light"], 0);
    EXPECT_EQ(light["rgb8"], json::array({255, 255, 255}));
}

TEST(ExplainCli, WritesTheLobePlotAndRefusesOneWhereThereIsNoObject) {
    const fs::path dir = test::freshTestFolder("cli-explain-lobe");
    const auto r = runPhonglab({"explain", "--json", "--size", "400x300", "--pixel", "115,210",
                                "--shininess", "8", "--lobe", (dir / "lobe.png").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json j = json::parse(r.out);
    // The plot's V dot is at the specular power the ledger's R.V gives.
    EXPECT_NEAR(j["lobe"]["specular_at_view"].get<double>(),
                std::pow(std::max(0.0, j["lights"][0]["r_dot_v"].get<double>()), 8.0), 1e-5);
    const Image plot = readPng(dir / "lobe.png");
    // The colours of lighting/vector_colours.h, as the arrows have them.
    auto rgb8 = [](const glm::vec3& c) {
        return Rgba8{static_cast<std::uint8_t>(std::lround(c.x * 255.0f)),
                     static_cast<std::uint8_t>(std::lround(c.y * 255.0f)),
                     static_cast<std::uint8_t>(std::lround(c.z * 255.0f)), 255};
    };
    int lobe = 0, view = 0, light = 0;
    for (int y = 0; y < plot.height(); ++y) {
        for (int x = 0; x < plot.width(); ++x) {
            const Rgba8 p = plot.at(x, y);
            lobe += p == rgb8(kSpecularLobeColour);
            view += p == rgb8(vectorColour(ModelVector::V));
            light += p == rgb8(vectorColour(ModelVector::L));
        }
    }
    EXPECT_GT(lobe, 100);  // the specular curve
    EXPECT_GT(view, 20);   // V's dot
    EXPECT_GT(light, 50);  // L
    const auto bg = runPhonglab(
        {"explain", "--size", "400x300", "--pixel", "2,2", "--lobe", (dir / "none.png").string()});
    EXPECT_EQ(bg.exitCode, 2);
    EXPECT_NE(bg.err.find("no object"), std::string::npos) << bg.err;
    EXPECT_FALSE(fs::exists(dir / "none.png"));
}

TEST(ExplainCli, APixelOutsideTheImageIsExitTwo) {
    for (const char* pixel : {"400,10", "10,300", "-1,0", "1.5,2", "x", "1,2,3"}) {
        const auto r = runPhonglab({"explain", "--size", "400x300", "--pixel", pixel});
        EXPECT_EQ(r.exitCode, 2) << pixel;
        EXPECT_NE(r.err.find("--pixel"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("0..399"), std::string::npos) << r.err;
    }
}

}  // namespace
}  // namespace phonglab

namespace phonglab {
namespace {

// explain with the learner's program: every variable at the pixel, its value, the quantity it
// stands for and whether it is; the first wrong line marked and the lines that follow from it.
TEST(ExplainLines, EveryVariableOfYourProgramAtThePixel) {
    const fs::path data = fs::path(PHONGLAB_SOURCE_DIR) / "tests/data/exercises";
    const fs::path dir = fs::path(PHONGLAB_TEST_TMP) / "cli-explain-lines";
    fs::create_directories(dir);
    std::string text = test::fileText(data / "phong.frag");
    text.replace(text.find("normalize(lightPos - FragPos)"), 29, "normalize(FragPos - lightPos)");
    { std::ofstream(dir / "reversed.frag") << text; }
    for (const bool wrong : {false, true}) {
        const auto r = runPhonglab(
            {"explain", "--json", "--pixel", "250,400", "--vertex", (data / "phong.vert").string(),
             "--fragment", (wrong ? dir / "reversed.frag" : data / "phong.frag").string()});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const nlohmann::json j = nlohmann::json::parse(r.out);
        const nlohmann::json& vars = j["variables"];
        ASSERT_GE(vars.size(), 15u) << j.dump(2);
        std::map<std::string, nlohmann::json> byName;
        for (const auto& v : vars)
            byName[v["stage"].get<std::string>() + " " + v["variable"].get<std::string>()] = v;
        const nlohmann::json& lightDir = byName.at("fragment lightDir");
        EXPECT_EQ(lightDir["line"], 19);
        EXPECT_EQ(lightDir["quantity"], "L");
        EXPECT_EQ(lightDir["status"], wrong ? "wrong" : "right");
        EXPECT_EQ(lightDir["first_wrong"], wrong);
        EXPECT_EQ(byName.at("vertex Normal")["status"], "right");
        EXPECT_EQ(byName.at("fragment norm")["quantity"], "N");
        // The vertex stage at the triangle's three corners, each a value and what it should be.
        const nlohmann::json& corners = byName.at("vertex FragPos")["corners"];
        ASSERT_EQ(corners.size(), 3u) << j.dump(2);
        EXPECT_NE(corners[0]["yours"], corners[1]["yours"]);
        EXPECT_EQ(corners[2]["expected"].size(), 3u);
        EXPECT_TRUE(lightDir["corners"].empty());
        EXPECT_FALSE(j.contains("corners_missing")) << j["corners_missing"];
        if (wrong) {
            EXPECT_EQ(j["first_wrong_line"]["line"], 19);
            EXPECT_EQ(byName.at("fragment diff")["follows_from"], 19);
        } else {
            EXPECT_TRUE(j["first_wrong_line"].is_null()) << j["first_wrong_line"];
            for (const auto& v : vars)
                EXPECT_TRUE(v["status"] == "right" || v["status"] == "constant") << v;
        }
    }
}

}  // namespace
}  // namespace phonglab

namespace phonglab {
namespace {

// explain with the learner's program: the model's column at the program's own constants
// (--exercise: found as check finds them; --strengths: given), so that the chapter's correct
// program is not marked "differs" for the scene's ambient 0.5 where it has 0.1; the row that
// gives its colour says which value is whose.
TEST(ExplainProgram, TheModelIsAtTheProgramsConstants) {
    const std::string data = std::string(PHONGLAB_SOURCE_DIR) + "/tests/data/exercises/";
    const std::vector<std::string> base = {"explain",          "--pixel",           "250,330",
                                           "--vertex",         data + "phong.vert", "--fragment",
                                           data + "phong.frag"};
    auto run = [&](std::vector<std::string> extra) {
        std::vector<std::string> args = base;
        args.insert(args.end(), extra.begin(), extra.end());
        return runPhonglab(args);
    };
    auto figures = [&](std::vector<std::string> extra) {
        extra.push_back("--json");
        const auto r = run(extra);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return nlohmann::json::parse(r.out);
    };
    // The scene's values (ambient 0.5): the chapter's program differs.
    EXPECT_TRUE(figures({})["yours"]["differs"].get<bool>());
    for (const std::vector<std::string>& how :
         {std::vector<std::string>{"--exercise", "specular"},
          std::vector<std::string>{"--strengths", "0.1,1,0.5,32"}}) {
        const nlohmann::json j = figures(how);
        EXPECT_FALSE(j["yours"]["differs"].get<bool>()) << how[0] << j["yours"].dump();
        EXPECT_EQ(j["yours"]["rgb8"], j["rgb8"]) << how[0];
        EXPECT_NE(j["constants"].get<std::string>().find("ambient 0.1, diffuse 1, specular 0.5, "
                                                         "shininess 32"),
                  std::string::npos)
            << j["constants"];
    }
    // The text: the table's header first, then the labelled row.
    const auto text = run({"--exercise", "specular"});
    const std::size_t header = text.out.find("CPU reference");
    const std::size_t yours = text.out.find("your program           rgb8 (");
    ASSERT_NE(yours, std::string::npos) << text.out;
    EXPECT_LT(header, yours);
    EXPECT_NE(text.out.find("the model's (the CPU column's)"), std::string::npos);
    // Without a program, or with both, the flags are refused by name.
    const auto alone = runPhonglab({"explain", "--pixel", "250,330", "--exercise", "specular"});
    EXPECT_EQ(alone.exitCode, 2);
    EXPECT_NE(alone.err.find("--exercise"), std::string::npos) << alone.err;
    const auto both = run({"--exercise", "specular", "--strengths", "0.1,1,0.5,32"});
    EXPECT_EQ(both.exitCode, 2);
    const auto typo = run({"--exercise", "specullar"});
    EXPECT_EQ(typo.exitCode, 2);
    EXPECT_NE(typo.err.find("did you mean specular"), std::string::npos) << typo.err;
}

}  // namespace
}  // namespace phonglab
