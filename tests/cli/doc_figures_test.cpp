// The README's figures and the commands that make them: each figure has the command under it
// (a "<!-- made by -->" block), each command makes a figure of the README, and
// scripts/make-doc-images.sh runs exactly those commands.
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/run_process.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;

std::string readme() {
    std::ifstream in(fs::path(PHONGLAB_SOURCE_DIR) / "README.md");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The lines of each ```sh block right after a "<!-- made by -->" line.
std::vector<std::string> madeByCommands(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    bool marked = false, inside = false;
    for (std::string line; std::getline(in, line);) {
        if (inside) {
            if (line == "```") {
                inside = false;
            } else if (!line.empty()) {
                out.push_back(line);
            }
        } else if (marked) {
            inside = line == "```sh";
            marked = false;
        } else {
            marked = line == "<!-- made by -->";
        }
    }
    return out;
}

// The file a command writes: its -o, its --screenshot= or the lab's "captured:".
std::string writes(const std::string& command) {
    static const std::regex file(R"((?:-o |--screenshot=|captured: )(docs/images/[^ ]+))");
    std::smatch m;
    return std::regex_search(command, m, file) ? m[1].str() : std::string();
}

TEST(DocFigures, EachFigureHasTheCommandThatMakesItAndTheScriptRunsThoseCommands) {
    const std::string text = readme();
    ASSERT_FALSE(text.empty());
    std::vector<std::string> figures;
    static const std::regex image(R"(!\[[^\]]*\]\((docs/images/[^)]+)\))");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), image);
         it != std::sregex_iterator(); ++it) {
        figures.push_back((*it)[1].str());
    }
    ASSERT_GT(figures.size(), 20u);
    const std::vector<std::string> commands = madeByCommands(text);
    std::map<std::string, int> made;
    for (const std::string& c : commands) {
        EXPECT_TRUE(c.rfind("phonglab ", 0) == 0 || c.rfind("chromium ", 0) == 0)
            << "not a command: " << c;
        const std::string file = writes(c);
        EXPECT_FALSE(file.empty()) << "writes no figure: " << c;
        ++made[file];
    }
    for (const std::string& f : figures) {
        EXPECT_EQ(made[f], 1) << f << ": made by " << made[f] << " commands under it";
        EXPECT_TRUE(fs::exists(fs::path(PHONGLAB_SOURCE_DIR) / f)) << f;
        made.erase(f);
    }
    for (const auto& [file, count] : made) {
        ADD_FAILURE() << file << " is made (" << count << "x) but is no figure of the README";
    }
    // The script's own list of what it runs: the same lines, in the same order.
    const auto listed = test::runProcess(
        "/bin/bash",
        {(fs::path(PHONGLAB_SOURCE_DIR) / "scripts/make-doc-images.sh").string(), "--list"}, {});
    ASSERT_EQ(listed.exitCode, 0) << listed.err;
    std::vector<std::string> lines;
    std::istringstream in(listed.out);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    EXPECT_EQ(lines, commands);
}

}  // namespace
}  // namespace phonglab
