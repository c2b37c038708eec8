// Every command the documentation shows runs: each ```sh block of the README and of docs/ (and
// each indented block of commands) is a case, its `phonglab ...` lines run in order (a `cd`
// line goes on for the lines after it, so that a block's `exercise start` makes the files
// its `check` reads) in a fresh folder holding the docs' inputs (models, scenes, custom
// functions, the exercises' starters and solutions), each expected to exit 0, or with the status
// its comment states ("# exit 2: ..." shows an error). A `phonglab lab` line runs a few frames
// under a private X server, and a `phonglab bench` line a few frames.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/image_compare.h"
#include "image/png_io.h"
#include "reference/reference_check.h"
#include "support/doc_files.h"
#include "support/run_process.h"
#include "support/test_folder.h"
#include "util/sanitizers.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;
const fs::path kDocsRoot = PHONGLAB_SOURCE_DIR;

struct DocCommand {
    std::string line;  // as the docs write it, continuation lines joined
    int exitCode = 0;  // what its comment says it exits with
};

struct DocBlock {
    std::string file;  // relative to the source folder
    int number = 0;    // the file's n-th ```sh block
    std::vector<DocCommand> commands;
};

// A line's comment off ("  # exit 2: names the flag"), and the status it states ("exit N"
// anywhere in it), if any.
DocCommand command(const std::string& joined) {
    static const std::regex comment(R"(\s+#\s.*$)");
    static const std::regex status(R"(\bexit (\d+))");
    DocCommand c;
    std::smatch m, s;
    if (std::regex_search(joined, m, comment)) {
        const std::string said = m[0].str();
        if (std::regex_search(said, s, status)) c.exitCode = std::stoi(s[1].str());
    }
    c.line = std::regex_replace(joined, comment, "");
    return c;
}

std::vector<DocBlock> docBlocks() {
    std::vector<DocBlock> out;
    for (const fs::path& file : test::markdownFiles()) {
        std::istringstream in(test::fileText(file));
        bool inside = false;
        int number = 0;
        DocBlock block;
        std::string pending;
        // An indented code block's commands (four spaces) are a block too, until a line of
        // prose.
        DocBlock indented;
        auto endIndented = [&] {
            if (!indented.commands.empty()) out.push_back(indented);
            indented.commands.clear();
        };
        for (std::string line; std::getline(in, line);) {
            if (!inside) {
                if (line == "```sh") {
                    endIndented();
                    inside = true;
                    block = {fs::relative(file, kDocsRoot).string(), ++number, {}};
                } else if (line.rfind("    phonglab", 0) == 0 || line.rfind("    cd ", 0) == 0) {
                    if (indented.commands.empty()) {
                        indented = {fs::relative(file, kDocsRoot).string(), ++number, {}};
                    }
                    indented.commands.push_back(command(line.substr(4)));
                } else if (!line.empty() && line.rfind("    ", 0) != 0) {
                    endIndented();
                }
                continue;
            }
            if (line == "```") {
                inside = false;
                pending.clear();
                if (!block.commands.empty()) out.push_back(block);
                continue;
            }
            // A line ending in a backslash goes on with the next.
            const bool continues = !line.empty() && line.back() == '\\';
            pending += continues ? line.substr(0, line.size() - 1) : line;
            if (continues) continue;
            const std::string whole = std::exchange(pending, {});
            if (whole.rfind("phonglab ", 0) == 0 || whole == "phonglab" ||
                whole.rfind("cd ", 0) == 0) {
                block.commands.push_back(command(whole));
            }
        }
        endIndented();
    }
    return out;
}

// A folder with what the docs' commands read, copied (never linked: a command's output must
// not land in the source tree).
fs::path workFolder(const std::string& name) {
    const fs::path dir = test::freshTestFolder(name);
    for (const char* input :
         {"docs/models", "docs/scenes", "docs/custom", "exercises", "tests/data/exercises"}) {
        fs::create_directories(dir / input);
        fs::copy(kDocsRoot / input, dir / input, fs::copy_options::recursive);
    }
    fs::create_directories(dir / "docs/images");
    return dir;
}

// The figures a block made are the committed ones, within the GL tests' tolerance
// (kObjectTolerance: max 3/255, mean 0.5/255 a channel): they were made on llvmpipe, and another
// driver rounds a little otherwise. A film (GIF) is not compared: its palette is ffmpeg's.
void expectTheCommittedFigures(const fs::path& dir, const DocBlock& b) {
    for (const auto& e : fs::directory_iterator(dir / "docs/images")) {
        if (e.path().extension() != ".png") continue;
        const fs::path committed = kDocsRoot / "docs/images" / e.path().filename();
        const std::string name = "docs/images/" + e.path().filename().string();
        if (!fs::exists(committed)) {
            ADD_FAILURE() << b.file << " block " << b.number << " makes " << name
                          << ", which is not committed";
            continue;
        }
        const Image made = readPng(e.path()), kept = readPng(committed);
        if (made.width() != kept.width() || made.height() != kept.height()) {
            ADD_FAILURE() << name << " is " << kept.width() << "x" << kept.height()
                          << " but its command makes " << made.width() << "x" << made.height()
                          << " (" << e.path() << "): make it again (scripts/make-doc-images.sh)";
            continue;
        }
        const ImageDifference d = compareImages(made, kept);
        if (d.maxDiff > kObjectTolerance.maxDiff || d.worstMean() > kObjectTolerance.meanDiff) {
            const fs::path diff = dir / (e.path().stem().string() + "-diff.png");
            writePng(diff, differenceImage(made, kept));
            ADD_FAILURE() << name << " differs from what its command makes: max " << d.maxDiff
                          << "/255, mean " << d.worstMean() << "/255 (made: " << e.path()
                          << ", difference: " << diff
                          << "): make it again (scripts/make-doc-images.sh)";
        }
    }
}

std::string blockName(const ::testing::TestParamInfo<DocBlock>& info) {
    std::string name = info.param.file + "_" + std::to_string(info.param.number);
    for (char& c : name) {
        if (std::isalnum(static_cast<unsigned char>(c)) == 0) c = '_';
    }
    return name;
}

// gtest's name for a case's block, when a case fails.
void PrintTo(const DocBlock& b, std::ostream* os) {
    *os << b.file << " block " << b.number;
}

class DocsCommands : public ::testing::TestWithParam<DocBlock> {};

TEST_P(DocsCommands, RunAsShown) {
#if defined(PHONGLAB_ASAN)
    GTEST_SKIP() << "the release run holds the docs' commands";
#endif
    const DocBlock& b = GetParam();
    const fs::path dir = workFolder("docs-commands/" + blockName({b, 0}));
    const std::string bin = fs::path(PHONGLAB_BINARY).parent_path().string();
    fs::path here = dir;  // a block's `cd` goes on for its later lines
    for (const DocCommand& c : b.commands) {
        std::string run = c.line;
        if (run.rfind("cd ", 0) == 0) {
            here /= run.substr(3);
            continue;
        }
        // A benchmark's length is its frame count, as the lab's: a few frames say it runs.
        if (run.rfind("phonglab bench", 0) == 0 && run.find("--frames") == std::string::npos) {
            run += " --frames 3";
        }
        // The lab: `phonglab lab ...`, or phonglab with no command (flags or nothing).
        const bool lab = run == "phonglab" || run.rfind("phonglab lab", 0) == 0 ||
                         run.rfind("phonglab -", 0) == 0;
        if (lab) {
#ifndef PHONGLAB_HAVE_LAB
            continue;  // this build has no lab
#endif
            // A few frames, then it ends by itself.
            if (run.find("--frames") == std::string::npos) run += " --frames 3";
            run = "xvfb-run -a -s '-screen 0 1920x1080x24' " + run;
        }
        const test::ProcessResult r = test::runProcess(
            "/bin/bash", {"-c", "cd '" + here.string() + "' && " + run},
            {"PATH=" + bin + ":" + std::string(std::getenv("PATH") ? std::getenv("PATH") : "")});
        EXPECT_EQ(r.exitCode, c.exitCode)
            << b.file << " block " << b.number << ": " << c.line << "\n"
            << r.out << r.err;
        // An explain line shows what its text promises: its pixel on the object (not the
        // background), and under Gouraud the triangle's vertices.
        if (run.rfind("phonglab explain", 0) == 0 && c.exitCode == 0) {
            const test::ProcessResult j = test::runProcess(
                "/bin/bash",
                {"-c", "cd '" + here.string() + "' && " +
                           (run.find("--json") == std::string::npos ? run + " --json" : run)},
                {"PATH=" + bin + ":" +
                 std::string(std::getenv("PATH") ? std::getenv("PATH") : "")});
            const nlohmann::json figures = nlohmann::json::parse(j.out, nullptr, false);
            ASSERT_TRUE(figures.is_object()) << c.line << j.out << j.err;
            EXPECT_EQ(figures["hit"], "object") << b.file << ": " << c.line;
            if (run.find("--shading gouraud") != std::string::npos) {
                EXPECT_TRUE(figures.contains("vertices")) << b.file << ": " << c.line;
            }
        }
    }
    expectTheCommittedFigures(dir, b);
}

INSTANTIATE_TEST_SUITE_P(Docs, DocsCommands, ::testing::ValuesIn(docBlocks()), blockName);

// The reading can fail: a block's lines, their continuations, and a stated exit status.
TEST(DocsCommandsReading, ContinuationsAndStatedErrorsAreRead) {
    const DocCommand ok = command("phonglab render -o a.png   # the default scene");
    EXPECT_EQ(ok.line, "phonglab render -o a.png");
    EXPECT_EQ(ok.exitCode, 0);
    const DocCommand bad = command("phonglab render --shininess -3   # exit 2: names the flag");
    EXPECT_EQ(bad.line, "phonglab render --shininess -3");
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_EQ(command("phonglab compare a.png b.png   # how they differ (exit 1: over)").exitCode,
              1);
    EXPECT_EQ(command("phonglab render --exit-code-free -o exit.png").exitCode, 0);
    const std::vector<DocBlock> blocks = docBlocks();
    EXPECT_GT(blocks.size(), 20u);
    const bool joined = std::any_of(blocks.begin(), blocks.end(), [](const DocBlock& b) {
        return std::any_of(b.commands.begin(), b.commands.end(), [](const DocCommand& c) {
            return c.line.find("--light point:") != std::string::npos &&
                   c.line.find("--light spot:") != std::string::npos;
        });
    });
    EXPECT_TRUE(joined) << "the README's three-light command, its lines joined";
}

}  // namespace
}  // namespace phonglab
