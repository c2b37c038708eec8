// The real phonglab binary: outputs, exit codes, one-line errors, nothing half-written.
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/png_io.h"
#include "io/scene_file.h"
#include "scene/demo_scene.h"
#include "support/run_process.h"
#include "support/test_folder.h"
#include "util/sanitizers.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;
using test::filesIn;
using test::runPhonglab;

fs::path freshDir(const std::string& name) {
    return test::freshTestFolder("cli-" + name);
}

TEST(RenderCli, WritesTheDefaultSceneAndSaysWhere) {
    const fs::path dir = freshDir("default");
    const auto r = runPhonglab({"render", "-o", (dir / "out.png").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find((dir / "out.png").string()), std::string::npos) << r.out;
    const Image img = readPng(dir / "out.png");
    EXPECT_EQ(img.width(), 800);
    EXPECT_EQ(img.height(), 600);
    // The corner is the background (0.1 -> 26); the middle of the lit cube is orange: red
    // above green above blue, as (1, 0.5, 0.31) times any light is.
    EXPECT_EQ(img.at(0, 0).r, 26);
    const Rgba8 cube = img.at(230, 420);  // the front face, in the default view
    EXPECT_GT(cube.r, cube.g);
    EXPECT_GT(cube.g, cube.b);
    EXPECT_GT(cube.r, 150);
    EXPECT_EQ(filesIn(dir), 1u);
}

TEST(RenderCli, SizeAndFlagsReachTheImage) {
    const fs::path dir = freshDir("flags");
    const auto r = runPhonglab({"render", "-o", (dir / "a.png").string(), "--size", "64x32",
                                "--background", "0,0,1", "--no-light-cube"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Image img = readPng(dir / "a.png");
    EXPECT_EQ(img.width(), 64);
    EXPECT_EQ(img.height(), 32);
    EXPECT_EQ(img.at(0, 0), (Rgba8{0, 0, 255, 255}));
}

struct BadCall {
    std::vector<std::string> args;
    std::string mustMention;
};

void PrintTo(const BadCall& c, std::ostream* os) {
    for (const std::string& a : c.args) *os << a << ' ';
}

class RenderCliRejects : public ::testing::TestWithParam<BadCall> {};

TEST_P(RenderCliRejects, WithExitTwoOneLineAndNoFile) {
    // One folder per case: ctest runs the cases in parallel.
    std::string tag = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(tag.begin(), tag.end(), '/', '-');
    const fs::path dir = freshDir("bad-" + tag);
    std::vector<std::string> args = {"render"};
    for (const std::string& a : GetParam().args) {
        args.push_back(a == "@OUT" ? (dir / "x.png").string() : a);
    }
    const auto r = runPhonglab(args);
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find(GetParam().mustMention), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(filesIn(dir), 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Calls, RenderCliRejects,
    ::testing::Values(BadCall{{"-o", "@OUT", "--ambient", "-1"}, "--ambient \"-1\""},
                      BadCall{{"-o", "@OUT", "--shading", "toon"}, "phong, gouraud, blinn, flat"},
                      BadCall{{"-o", "@OUT", "--size", "0x0"}, "--size"},
                      BadCall{{"-o", "@OUT", "--rotate", "10,0,0,0"}, "non-zero length"},
                      BadCall{{"-o", "@OUT", "--bogus"}, "--bogus"},
                      // CLI11's "1 required F missing" and "At Most 1 required but
                      // received 2", said in phonglab's words.
                      BadCall{{"-o", "@OUT", "--fov"}, "--fov needs its value (F) after it"},
                      BadCall{{"-o", "@OUT", "-o", "@OUT"},
                              "--output is given 2 times; it takes one value, given once"},
                      BadCall{{"--size", "10x10"}, "--output"},
                      BadCall{{"-o", "/nonexistent-folder/x.png"}, "does not exist"},
                      BadCall{{"-o", "@OUT.jpg"}, "ending in .png"}));

// --scene demo:NAME draws the demo's scene (the saved scene is the demo's, every value); a
// typo of a name is refused with the nearest one and leaves no file.
TEST(RenderCli, ADemoSceneIsTheDemosAndATypoGetsItsName) {
    const fs::path dir = freshDir("demo");
    for (const DemoSceneInfo& d : kDemoScenes) {
        const std::string name(d.name);
        const auto r =
            runPhonglab({"render", "-o", (dir / (name + ".png")).string(), "--scene",
                         "demo:" + name, "--save-scene", (dir / (name + ".json")).string()});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_TRUE(fs::exists(dir / (name + ".png")));
        EXPECT_EQ(loadSceneFile(dir / (name + ".json")), demoScene(demoSceneFor(name))) << name;
    }
    const auto typo =
        runPhonglab({"render", "-o", (dir / "x.png").string(), "--scene", "demo:normal-matrx"});
    EXPECT_EQ(typo.exitCode, 2);
    EXPECT_NE(typo.err.find("--scene \"demo:normal-matrx\": expected a scene file or demo:NAME"),
              std::string::npos)
        << typo.err;
    EXPECT_NE(typo.err.find("(did you mean normal-matrix?)"), std::string::npos) << typo.err;
    EXPECT_FALSE(fs::exists(dir / "x.png"));
}

// --time T with no camera flag sees the whole of exercise 1's path: the light cube is in the
// image at every time of a lap (the default camera lost it at t = 2), drawn white where it is;
// a camera given is kept.
TEST(RenderCli, TheLightCubeIsInViewAtEveryTimeOfTheLap) {
    const fs::path dir = freshDir("time");
    for (int k = 0; k <= 12; ++k) {
        const std::string t = std::to_string(k * 0.5 + 0.25);
        const fs::path png = dir / ("t" + std::to_string(k) + ".png");
        const fs::path json = dir / ("t" + std::to_string(k) + ".json");
        const auto r = runPhonglab({"render", "-o", png.string(), "--size", "160x120", "--time", t,
                                    "--save-scene", json.string()});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const Scene s = loadSceneFile(json);
        const glm::vec4 c = projectionMatrix(s.camera, 160.0f / 120.0f) * viewMatrix(s.camera) *
                            glm::vec4(effectiveLightPosition(s, 0), 1.0f);
        const glm::vec2 ndc = glm::vec2(c) / c.w;
        ASSERT_LT(std::abs(ndc.x), 0.9f) << "t = " << t;
        ASSERT_LT(std::abs(ndc.y), 0.9f) << "t = " << t;
        const Image img = readPng(png);
        const int px = static_cast<int>((ndc.x * 0.5f + 0.5f) * 160.0f);
        const int py = static_cast<int>((0.5f - ndc.y * 0.5f) * 120.0f);
        EXPECT_EQ(img.at(px, py), (Rgba8{255, 255, 255, 255}))
            << "t = " << t << " at " << px << "," << py;
    }
    // A camera given is the one used.
    const auto given = runPhonglab({"render", "-o", (dir / "given.png").string(), "--size",
                                    "160x120", "--time", "2", "--camera", "-1.2,-0.8,3.4",
                                    "--save-scene", (dir / "given.json").string()});
    ASSERT_EQ(given.exitCode, 0) << given.err;
    EXPECT_EQ(loadSceneFile(dir / "given.json").camera, Camera{});
}

// --material NAME through the real binary: the saved scene has the table's values (not its
// name), reads back to the same scene, and draws the same image.
TEST(RenderCli, TheTablesValuesReadBackThroughSaveScene) {
    const fs::path dir = freshDir("table");
    const auto r =
        runPhonglab({"render", "-o", (dir / "a.png").string(), "--size", "160x120", "--material",
                     "cyan-plastic", "--save-scene", (dir / "a.json").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Scene s = loadSceneFile(dir / "a.json");
    const MaterialSpec& m = s.materials.at(0);
    EXPECT_EQ(m.ambientColor, glm::vec3(0.0f, 0.1f, 0.06f));
    EXPECT_EQ(m.diffuseColor, glm::vec3(0.0f, 0.50980392f, 0.50980392f));
    EXPECT_EQ(m.specularColor, glm::vec3(0.50196078f));
    EXPECT_EQ(m.shininess, 32.0f);
    std::ifstream in(dir / "a.json");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.find("cyan-plastic"), std::string::npos) << text;
    const auto again = runPhonglab(
        {"render", "-o", (dir / "b.png").string(), "--scene", (dir / "a.json").string()});
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_EQ(readPng(dir / "a.png"), readPng(dir / "b.png"));
}

TEST(RenderCli, AFileWhereAFolderShouldBeIsRefused) {
    const fs::path dir = freshDir("notafolder");
    std::ofstream(dir / "file") << "x";
    const auto r = runPhonglab({"render", "-o", (dir / "file" / "x.png").string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("not a folder"), std::string::npos) << r.err;
}

TEST(RenderCli, AFolderWhereNoFileCanBeMadeIsAUsageErrorBeforeAnyRendering) {
    // procfs takes no new files, even from root (for whom permission bits do not count).
    const auto r = runPhonglab({"render", "-o", "/proc/phonglab-test.png"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("writable folder"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("wrote"), std::string::npos) << "it rendered first: " << r.out;
}

TEST(RenderCli, AShaderErrorExitsOneNamesFileAndLineAndKeepsTheOldImage) {
    const fs::path dir = freshDir("shader");
    const fs::path shaders = dir / "shaders";
    fs::create_directories(shaders);
    std::ofstream(shaders / "object.frag") << "#version 330 core\nvoid main() { oops }\n";
    std::ofstream(dir / "keep.png") << "old";
    const auto r = runPhonglab({"render", "-o", (dir / "keep.png").string()},
                               {"PHONGLAB_SHADER_DIR=" + shaders.string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("object.frag:2:"), std::string::npos) << r.err;
    std::ifstream in(dir / "keep.png");
    std::string content;
    in >> content;
    EXPECT_EQ(content, "old");
    EXPECT_EQ(filesIn(dir), 2u);  // shaders/ and keep.png, no temporary file
}

TEST(RenderCli, NoEglDriverExitsOneWithTheReasonAndNoFile) {
    const fs::path dir = freshDir("noegl");
    // glvnd finds no EGL vendor at all: what a machine without Mesa's EGL looks like.
    const auto r = runPhonglab({"render", "-o", (dir / "x.png").string()},
                               {"__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/none.json"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("no headless OpenGL context"), std::string::npos) << r.err;
    EXPECT_EQ(filesIn(dir), 0u);
}

TEST(RenderCli, ADriverBelowThreeThreeExitsOne) {
    const fs::path dir = freshDir("oldgl");
    const auto normal =
        runPhonglab({"render", "-o", (dir / "probe.png").string(), "--size", "4x4"});
    if (normal.out.find("llvmpipe") == std::string::npos) {
        GTEST_SKIP() << "MESA_GL_VERSION_OVERRIDE is Mesa's; this driver is: " << normal.out;
    }
    fs::remove(dir / "probe.png");
    // Mesa caps its version: a 3.3 core context can no longer be made.
    const auto r =
        runPhonglab({"render", "-o", (dir / "x.png").string()}, {"MESA_GL_VERSION_OVERRIDE=3.0"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("3.3"), std::string::npos) << r.err;
    EXPECT_EQ(filesIn(dir), 0u);
}

// A 4000x4000 render, signalled `delay` into it; its exit status (or the signal that ended it).
int renderSignalledAfter(const fs::path& out, int sig, useconds_t delay,
                         bool ignoreHangUp = false) {
    const pid_t pid = fork();
    if (pid == 0) {
        freopen("/dev/null", "w", stdout);
        freopen("/dev/null", "w", stderr);
        if (ignoreHangUp) signal(SIGHUP, SIG_IGN);  // as `nohup` does
        execl(PHONGLAB_BINARY, PHONGLAB_BINARY, "render", "-o", out.c_str(), "--size", "4000x4000",
              static_cast<char*>(nullptr));
        _exit(127);
    }
    usleep(delay);
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    return status;
}

TEST(RenderCli, AnInterruptedOrKilledRenderLeavesNothingBehind) {
    // The temporary file is made only when the pixels are ready: before that, no signal, crash
    // or SIGKILL can leave one; SIGINT, SIGTERM and SIGHUP after it remove it.
    for (const int sig : {SIGINT, SIGTERM, SIGKILL}) {
        const fs::path dir = freshDir("interrupted-" + std::to_string(sig));
        const int status = renderSignalledAfter(dir / "big.png", sig, 300000);
        if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
            GTEST_SKIP() << "the render finished before it could be interrupted";
        }
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << sig;
        EXPECT_EQ(filesIn(dir), 0u) << "signal " << sig << " left a file behind";
    }
}

TEST(RenderCli, AnIgnoredHangUpStaysIgnored) {
    const fs::path dir = freshDir("nohup");
    const int status = renderSignalledAfter(dir / "big.png", SIGHUP, 100000, true);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "nohup phonglab died of SIGHUP";
    EXPECT_EQ(readPng(dir / "big.png").width(), 4000);
}

// The hidden temporaries in `dir` (".phonglab-XXXXXX"): what a writer that never finished left.
std::vector<std::string> temporariesIn(const fs::path& dir) {
    std::vector<std::string> found;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (name.rfind(".phonglab-", 0) == 0) found.push_back(name);
    }
    return found;
}

// Two outputs at once (the PNG and --save-scene's file), SIGTERM delivered just after the first
// of them is renamed into place (strace injects it at the first rename): the other's temporary
// is removed too. With one slot for the signal handler, the second writer's had displaced the
// first's, which stayed behind.
TEST(RenderCli, ASignalBetweenTwoOutputsLeavesNoTemporary) {
    const fs::path dir = freshDir("two-outputs-signal");
    const auto r = test::runProcess(
        "/usr/bin/strace",
        {"-qq", "-o", "/dev/null", "-e", "trace=rename,renameat,renameat2", "-e",
         "inject=rename,renameat,renameat2:signal=SIGTERM:when=1", PHONGLAB_BINARY, "render", "-o",
         (dir / "a.png").string(), "--size", "64x48", "--save-scene", (dir / "s.json").string()});
    if (r.exitCode == 127 || r.err.find("ptrace") != std::string::npos) {
        GTEST_SKIP() << "strace cannot run here: " << r.err;
    }
    EXPECT_NE(r.exitCode, 0) << "the render was not interrupted: " << r.err;
    EXPECT_EQ(temporariesIn(dir), std::vector<std::string>{});
    // Whatever is there is whole: the file renamed before the signal.
    EXPECT_LE(filesIn(dir), 1u);
}

// Past the file size limit a write fails: the reason and the file named, exit 1, nothing left
// (SIGXFSZ ended the process with no word, exit 153, and a temporary behind).
TEST(RenderCli, AFileSizeLimitIsReportedAndLeavesNothing) {
    const fs::path dir = freshDir("file-size-limit");
    // 8 blocks: a few KB, where the chapter's 800x600 image is tens of KB.
    const auto r = test::runProcess("/bin/sh", {"-c", "ulimit -f 8 && exec \"$0\" render -o \"$1\"",
                                                PHONGLAB_BINARY, (dir / "a.png").string()});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("a.png"), std::string::npos) << r.err;
    EXPECT_EQ(filesIn(dir), 0u);
}

// Mesa's shader compiler crashes when the address space runs out (ulimit -v 600000: 3 of 3
// runs had ended in a bare SIGSEGV, exit 139). phonglab cannot stop the driver crashing, but it
// says so in one line and exits 1, leaving nothing; a machine whose driver copes renders.
TEST(RenderCli, ADriverCrashIsOneLineAndExit1) {
#ifdef PHONGLAB_ASAN
    GTEST_SKIP() << "AddressSanitizer's shadow memory does not fit in ulimit -v 600000";
#endif
    const fs::path dir = freshDir("driver-crash");
    const auto r = test::runProcess(
        "/bin/sh", {"-c", "ulimit -v 600000 && exec \"$0\" render --size 64x48 -o \"$1\"",
                    PHONGLAB_BINARY, (dir / "a.png").string()});
    if (r.exitCode == 0) {
        EXPECT_EQ(readPng(dir / "a.png").width(), 64);
        return;
    }
    EXPECT_EQ(r.exitCode, 1) << "ended by a signal, or another status: " << r.err;
    EXPECT_NE(r.err.find("crashed"), std::string::npos) << r.err;
    EXPECT_EQ(filesIn(dir), 0u);
}

// A mesh file whose name is not UTF-8 renders, but a scene file cannot hold its name: refused by
// --save-scene, exit 2, before any work and with no file (it was nlohmann's type_error 316,
// exit 1, after the PNG).
TEST(RenderCli, ASceneFileRefusesANameThatIsNotUtf8) {
    const fs::path dir = freshDir("save-scene-utf8");
    const fs::path mesh = dir / "m\xFF.obj";
    std::ofstream(mesh) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    const auto r =
        runPhonglab({"render", "-o", (dir / "a.png").string(), "--size", "64x48", "--mesh",
                     mesh.string(), "--save-scene", (dir / "s.json").string()});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("--save-scene"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("m\\xFF.obj"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("not UTF-8"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;
    EXPECT_EQ(filesIn(dir), 1u);  // the mesh alone
    // Without --save-scene the same mesh renders.
    EXPECT_EQ(runPhonglab({"render", "-o", (dir / "a.png").string(), "--size", "64x48", "--mesh",
                           mesh.string()})
                  .exitCode,
              0);
}

TEST(RenderCli, AReadOnlyTargetIsRefusedAndKept) {
    const fs::path dir = freshDir("read-only");
    const fs::path target = dir / "kept.png";
    std::ofstream(target) << "precious";
    fs::permissions(target, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    const auto r = runPhonglab({"render", "-o", target.string(), "--size", "32x32"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("read-only"), std::string::npos) << r.err;
    std::ifstream in(target);
    std::string text;
    in >> text;
    EXPECT_EQ(text, "precious");
    EXPECT_EQ(filesIn(dir), 1u);
}

TEST(RenderCli, ASymlinkTargetIsWrittenThrough) {
    const fs::path dir = freshDir("symlink");
    std::ofstream(dir / "real.png") << "old";
    fs::create_symlink("real.png", dir / "link.png");
    const auto r = runPhonglab({"render", "-o", (dir / "link.png").string(), "--size", "32x24"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::is_symlink(dir / "link.png")) << "the link itself was replaced";
    EXPECT_EQ(readPng(dir / "real.png").width(), 32);
    EXPECT_EQ(filesIn(dir), 2u);
}

TEST(RenderCli, ANameOfTheLongestLegalLengthIsWritten) {
    const fs::path dir = freshDir("long-name");
    const std::string name = std::string(251, 'a') + ".png";  // 255 bytes, a folder entry's most
    const auto r = runPhonglab({"render", "-o", (dir / name).string(), "--size", "16x16"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readPng(dir / name).width(), 16);
}

// One byte more than a folder entry holds: a usage error naming -o, before any work (it was
// "File name too long" at the rename, exit 1).
TEST(RenderCli, ANameLongerThanAFolderEntryHoldsIsAUsageError) {
    const fs::path dir = freshDir("too-long-name");
    const std::string name = std::string(252, 'a') + ".png";
    const auto r = runPhonglab({"render", "-o", (dir / name).string(), "--size", "16x16"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_EQ(r.err.rfind("phonglab render: -o", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("at most 255 bytes"), std::string::npos) << r.err;
    EXPECT_EQ(filesIn(dir), 0u);
}

// -o onto a dangling symlink makes its target and keeps the link, as onto any symlink; onto a
// loop of links it is a usage error naming the file (it said "cannot write : ...", no name).
TEST(RenderCli, ADanglingSymlinkIsWrittenThroughAndALoopIsRefused) {
    const fs::path dir = freshDir("dangling-symlink");
    fs::create_symlink("real.png", dir / "link.png");
    auto r = runPhonglab({"render", "-o", (dir / "link.png").string(), "--size", "32x24"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::is_symlink(dir / "link.png")) << "the link itself was replaced";
    EXPECT_EQ(readPng(dir / "real.png").width(), 32);
    EXPECT_EQ(filesIn(dir), 2u);

    fs::create_symlink("b.png", dir / "a.png");
    fs::create_symlink("a.png", dir / "b.png");
    r = runPhonglab({"render", "-o", (dir / "a.png").string(), "--size", "32x24"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("a.png"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("symbolic links"), std::string::npos) << r.err;
    EXPECT_EQ(filesIn(dir), 4u);  // the links and real.png, nothing new
}

TEST(RenderCli, AShaderFolderThatIsMissingOrEmptyIsAnErrorNotAFallBack) {
    const fs::path dir = freshDir("shader-dir");
    fs::create_directories(dir / "empty");
    for (const fs::path& folder : {dir / "missing", dir / "empty"}) {
        const auto r = runPhonglab({"render", "-o", (dir / "x.png").string(), "--size", "16x16"},
                                   {"PHONGLAB_SHADER_DIR=" + folder.string()});
        EXPECT_EQ(r.exitCode, 1) << folder;
        EXPECT_NE(r.err.find("PHONGLAB_SHADER_DIR=" + folder.string()), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(dir / "x.png"));
    }
}

TEST(RenderCli, HelpAndVersion) {
    const auto top = runPhonglab({"--help"});
    EXPECT_EQ(top.exitCode, 0);
    EXPECT_NE(top.out.find("render"), std::string::npos);
    EXPECT_NE(top.out.find("bench"), std::string::npos);
    const auto render = runPhonglab({"render", "--help"});
    EXPECT_EQ(render.exitCode, 0);
    for (const char* flag :
         {"--size",        "--camera",       "--target",        "--fov",     "--light-pos",
          "--light-color", "--object-color", "--background",    "--ambient", "--diffuse",
          "--specular",    "--shininess",    "--shading",       "--space",   "--scale",
          "--rotate",      "--translate",    "--no-light-cube", "--time",    "--specular-guard"}) {
        EXPECT_NE(render.out.find(flag), std::string::npos) << flag;
    }
    const auto version = runPhonglab({"--version"});
    EXPECT_EQ(version.exitCode, 0);
    EXPECT_EQ(version.out.rfind("phonglab ", 0), 0u) << version.out;
}

TEST(MakeRun, WithoutADisplayRendersTheDefaultSceneAndSaysSoInOneLine) {
    const fs::path dir = freshDir("make-run");
    const std::string script = std::string(PHONGLAB_SOURCE_DIR) + "/scripts/run-main-job.sh";
    const auto r =
        test::runProcess("/bin/bash", {"-c", "cd '" + dir.string() +
                                                 "' && exec env -u DISPLAY -u WAYLAND_DISPLAY "
                                                 "bash '" +
                                                 script + "' '" + PHONGLAB_BINARY + "'"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out.rfind("phonglab: no display", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("phonglab: wrote "), std::string::npos) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 2) << r.out;
    EXPECT_EQ(readPng(dir / "phonglab.png").width(), 800);
}

TEST(MakeRun, ADisplayThatCannotBeOpenedFallsBackToo) {
#ifndef PHONGLAB_HAVE_LAB
    GTEST_SKIP() << "the lab is not built here (the sanitizer build leaves it out)";
#endif
    const fs::path dir = freshDir("make-run-bad-display");
    const std::string script = std::string(PHONGLAB_SOURCE_DIR) + "/scripts/run-main-job.sh";
    const auto r = test::runProcess(
        "/bin/bash",
        {"-c", "mkdir -p '" + (dir / "tmp").string() + "' && cd '" + dir.string() +
                   "' && TMPDIR='" + (dir / "tmp").string() + "' DISPLAY=:65123 exec bash '" +
                   script + "' '" + PHONGLAB_BINARY + "'"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("cannot open a window"), std::string::npos) << r.out;
    EXPECT_TRUE(r.err.empty()) << r.err;
    EXPECT_TRUE(fs::exists(dir / "phonglab.png"));
    EXPECT_EQ(filesIn(dir / "tmp"), 0u) << "the script left a temporary file";
}

TEST(BenchCli, JsonHasTheDocumentedKeys) {
    const auto r = runPhonglab({"bench", "--frames", "5", "--floor", "--json", "--size", "64x48"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    for (const char* key : {"renderer", "width", "height", "frames", "render_ms_median",
                            "render_ms_p95", "readback_ms_median", "floor_ms_median"}) {
        EXPECT_TRUE(j.contains(key)) << key;
    }
    EXPECT_EQ(j["width"], 64);
    EXPECT_EQ(j["frames"], 5);
    EXPECT_GT(j["render_ms_median"].get<double>(), 0.0);
}

TEST(BenchCli, BadFrameCountIsAUsageError) {
    const auto r = runPhonglab({"bench", "--frames", "0"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--frames"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace phonglab
