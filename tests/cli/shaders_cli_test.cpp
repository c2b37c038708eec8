// `phonglab shaders --export` and `--custom FILE.glsl` through the real binary.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "image/image_compare.h"
#include "image/png_io.h"
#include "support/run_process.h"
#include "support/small_disk.h"
#include "support/test_folder.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;
using test::runPhonglab;

std::string readText(const fs::path& p) {
    return test::fileText(p);
}

TEST(ShadersCli, ExportWritesEveryShaderAsInTheSourceTree) {
    const fs::path dir = test::freshTestFolder("shaders-export");
    const auto r = runPhonglab({"shaders", "--export", (dir / "mine").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("--shader-dir"), std::string::npos) << r.out;
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(fs::path(PHONGLAB_SOURCE_DIR) / "shaders")) {
        ++n;
        EXPECT_EQ(readText(dir / "mine" / e.path().filename()), readText(e.path()))
            << e.path().filename();
    }
    EXPECT_EQ(static_cast<std::size_t>(
                  std::distance(fs::directory_iterator(dir / "mine"), fs::directory_iterator())),
              n);
    // And a render from the copy is the built-in render.
    const auto a = runPhonglab({"render", "-o", (dir / "a.png").string(), "--size", "64x48"});
    const auto b = runPhonglab({"render", "-o", (dir / "b.png").string(), "--size", "64x48"},
                               {"PHONGLAB_SHADER_DIR=" + (dir / "mine").string()});
    ASSERT_EQ(a.exitCode, 0) << a.err;
    ASSERT_EQ(b.exitCode, 0) << b.err;
    EXPECT_EQ(readPng(dir / "a.png"), readPng(dir / "b.png"));
}

TEST(ShadersCli, ExportKeepsEditedFilesUnlessForced) {
    const fs::path dir = test::freshTestFolder("shaders-keep");
    std::ofstream(dir / "lighting.glsl") << "my edit\n";
    const auto r = runPhonglab({"shaders", "--export", dir.string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("lighting.glsl"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
    EXPECT_EQ(readText(dir / "lighting.glsl"), "my edit\n");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1)
        << "nothing else written either";
    const auto forced = runPhonglab({"shaders", "--export", dir.string(), "--force"});
    EXPECT_EQ(forced.exitCode, 0) << forced.err;
    EXPECT_NE(readText(dir / "lighting.glsl"), "my edit\n");
}

TEST(ShadersCli, ACustomFunctionIsTheShadingCustomAndErrorsNameItsFile) {
    const fs::path dir = test::freshTestFolder("shaders-custom");
    std::ofstream(dir / "flat_white.glsl")
        << "vec3 customLight(LightSource light, Material m, vec3 fragPos, vec3 normal,\n"
           "                 vec3 viewPos, ShadingRules rules) {\n"
           "    return vec3(1.0);  // every light adds white: the surface's own colour\n"
           "}\n";
    const std::string custom = (dir / "flat_white.glsl").string();
    auto render = [&](const std::string& name, std::vector<std::string> flags) {
        std::vector<std::string> args = {"render", "-o",    (dir / name).string(),
                                         "--size", "80x60", "--no-light-cube"};
        args.insert(args.end(), flags.begin(), flags.end());
        return runPhonglab(args);
    };
    const auto r = render("custom.png", {"--custom", custom});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("custom"), std::string::npos) << r.out;
    // Every pixel of the cube is the material's colour (1, 0.5, 0.31), unlit.
    const Image img = readPng(dir / "custom.png");
    EXPECT_EQ(img.at(25, 42), (Rgba8{255, 128, 79, 255}));
    // --shading gouraud beside --custom had drawn the built-in Gouraud, the file unread: now
    // refused, saying how to run the function per vertex; and that way it is used.
    const auto refused = render("gouraud.png", {"--custom", custom, "--shading", "gouraud"});
    EXPECT_EQ(refused.exitCode, 2) << refused.err;
    EXPECT_NE(refused.err.find("--lighting-model custom"), std::string::npos) << refused.err;
    EXPECT_FALSE(fs::exists(dir / "gouraud.png"));
    ASSERT_EQ(render("own-gouraud.png",
                     {"--custom", custom, "--shading", "gouraud", "--lighting-model", "custom"})
                  .exitCode,
              0);
    EXPECT_EQ(readPng(dir / "own-gouraud.png").at(25, 42), (Rgba8{255, 128, 79, 255}));

    const auto missing = render("m.png", {"--custom", (dir / "none.glsl").string()});
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.err.find("--custom"), std::string::npos) << missing.err;
    std::ofstream(dir / "broken.glsl") << "vec3 customLight() { return nope; }\n";
    const auto broken = render("b.png", {"--custom", (dir / "broken.glsl").string()});
    EXPECT_EQ(broken.exitCode, 1);
    EXPECT_NE(broken.err.find((dir / "broken.glsl").string() + ":1:"), std::string::npos)
        << broken.err;
    EXPECT_NE(broken.err.find("  | vec3 customLight() { return nope; }"), std::string::npos)
        << broken.err;
    EXPECT_FALSE(fs::exists(dir / "m.png") || fs::exists(dir / "b.png"));
    // A shading whose programs do not read the custom function is refused with it, broken or
    // not, before any GL work (the file would silently go unused).
    EXPECT_EQ(render("b2.png", {"--custom", (dir / "broken.glsl").string(), "--shading", "phong"})
                  .exitCode,
              2);

    const auto check = runPhonglab({"sweep", "--param", "shininess=2,4", "--check", "--custom",
                                    custom, "-o", (dir / "s.png").string()});
    EXPECT_EQ(check.exitCode, 2) << check.err;
    EXPECT_NE(check.err.find("reference"), std::string::npos) << check.err;
}

// docs/CUSTOM_LIGHTING.md's examples compile and draw something other than the chapter's model.
TEST(ShadersCli, TheDocumentedCustomFunctionsCompileAndDiffer) {
    const fs::path dir = test::freshTestFolder("shaders-docs");
    const std::vector<std::string> flags = {"--size",   "120x90",    "--mesh",   "sphere:32",
                                            "--camera", "0,0.4,2.6", "--target", "0,0,0"};
    auto render = [&](const std::string& name, std::vector<std::string> extra) {
        std::vector<std::string> args = {"render", "-o", (dir / name).string()};
        args.insert(args.end(), flags.begin(), flags.end());
        args.insert(args.end(), extra.begin(), extra.end());
        const auto r = runPhonglab(args);
        EXPECT_EQ(r.exitCode, 0) << name << ": " << r.err;
        return readPng(dir / name);
    };
    const Image phong = render("phong.png", {});
    for (const std::string example : {"toon.glsl", "oren_nayar.glsl"}) {
        const fs::path file = fs::path(PHONGLAB_SOURCE_DIR) / "docs" / "custom" / example;
        const Image custom = render(example + ".png", {"--custom", file.string()});
        EXPECT_GT(compareImages(phong, custom).maxDiff, 10) << example;
    }
}

// Exported as one set: a full disk (a 12 KiB tmpfs) leaves none of the files and none of the
// folders made (it had left 5 of 13, and a rerun then needed --force); a read-only file system
// is the same usage error as a read-only folder.
TEST(ShadersCli, ExportWritesAllOrNothing) {
    const fs::path dir = test::freshTestFolder("shaders-export-full");
    test::SmallDisk disk(dir, "12k");
    if (!disk.mounted()) GTEST_SKIP() << "cannot mount a small tmpfs: " << disk.why();
    const auto full = runPhonglab({"shaders", "--export", (dir / "new" / "sh").string()});
    EXPECT_EQ(full.exitCode, 1) << full.err;
    EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
    EXPECT_EQ(test::filesIn(dir), 0u);
    ASSERT_TRUE(disk.makeReadOnly());
    const auto readOnly = runPhonglab({"shaders", "--export", (dir / "new").string()});
    EXPECT_EQ(readOnly.exitCode, 2) << readOnly.err;
    EXPECT_NE(readOnly.err.find("--export"), std::string::npos) << readOnly.err;
}

// SIGTERM in the middle of the export (strace injects it at the fifth write): nothing is left,
// not even the folder it made.
TEST(ShadersCli, ASignalDuringExportLeavesNothing) {
    const fs::path dir = test::freshTestFolder("shaders-export-signal");
    const auto r = test::runProcess(
        "/usr/bin/strace",
        {"-qq", "-o", "/dev/null", "-e", "trace=write", "-e", "inject=write:signal=SIGTERM:when=5",
         PHONGLAB_BINARY, "shaders", "--export", (dir / "made" / "sh").string()});
    if (r.exitCode == 127 || r.err.find("ptrace") != std::string::npos) {
        GTEST_SKIP() << "strace cannot run here: " << r.err;
    }
    EXPECT_NE(r.exitCode, 0) << "the export was not interrupted: " << r.err;
    EXPECT_EQ(test::filesIn(dir), 0u);
}

}  // namespace
}  // namespace phonglab
