// Files phonglab reads that are not regular files (and a loop of links, which is no file): a FIFO
// (which blocked forever) and a device (which /dev/zero made an unbounded read) are refused by
// type, at once, naming the file; every command that reads a file is covered.
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/run_process.h"
#include "support/test_folder.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;

struct InputCase {
    std::string name;
    std::vector<std::string> args;  // "@" stands for the case's folder
    std::string expected;           // in the message
    std::vector<std::string> env = {};
    int exitCode = 2;  // bad input; a shader folder's file is found while building: 1
};

std::vector<std::string> placed(const std::vector<std::string>& args, const fs::path& dir) {
    std::vector<std::string> out;
    for (std::string a : args) {
        for (std::size_t at; (at = a.find('@')) != std::string::npos;)
            a.replace(at, 1, dir.string());
        out.push_back(a);
    }
    return out;
}

class NotARegularFile : public testing::TestWithParam<InputCase> {};

// Each case runs under `timeout`: a hang is exit 124 and a failed case, not a stuck suite.
TEST_P(NotARegularFile, IsRefusedAtOnceNamingItAndWritesNothing) {
    const InputCase& c = GetParam();
    const fs::path dir = test::freshTestFolder("not-regular-" + c.name);
    ASSERT_EQ(mkfifo((dir / "fifo.obj").c_str(), 0600), 0);
    ASSERT_EQ(mkfifo((dir / "fifo.json").c_str(), 0600), 0);
    ASSERT_EQ(mkfifo((dir / "fifo.png").c_str(), 0600), 0);
    ASSERT_EQ(mkfifo((dir / "fifo.glsl").c_str(), 0600), 0);
    fs::create_symlink("loop-b.obj", dir / "loop-a.obj");  // each the other's target
    fs::create_symlink("loop-a.obj", dir / "loop-b.obj");
    std::ofstream(dir / "fifo-mesh.json")
        << R"({"format": "phonglab-scene", "version": 1, "objects": [{"mesh": "fifo.obj"}]})";
    ASSERT_EQ(
        test::runPhonglab({"render", "--size", "16x12", "-o", (dir / "a.png").string()}).exitCode,
        0);
    const auto shaders = test::runPhonglab({"shaders", "--export", (dir / "sh").string()});
    ASSERT_EQ(shaders.exitCode, 0) << shaders.err;
    ASSERT_EQ(mkfifo((dir / "sh" / "fifo.glsl").c_str(), 0600), 0);
    {
        std::ifstream in(dir / "sh" / "object.frag");
        std::string first, rest;
        std::getline(in, first);
        rest.assign(std::istreambuf_iterator<char>(in), {});
        std::ofstream(dir / "sh" / "object.frag") << first << "\n#include \"fifo.glsl\"\n" << rest;
    }
    std::vector<std::string> args = {"20", PHONGLAB_BINARY};
    for (const std::string& a : placed(c.args, dir)) args.push_back(a);
    std::vector<std::string> env;
    for (const std::string& e : placed(c.env, dir)) env.push_back(e);
    const auto r = test::runProcess("/usr/bin/timeout", args, env);
    EXPECT_NE(r.exitCode, 124) << "it hung";
    EXPECT_EQ(r.exitCode, c.exitCode) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

const std::string kFifo = "is a FIFO (named pipe), not a regular file";
const std::string kDevice = "/dev/zero: is a device, not a regular file";

INSTANTIATE_TEST_SUITE_P(
    Inputs, NotARegularFile,
    testing::Values(
        InputCase{"mesh", {"render", "--mesh", "@/fifo.obj", "-o", "@/out.png"}, kFifo},
        InputCase{"scene", {"render", "--scene", "@/fifo.json", "-o", "@/out.png"}, kFifo},
        // Called "no such file" before.
        InputCase{"mesh-loop",
                  {"render", "--mesh", "@/loop-a.obj", "-o", "@/out.png"},
                  "loop-a.obj: a loop of symbolic links, no file"},
        InputCase{"scene-mesh",
                  {"render", "--scene", "@/fifo-mesh.json", "-o", "@/out.png"},
                  "fifo.obj: " + kFifo},
        InputCase{"compare", {"compare", "@/a.png", "@/fifo.png", "-o", "@/out.png"}, kFifo},
        InputCase{"compare-zero", {"compare", "@/a.png", "/dev/zero"}, kDevice},
        InputCase{"custom", {"render", "--custom", "@/fifo.glsl", "-o", "@/out.png"}, kFifo},
        InputCase{"custom-zero", {"render", "--custom", "/dev/zero", "-o", "@/out.png"}, kDevice},
        InputCase{"include",
                  {"render", "-o", "@/out.png"},
                  "#include \"fifo.glsl\": ",
                  {"PHONGLAB_SHADER_DIR=@/sh"},
                  1},
        InputCase{"map", {"render", "--diffuse-map", "@/fifo.png", "-o", "@/out.png"}, kFifo},
        InputCase{
            "map-zero", {"render", "--emission-map", "/dev/zero", "-o", "@/out.png"}, kDevice},
        InputCase{
            "sweep-mesh", {"sweep", "--param", "mesh=cube,@/fifo.obj", "-o", "@/out.png"}, kFifo}),
    [](const testing::TestParamInfo<InputCase>& i) {
        std::string n = i.param.name;
        for (char& ch : n) {
            if (ch == '-') ch = '_';
        }
        return n;
    });

}  // namespace
}  // namespace phonglab
