// `phonglab sweep`: the sheet's grid, its labels, cells equal to `render`, --json and --check.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/png_io.h"
#include "support/run_process.h"
#include "support/test_folder.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;
using test::runPhonglab;

Image crop(const Image& img, int x0, int y0, int w, int h) {
    Image out(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) out.at(x, y) = img.at(x0 + x, y0 + y);
    }
    return out;
}

nlohmann::json readJson(const fs::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
}

// The words of a cell's command after "phonglab render", with the output replaced.
std::vector<std::string> renderArgs(const std::string& command, const fs::path& output) {
    std::istringstream in(command);
    std::vector<std::string> words;
    for (std::string w; in >> w;) words.push_back(w);
    EXPECT_GE(words.size(), 4u);
    std::vector<std::string> args = {"render", "-o", output.string()};
    args.insert(args.end(), words.begin() + 4, words.end());  // past "phonglab render -o cell.png"
    return args;
}

TEST(SweepCli, TwoAxesMakeALabelledGridWhoseCellsAreRenderImages) {
    const fs::path dir = test::freshTestFolder("sweep-grid");
    const auto r = runPhonglab(
        {"sweep", "--param", "shininess=4,64,256", "--param", "specular=0.2,1.0", "--cell", "96x72",
         "-o", (dir / "sheet.png").string(), "--json", (dir / "cells.json").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Image sheet = readPng(dir / "sheet.png");
    const auto j = readJson(dir / "cells.json");
    EXPECT_EQ(j["sheet"]["width"], sheet.width());
    EXPECT_EQ(j["sheet"]["height"], sheet.height());
    EXPECT_EQ(j["columns"]["param"], "shininess");
    EXPECT_EQ(j["rows"]["values"], nlohmann::json({"0.2", "1.0"}));
    ASSERT_EQ(j["cells"].size(), 6u);

    // Columns left to right by the first axis, rows top to bottom by the second, evenly spaced,
    // inside the sheet, with room above for the column labels and left for the row labels.
    const auto& c = j["cells"];
    EXPECT_EQ(c[0]["params"]["shininess"], "4");
    EXPECT_EQ(c[1]["params"]["shininess"], "64");
    EXPECT_EQ(c[3]["params"]["specular"], "1.0");
    const int x0 = c[0]["x"], y0 = c[0]["y"];
    const int dx = static_cast<int>(c[1]["x"]) - x0, dy = static_cast<int>(c[3]["y"]) - y0;
    EXPECT_GE(dx, 96);
    EXPECT_GE(dy, 72);
    EXPECT_GT(x0, 40);  // "specular = 1.0" is wider than that
    EXPECT_GT(y0, 12);  // a line of text
    EXPECT_EQ(c[5]["x"], x0 + 2 * dx);
    EXPECT_EQ(c[5]["y"], y0 + dy);
    EXPECT_LE(x0 + 2 * dx + 96, sheet.width());
    EXPECT_LE(y0 + dy + 72, sheet.height());

    // Labels: dark ink on the white paper above each column and left of each row.
    auto ink = [&](int xa, int ya, int xb, int yb) {
        int n = 0;
        for (int y = ya; y < yb; ++y) {
            for (int x = xa; x < xb; ++x) n += sheet.at(x, y).r < 128 ? 1 : 0;
        }
        return n;
    };
    for (int col = 0; col < 3; ++col) EXPECT_GT(ink(x0 + col * dx, 0, x0 + col * dx + 96, y0), 30);
    for (int row = 0; row < 2; ++row) EXPECT_GT(ink(0, y0 + row * dy, x0, y0 + row * dy + 72), 30);

    // Each cell is exactly what `render` draws from the cell's own command.
    for (int i : {0, 5}) {
        const fs::path cell = dir / ("cell" + std::to_string(i) + ".png");
        const auto rr = runPhonglab(renderArgs(c[static_cast<std::size_t>(i)]["command"], cell));
        ASSERT_EQ(rr.exitCode, 0) << rr.err;
        const Image expected = readPng(cell);
        EXPECT_EQ(crop(sheet, c[static_cast<std::size_t>(i)]["x"],
                       c[static_cast<std::size_t>(i)]["y"], 96, 72),
                  expected)
            << i;
    }
    // And the cells differ: the parameters reached them.
    EXPECT_NE(crop(sheet, x0, y0, 96, 72), crop(sheet, x0 + 2 * dx, y0 + dy, 96, 72));
}

TEST(SweepCli, OneAxisIsOneRowAndSizeSetsTheCell) {
    const fs::path dir = test::freshTestFolder("sweep-row");
    const auto r =
        runPhonglab({"sweep", "--param", "shading=phong,gouraud,blinn,flat", "--size", "64x48",
                     "-o", (dir / "row.png").string(), "--json", (dir / "cells.json").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = readJson(dir / "cells.json");
    EXPECT_TRUE(j["rows"].is_null());
    ASSERT_EQ(j["cells"].size(), 4u);
    EXPECT_EQ(j["cells"][3]["width"], 64);
    EXPECT_EQ(j["cells"][3]["y"], j["cells"][0]["y"]);
    const Image sheet = readPng(dir / "row.png");
    EXPECT_LT(sheet.height(), 48 + 40);
}

TEST(SweepCli, CheckPassesForTheBuiltInShadersAndFailsForAWrongOne) {
    const fs::path dir = test::freshTestFolder("sweep-check");
    const auto ok = runPhonglab({"sweep", "--param", "shininess=8,64", "--cell", "160x120",
                                 "--check", "-o", (dir / "ok.png").string()});
    EXPECT_EQ(ok.exitCode, 0) << ok.out << ok.err;
    EXPECT_NE(ok.out.find("2 of 2 cells within"), std::string::npos) << ok.out;

    // The same sweep with a specular term at half strength: the GL images are no longer the
    // reference's, and --check must say so for every cell (and still write the sheet).
    const fs::path shaders = dir / "shaders";
    fs::create_directories(shaders);
    std::ifstream in(fs::path(PHONGLAB_SOURCE_DIR) / "shaders" / "lighting.glsl");
    std::stringstream text;
    text << in.rdbuf();
    std::string glsl = text.str();
    const std::string line = "t.specular = t.specularFactor * (t.attenuation * light.specular);";
    ASSERT_NE(glsl.find(line), std::string::npos);
    const std::string wrong =
        "t.specular = 0.5 * t.specularFactor * (t.attenuation * light.specular);";
    glsl.replace(glsl.find(line), line.size(), wrong);
    std::string contribution = "return (t.ambientFactor + t.diffuseFactor + t.specularFactor)";
    ASSERT_NE(glsl.find(contribution), std::string::npos);
    glsl.replace(glsl.find(contribution), contribution.size(),
                 "return (t.ambientFactor + t.diffuseFactor + 0.5 * t.specularFactor)");
    std::ofstream(shaders / "lighting.glsl") << glsl;
    const auto bad =
        runPhonglab({"sweep", "--param", "shininess=8,64", "--cell", "160x120", "--check", "-o",
                     (dir / "bad.png").string(), "--json", (dir / "bad.json").string()},
                    {"PHONGLAB_SHADER_DIR=" + shaders.string()});
    EXPECT_EQ(bad.exitCode, 1) << bad.out << bad.err;
    EXPECT_NE(bad.out.find("OVER  shininess = 8"), std::string::npos) << bad.out;
    EXPECT_NE(bad.out.find("0 of 2 cells within"), std::string::npos) << bad.out;
    const auto j = readJson(dir / "bad.json");
    EXPECT_EQ(j["check"]["over"], 2);
    EXPECT_FALSE(j["cells"][0]["check"]["within"]);
    EXPECT_GT(j["cells"][0]["check"]["object"]["max"], 3);
}

TEST(SweepCli, BadParamsAreUsageErrorsAndWriteNothing) {
    const fs::path dir = test::freshTestFolder("sweep-bad");
    const std::string out = (dir / "s.png").string();
    // Each with what its message must name.
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"--param", "glossiness=1,2"}, "--param \"glossiness=1,2\""},
        {{"--param", "shininess=2,-3"}, "--shininess \"-3\""},
        {{"--param", "shininess=1:2:1", "--param", "ambient=1", "--param", "diffuse=1"}, "--param"},
        {{"--param", "shininess=1,2", "--param", "shininess=3"}, "both shininess"},
        {{"--param", "shininess=2", "--cell", "0x10"}, "--cell \"0x10\""},
        {{"--param", "size=64x48,128x96"}, "--cell"},
        {{"--param", "shininess=1:64:1", "--param", "ambient=0:6.3:0.1", "--cell", "4096x4096"},
         "16384"},
    };
    for (const auto& [c, named] : cases) {
        std::vector<std::string> args = {"sweep", "-o", out};
        args.insert(args.end(), c.begin(), c.end());
        const auto r = runPhonglab(args);
        EXPECT_EQ(r.exitCode, 2) << c[1] << ": " << r.err;
        EXPECT_NE(r.err.find("phonglab sweep: "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    }
    // Spaces around values are the user's, not part of them.
    const auto spaced =
        runPhonglab({"sweep", "-o", out, "--cell", "16x12", "--param", "shininess=2, 4"});
    EXPECT_EQ(spaced.exitCode, 0) << spaced.err;
    fs::remove(out);
    EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace phonglab
