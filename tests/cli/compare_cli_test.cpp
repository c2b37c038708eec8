// `phonglab compare` on crafted images, and `render --compare-mistake`, through the real binary.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/heat_map.h"
#include "image/png_io.h"
#include "support/run_process.h"
#include "support/test_folder.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;
using test::runPhonglab;

fs::path freshCompareDir(const std::string& name) {
    return test::freshTestFolder("cli-" + name);
}

// Two 40x30 images: grey, and the same with a 10x5 block brighter by (9, 3, 0) and one pixel
// at (31, 22) off by 40 in blue.
struct Crafted {
    fs::path a, b;
};
Crafted crafted(const fs::path& dir) {
    Image a(40, 30, {100, 100, 100, 255});
    Image b = a;
    for (int y = 10; y < 15; ++y) {
        for (int x = 5; x < 15; ++x) b.at(x, y) = {109, 103, 100, 255};
    }
    b.at(31, 22) = {100, 100, 140, 255};
    writePng(dir / "a.png", a);
    writePng(dir / "b.png", b);
    return {dir / "a.png", dir / "b.png"};
}

TEST(CompareCli, GivesTheFiguresOfCraftedImagesAndExitsOneWhenOver) {
    const fs::path dir = freshCompareDir("compare-figures");
    const Crafted c = crafted(dir);
    const auto r = runPhonglab({"compare", c.a.string(), c.b.string(), "--json"});
    ASSERT_EQ(r.exitCode, 1) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["size"], nlohmann::json::array({40, 30}));
    EXPECT_EQ(j["max"], nlohmann::json::array({9, 3, 40}));
    // 50 pixels off by 9 in red over 1200: 0.375; 50 by 3 in green: 0.125; one by 40 in blue.
    EXPECT_DOUBLE_EQ(j["mean"][0].get<double>(), 450.0 / 1200.0);
    EXPECT_DOUBLE_EQ(j["mean"][1].get<double>(), 150.0 / 1200.0);
    EXPECT_DOUBLE_EQ(j["mean"][2].get<double>(), 40.0 / 1200.0);
    EXPECT_EQ(j["pixels_over"], 51);
    EXPECT_EQ(j["worst"]["pixel"], nlohmann::json::array({31, 22}));
    EXPECT_EQ(j["worst"]["b"], nlohmann::json::array({100, 100, 140}));
    EXPECT_FALSE(j["within"].get<bool>());
}

// A file name that is not UTF-8 is written into --json with U+FFFD for its stray byte: the
// answer is the comparison's, exit 1 for over the threshold, never a library exception.
TEST(CompareCli, ANameThatIsNotUtf8IsWrittenWithTheReplacementCharacter) {
    const fs::path dir = freshCompareDir("compare-utf8");
    const Crafted c = crafted(dir);
    const fs::path odd = dir / "\xFE.png";
    fs::copy_file(c.b, odd);
    const auto r = runPhonglab({"compare", c.a.string(), odd.string(), "--json"});
    ASSERT_EQ(r.exitCode, 1) << r.err;  // over the threshold, as for b.png
    EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["b"].get<std::string>(), (dir / "\xEF\xBF\xBD.png").string());
    EXPECT_EQ(j["pixels_over"], 51);
}

TEST(CompareCli, TheThresholdDecidesTheExitCode) {
    const fs::path dir = freshCompareDir("compare-threshold");
    const Crafted c = crafted(dir);
    // Over 9 only the blue pixel differs; over 40 nothing does.
    auto over = [&](const std::string& t) {
        const auto r =
            runPhonglab({"compare", c.a.string(), c.b.string(), "--threshold", t, "--json"});
        return std::make_pair(r.exitCode, nlohmann::json::parse(r.out)["pixels_over"].get<int>());
    };
    EXPECT_EQ(over("9"), std::make_pair(1, 1));
    EXPECT_EQ(over("40"), std::make_pair(0, 0));
    const auto same = runPhonglab({"compare", c.a.string(), c.a.string()});
    EXPECT_EQ(same.exitCode, 0) << same.out;
    EXPECT_NE(same.out.find("the images are the same"), std::string::npos) << same.out;
}

TEST(CompareCli, WritesAHeatMapWhereTheImagesDiffer) {
    const fs::path dir = freshCompareDir("compare-heat");
    const Crafted c = crafted(dir);
    const auto r = runPhonglab(
        {"compare", c.a.string(), c.b.string(), "-o", (dir / "d.png").string(), "--amplify", "4"});
    ASSERT_EQ(r.exitCode, 1) << r.err;
    const Image d = readPng(dir / "d.png");
    ASSERT_EQ(d.width(), 40);
    EXPECT_EQ(d.at(0, 0), (Rgba8{0, 0, 0, 255}));  // equal: black
    // 9 * 4 = 36 of 255 is a quarter of the way to blue; 40 * 4 = 160 is between red and yellow.
    EXPECT_EQ(d.at(7, 12),
              heatMap(Image(1, 1, {0, 0, 0, 255}), Image(1, 1, {9, 0, 0, 255}), 4).at(0, 0));
    const Rgba8 hot = d.at(31, 22);
    EXPECT_EQ(hot.r, 255);
    EXPECT_GT(hot.g, 0);
    EXPECT_EQ(hot.b, 0);
}

TEST(CompareCli, BadInputIsExitTwoWithOneLineAndNoDifferenceFile) {
    const fs::path dir = freshCompareDir("compare-bad");
    const Crafted c = crafted(dir);
    writePng(dir / "small.png", Image(20, 30));
    std::ofstream(dir / "text.png") << "not a png";
    {
        // A PNG cut before its IEND chunk: stb gives no reason, and the message had ended in
        // ": " with nothing after it.
        std::ifstream in(c.a, std::ios::binary);
        std::string bytes(std::istreambuf_iterator<char>(in), {});
        bytes.resize(bytes.rfind("IEND") - 4);
        std::ofstream(dir / "no-end.png", std::ios::binary) << bytes;
    }
    const fs::path out = dir / "d.png";
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"compare", c.a.string(), (dir / "missing.png").string(), "-o", out.string()},
         "missing.png"},
        {{"compare", c.a.string(), (dir / "text.png").string(), "-o", out.string()}, "text.png"},
        {{"compare", c.a.string(), (dir / "no-end.png").string(), "-o", out.string()},
         "no-end.png: damaged or cut off before its end)"},
        {{"compare", c.a.string(), (dir / "small.png").string(), "-o", out.string()},
         "40x30 and 20x30"},
        {{"compare", c.a.string(), c.b.string(), "--threshold", "-1"}, "--threshold"},
        // Accepted before, NaN and hexadecimal; and CLI11's own wording for a value out of range.
        {{"compare", c.a.string(), c.b.string(), "-o", out.string(), "--amplify", "nan"},
         "--amplify \"nan\": expected a number in [1, 255]"},
        {{"compare", c.a.string(), c.b.string(), "-o", out.string(), "--amplify", "0x10"},
         "--amplify \"0x10\""},
        {{"compare", c.a.string(), c.b.string(), "-o", out.string(), "--amplify", "-1"},
         "--amplify \"-1\": expected a number in [1, 255]"},
        {{"compare", c.a.string(), c.b.string(), "-o", (dir / "d.jpg").string()}, ".png"},
        {{"compare", c.a.string()}, "B"},
    };
    for (const auto& [args, piece] : cases) {
        const auto r = runPhonglab(args);
        EXPECT_EQ(r.exitCode, 2) << args.back() << ": " << r.err;
        EXPECT_NE(r.err.find(piece), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(fs::exists(out));
    }
}

TEST(RenderCli, CompareMistakeWritesRightMistakeAndDifferenceSideBySide) {
    const fs::path dir = freshCompareDir("compare-mistake");
    const auto both = runPhonglab({"render", "-o", (dir / "row.png").string(), "--size", "80x60",
                                   "--compare-mistake", "reversed-light"});
    ASSERT_EQ(both.exitCode, 0) << both.err;
    const auto right =
        runPhonglab({"render", "-o", (dir / "right.png").string(), "--size", "80x60"});
    const auto wrong = runPhonglab({"render", "-o", (dir / "wrong.png").string(), "--size", "80x60",
                                    "--mistake", "reversed-light"});
    ASSERT_EQ(right.exitCode + wrong.exitCode, 0);
    const Image row = readPng(dir / "row.png");
    const Image a = readPng(dir / "right.png");
    const Image b = readPng(dir / "wrong.png");
    ASSERT_EQ(row.width(), 3 * 80 + 2 * 4);
    ASSERT_EQ(row.height(), 60);
    const Image diff = heatMap(a, b, 2.0);
    int differing = 0;
    for (int y = 0; y < 60; ++y) {
        for (int x = 0; x < 80; ++x) {
            ASSERT_EQ(row.at(x, y), a.at(x, y));
            ASSERT_EQ(row.at(84 + x, y), b.at(x, y));
            ASSERT_EQ(row.at(168 + x, y), diff.at(x, y));
            differing += diff.at(x, y) == Rgba8{0, 0, 0, 255} ? 0 : 1;
        }
    }
    EXPECT_GT(differing, 200);  // the lit faces turn dark
    // It says how many pixels that is (compareImages of the two renders: the same count).
    std::size_t changed = 0;
    for (int y = 0; y < 60; ++y) {
        for (int x = 0; x < 80; ++x) changed += a.at(x, y) == b.at(x, y) ? 0 : 1;
    }
    EXPECT_NE(both.out.find("the mistake reversed-light changes " + std::to_string(changed) +
                            " of 4800 pixels"),
              std::string::npos)
        << both.out;
    // A mistake this view cannot show is said so, with where it does (a black panel had been
    // all there was): the chapter's cube keeps its normals under mat3(model).
    const auto none = runPhonglab({"render", "-o", (dir / "none.png").string(), "--size", "80x60",
                                   "--scale", "2,1,1", "--compare-mistake", "no-normal-matrix"});
    ASSERT_EQ(none.exitCode, 0) << none.err;
    EXPECT_NE(none.out.find("changes no pixel of this view"), std::string::npos) << none.out;
    EXPECT_NE(none.out.find("--scene demo:normal-matrix"), std::string::npos) << none.out;
    // And the demo it names does show it.
    const auto demo =
        runPhonglab({"render", "-o", (dir / "demo.png").string(), "--size", "80x60", "--scene",
                     "demo:normal-matrix", "--compare-mistake", "no-normal-matrix"});
    ASSERT_EQ(demo.exitCode, 0) << demo.err;
    EXPECT_NE(demo.out.find("the mistake no-normal-matrix changes "), std::string::npos)
        << demo.out;
    EXPECT_EQ(demo.out.find("changes no pixel"), std::string::npos) << demo.out;
    const auto typo =
        runPhonglab({"render", "-o", (dir / "x.png").string(), "--compare-mistake", "no-clmp"});
    EXPECT_EQ(typo.exitCode, 2);
    EXPECT_NE(typo.err.find("(did you mean no-clamp?)"), std::string::npos) << typo.err;
    const auto bad =
        runPhonglab({"render", "-o", (dir / "x.png").string(), "--compare-mistake", "none"});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("reversed-light"), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(dir / "x.png"));
}

}  // namespace
}  // namespace phonglab
