// `render --mesh`: OBJ files and shapes through the real binary, bad files refused before any
// output, warnings on stderr, scene files that find their meshes beside them.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/png_io.h"
#include "support/run_process.h"
#include "support/test_folder.h"
#include "util/sanitizers.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;
using test::filesIn;
using test::runPhonglab;

const std::string kCylinder = std::string(PHONGLAB_SOURCE_DIR) + "/docs/models/cylinder.obj";

// Pixels that are not the background: the object's size in the image.
int objectPixels(const Image& img) {
    int n = 0;
    for (int y = 0; y < img.height(); ++y) {
        for (int x = 0; x < img.width(); ++x) n += img.at(x, y).r != 26;
    }
    return n;
}

TEST(MeshCli, RendersAnObjFileInEachNormalsModeAndTheyDiffer) {
    const fs::path dir = test::freshTestFolder("cli-mesh-modes");
    std::vector<Image> images;
    for (const char* mode : {"file", "flat", "smooth"}) {
        const fs::path out = dir / (std::string(mode) + ".png");
        const auto r = runPhonglab({"render", "-o", out.string(), "--mesh", kCylinder, "--normals",
                                    mode, "--size", "120x120", "--camera", "0.9,1,1.4", "--target",
                                    "0,0,0", "--light-pos", "-1.2,1.2,1.4", "--no-light-cube"});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_TRUE(r.err.empty()) << r.err;
        images.push_back(readPng(out));
        EXPECT_GT(objectPixels(images.back()), 2000) << mode;
    }
    // Flat normals facet the side: not the file's smooth normals.
    EXPECT_FALSE(images[0] == images[1]);
    // Smooth normals with the crease at 60 degrees keep the caps' edge: the side's normals
    // average the same faces the file's do, so the two are close.
    int far = 0;
    for (int y = 0; y < 120; ++y) {
        for (int x = 0; x < 120; ++x)
            far += std::abs(images[0].at(x, y).r - images[2].at(x, y).r) > 8;
    }
    EXPECT_LT(far, 100);
}

TEST(MeshCli, FitScalesTheModelIntoTheUnitCubeAndNoFitKeepsItsSize) {
    const fs::path dir = test::freshTestFolder("cli-mesh-fit");
    {
        std::ofstream f(dir / "big.obj");
        f << "v -40 -40 0\nv 40 -40 0\nv 40 40 0\nv -40 40 0\nf 1 2 3 4\n";
    }
    const std::vector<std::string> common = {
        "--mesh", (dir / "big.obj").string(), "--size", "64x64", "--camera", "0,0,3", "--target",
        "0,0,0",  "--no-light-cube"};
    auto render = [&](const std::string& name, std::vector<std::string> extra) {
        std::vector<std::string> args = {"render", "-o", (dir / name).string()};
        args.insert(args.end(), common.begin(), common.end());
        args.insert(args.end(), extra.begin(), extra.end());
        const auto r = runPhonglab(args);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return readPng(dir / name);
    };
    const int fitted = objectPixels(render("fit.png", {}));
    EXPECT_GT(fitted, 200);
    EXPECT_LT(fitted, 64 * 64 / 2);  // a unit square three units away
    EXPECT_EQ(objectPixels(render("nofit.png", {"--no-fit"})), 64 * 64);  // fills the view
    EXPECT_EQ(objectPixels(render("fitoff.png", {"--fit", "off"})), 64 * 64);
}

TEST(MeshCli, ABadObjIsRefusedWithFileAndLineExitTwoAndNothingWritten) {
    const fs::path dir = test::freshTestFolder("cli-mesh-bad");
    {
        std::ofstream f(dir / "bad.obj");
        f << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n";
    }
    const auto r = runPhonglab(
        {"render", "-o", (dir / "out.png").string(), "--mesh", (dir / "bad.obj").string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err, "phonglab render: " + (dir / "bad.obj").string() +
                         ":4: position index 7 in \"7\" is out of range: 3 defined so far\n");
    EXPECT_EQ(filesIn(dir), 1u);  // only bad.obj: no PNG, no temporary
    const auto missing = runPhonglab(
        {"render", "-o", (dir / "out.png").string(), "--mesh", (dir / "none.obj").string()});
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.err.find("none.obj: no such file"), std::string::npos) << missing.err;
    const auto shape =
        runPhonglab({"render", "-o", (dir / "out.png").string(), "--mesh", "torus:2,8"});
    EXPECT_EQ(shape.exitCode, 2);
    EXPECT_NE(shape.err.find("--mesh \"torus:2,8\": expected cube, cube:N"), std::string::npos)
        << shape.err;
    EXPECT_EQ(filesIn(dir), 1u);
}

TEST(MeshCli, AFileTheReaderTakesLibertiesWithRendersWithAWarning) {
    const fs::path dir = test::freshTestFolder("cli-mesh-warn");
    {
        std::ofstream f(dir / "odd.obj");
        f << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2\nf 1 2 3\nf 2 4 3\nf 1 1 2\n";
    }
    const auto r = runPhonglab({"render", "-o", (dir / "out.png").string(), "--mesh",
                                (dir / "odd.obj").string(), "--size", "32x32"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("phonglab: warning: " + (dir / "odd.obj").string() +
                         ": skipped 1 face(s) with fewer than 3 vertices (the first on line 5)"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("skipped 1 degenerate triangle(s)"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(dir / "out.png"));
}

// --normals file on a file without any: rendered smoothed, as auto does, with a warning (it
// had been silent); with auto, nothing to warn about.
TEST(MeshCli, NormalsFileOnAFileWithoutNormalsWarns) {
    const fs::path dir = test::freshTestFolder("cli-mesh-no-normals");
    std::ofstream(dir / "flat.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    const auto file =
        runPhonglab({"render", "-o", (dir / "a.png").string(), "--mesh",
                     (dir / "flat.obj").string(), "--normals", "file", "--size", "32x32"});
    ASSERT_EQ(file.exitCode, 0) << file.err;
    EXPECT_NE(file.err.find("phonglab: warning: " + (dir / "flat.obj").string() +
                            ": normals file, but the file has no normals"),
              std::string::npos)
        << file.err;
    const auto automatic = runPhonglab({"render", "-o", (dir / "b.png").string(), "--mesh",
                                        (dir / "flat.obj").string(), "--size", "32x32"});
    ASSERT_EQ(automatic.exitCode, 0) << automatic.err;
    EXPECT_EQ(automatic.err.find("warning"), std::string::npos) << automatic.err;
}

TEST(MeshCli, SceneFilesFindTheirMeshBesideThemAndSaveItRelative) {
    const fs::path dir = test::freshTestFolder("cli-mesh-scene");
    fs::create_directories(dir / "scenes" / "models");
    fs::copy_file(kCylinder, dir / "scenes" / "models" / "cyl.obj");
    {
        std::ofstream f(dir / "scenes" / "cyl.json");
        f << R"({"format": "phonglab-scene", "version": 1,)"
          << R"( "objects": [{"mesh": "models/cyl.obj", "normals": "flat", "fit": false}]})";
    }
    // Run from elsewhere: the path is the scene file's, not the working folder's.
    const auto r = runPhonglab({"render", "-o", (dir / "a.png").string(), "--scene",
                                (dir / "scenes" / "cyl.json").string(), "--save-scene",
                                (dir / "saved.json").string(), "--size", "32x32"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(dir / "saved.json");
    const nlohmann::json saved = nlohmann::json::parse(in);
    EXPECT_EQ(saved["objects"][0]["mesh"], "scenes/models/cyl.obj");
    EXPECT_EQ(saved["objects"][0]["normals"], "flat");
    EXPECT_EQ(saved["objects"][0]["fit"], false);
    // The saved scene renders the same image from its own folder.
    const auto again = runPhonglab(
        {"render", "-o", (dir / "b.png").string(), "--scene", (dir / "saved.json").string()});
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_TRUE(readPng(dir / "a.png") == readPng(dir / "b.png"));
}

// Under a memory limit, building a huge mesh or framebuffer fails with a message that says so,
// and leaves nothing. (AddressSanitizer reserves terabytes of address space, so ulimit -v
// cannot be used under it.)
TEST(MeshCli, RunningOutOfMemorySaysSoAndLeavesNothing) {
#if defined(PHONGLAB_ASAN)
    GTEST_SKIP() << "ulimit -v and AddressSanitizer do not mix";
#endif
    const fs::path dir = test::freshTestFolder("cli-mesh-oom");
    auto limited = [&](const std::string& limitKb, const std::string& flags) {
        return test::runProcess(
            "/bin/sh", {"-c", "ulimit -v " + limitKb + "; exec '" + std::string(PHONGLAB_BINARY) +
                                  "' render -o '" + (dir / "o.png").string() + "' " + flags});
    };
    const auto mesh = limited("600000", "--mesh sphere:2048 --size 64x64");
    EXPECT_EQ(mesh.exitCode, 1);
    EXPECT_EQ(mesh.err,
              "phonglab render: out of memory while building the mesh sphere:2048 "
              "(4190208 triangles)\n");
    const auto target = limited("1500000", "--size 16384x16384");
    EXPECT_EQ(target.exitCode, 1);
    EXPECT_NE(target.err.find("out of memory while creating the 16384x16384 framebuffer"),
              std::string::npos)
        << target.err;
    EXPECT_TRUE(fs::is_empty(dir));
}

TEST(MeshCli, HelpStatesTheMeshFormsAndTheFileLimit) {
    const auto r = runPhonglab({"render", "--help"});
    EXPECT_NE(r.out.find("torus:M,N"), std::string::npos);
    EXPECT_NE(r.out.find("up to 512 MiB"), std::string::npos);
    EXPECT_NE(r.out.find("--crease"), std::string::npos);
    EXPECT_NE(r.out.find("--no-fit"), std::string::npos);
}

}  // namespace
}  // namespace phonglab
