// `phonglab tessellation`: the Gouraud curve's figures fall as the density grows, its plot is a
// plot, and bad ranges are refused before anything is written.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "image/png_io.h"
#include "support/run_process.h"
#include "support/test_folder.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;
using test::runPhonglab;

struct Row {
    int density;
    long vertices;
    long pixels;
    double mean;
    int max;
};

std::vector<Row> readCsv(const fs::path& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "density,mesh,vertices,triangles,object_pixels,mean_difference,max_difference");
    std::vector<Row> rows;
    while (std::getline(in, line)) {
        std::stringstream s(line);
        std::string f[7];
        for (auto& x : f) std::getline(s, x, ',');
        rows.push_back(
            {std::stoi(f[0]), std::stol(f[2]), std::stol(f[4]), std::stod(f[5]), std::stoi(f[6])});
    }
    return rows;
}

// Counts pixels near a colour.
int near(const Image& img, Rgba8 c) {
    int n = 0;
    for (int y = 0; y < img.height(); ++y) {
        for (int x = 0; x < img.width(); ++x) {
            const Rgba8 p = img.at(x, y);
            n += std::abs(p.r - c.r) < 20 && std::abs(p.g - c.g) < 20 && std::abs(p.b - c.b) < 20;
        }
    }
    return n;
}

TEST(TessellationCli, TheDifferenceFallsAsTheDensityGrowsAndThePlotShowsIt) {
    const fs::path dir = test::freshTestFolder("cli-tessellation");
    // The guide's figure (docs/learn/06-gouraud.md).
    const auto r = runPhonglab({"tessellation", "--shape", "sphere", "--from", "3", "--to", "128",
                                "-o", (dir / "curve.png").string(), "--csv",
                                (dir / "curve.csv").string(), "--size", "400x300", "--camera",
                                "1.5,0.9,1.6", "--target", "0,0,0", "--light-pos", "0.3,0.7,1.1"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::vector<Row> rows = readCsv(dir / "curve.csv");
    ASSERT_GE(rows.size(), 8u);
    EXPECT_EQ(rows.front().density, 3);
    EXPECT_EQ(rows.back().density, 128);
    for (std::size_t i = 1; i < rows.size(); ++i) {
        EXPECT_GT(rows[i].vertices, rows[i - 1].vertices);
        EXPECT_GT(rows[i].pixels, 1000);
    }
    // Gouraud misses the highlight at 5 vertices and all but matches Phong at thousands: the
    // mean falls by far more than any noise, and the densest is the closest.
    EXPECT_GT(rows.front().mean, 20.0);
    EXPECT_LT(rows.back().mean, 1.0);
    EXPECT_LT(rows.back().mean, rows[rows.size() / 2].mean);
    EXPECT_LT(rows[rows.size() / 2].mean, rows.front().mean);
    EXPECT_LT(rows.back().max, rows.front().max);
    // Nor does the densest have a max of its own: an outline pixel that one program covers and
    // the other does not is no Gouraud error (it was 142/255 at sphere:128, 8,383 vertices).
    EXPECT_LE(rows.back().max, rows[rows.size() / 2].max);

    const Image plot = readPng(dir / "curve.png");
    EXPECT_EQ(plot.width(), 800);
    EXPECT_EQ(plot.height(), 500);
    EXPECT_GT(near(plot, {255, 255, 255, 255}), 800 * 500 / 2);  // a white page
    EXPECT_GT(near(plot, {40, 90, 200, 255}), 200);              // the mean's blue curve
    EXPECT_GT(near(plot, {210, 60, 40, 255}), 200);              // the max's red curve
    EXPECT_GT(near(plot, {30, 30, 30, 255}), 1000);              // axes and labels
    EXPECT_NE(r.out.find("wrote"), std::string::npos);
}

TEST(TessellationCli, EachShapeRuns) {
    const fs::path dir = test::freshTestFolder("cli-tessellation-shapes");
    for (const char* shape : {"cube", "torus", "plane"}) {
        const auto r =
            runPhonglab({"tessellation", "--shape", shape, "--to", "8", "-o",
                         (dir / (std::string(shape) + ".png")).string(), "--csv",
                         (dir / (std::string(shape) + ".csv")).string(), "--size", "80x60"});
        ASSERT_EQ(r.exitCode, 0) << shape << ": " << r.err;
        const std::vector<Row> rows = readCsv(dir / (std::string(shape) + ".csv"));
        EXPECT_GE(rows.size(), 3u) << shape;
    }
}

TEST(TessellationCli, BadRangesAndShapesAreRefusedAndNothingIsWritten) {
    const fs::path dir = test::freshTestFolder("cli-tessellation-bad");
    const std::string out = (dir / "c.png").string();
    struct Bad {
        std::vector<std::string> args;
        std::string message;
    };
    const Bad bad[] = {
        {{"--shape", "cone"}, "--shape \"cone\": expected one of sphere, cube, torus or plane"},
        {{"--shape", "sphere", "--from", "1"}, "--from \"1\": expected a whole number 3..2048"},
        {{"--shape", "cube", "--to", "2000"}, "--to \"2000\": expected a whole number 1..1024"},
        {{"--from", "16", "--to", "8"}, "--to \"8\": expected more than --from (16)"},
        {{"--csv", (dir / "c.txt").string()}, "--csv"},
    };
    for (const Bad& b : bad) {
        std::vector<std::string> args = {"tessellation", "-o", out};
        args.insert(args.end(), b.args.begin(), b.args.end());
        const auto r = runPhonglab(args);
        EXPECT_EQ(r.exitCode, 2) << b.message;
        EXPECT_NE(r.err.find(b.message), std::string::npos) << r.err;
    }
    EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace phonglab
