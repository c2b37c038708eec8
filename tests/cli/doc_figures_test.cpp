// The docs' figures and the commands that make them: each figure of README.md and docs/**.md has
// the command under it (a "<!-- made by -->" block), each command makes a figure that the docs
// show, once, and scripts/make-doc-images.sh runs exactly those commands, in the same order.
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/doc_files.h"
#include "support/run_process.h"
#include "support/test_folder.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = PHONGLAB_SOURCE_DIR;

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

// The file a command writes, from the project's folder (where the docs' commands run): its -o,
// its --screenshot=, the lab's "captured:" or a benchmark script's "writes".
std::string writes(const std::string& command) {
    static const std::regex file(R"((?:-o |--screenshot=|captured: |writes )(docs/images/[^ ]+))");
    std::smatch m;
    return std::regex_search(command, m, file) ? m[1].str() : std::string();
}

// A figure's path from the project's folder: an image link is relative to its Markdown file
// (`../images/x.png` in docs/learn/), a command's output to the project's folder.
std::string figurePath(const fs::path& markdown, const std::string& link) {
    return fs::relative(markdown.parent_path() / link, kRoot).lexically_normal().generic_string();
}

TEST(DocFigures, EachFigureHasTheCommandThatMakesItAndTheScriptRunsThoseCommands) {
    std::vector<std::pair<std::string, std::string>> figures;  // path, and where it is shown
    std::vector<std::string> commands;
    static const std::regex image(R"(!\[[^\]]*\]\(([^)\s]+\.(?:png|gif))\))");
    for (const fs::path& md : test::markdownFiles()) {
        const std::string text = test::fileText(md);
        ASSERT_FALSE(text.empty()) << md;
        for (auto it = std::sregex_iterator(text.begin(), text.end(), image);
             it != std::sregex_iterator(); ++it) {
            figures.emplace_back(figurePath(md, (*it)[1].str()), fs::relative(md, kRoot).string());
        }
        for (std::string& c : madeByCommands(text)) commands.push_back(std::move(c));
    }
    ASSERT_GT(figures.size(), 30u);
    std::map<std::string, int> made;
    for (const std::string& c : commands) {
        EXPECT_TRUE(c.rfind("phonglab ", 0) == 0 || c.rfind("chromium ", 0) == 0 ||
                    c.rfind("scripts/bench-", 0) == 0)
            << "not a command: " << c;
        const std::string file = writes(c);
        EXPECT_FALSE(file.empty()) << "writes no figure: " << c;
        ++made[file];
    }
    // Each figure shown once, and made by one command: a second showing would have no command
    // of its own under it.
    for (const auto& [f, where] : figures) {
        EXPECT_EQ(made[f], 1) << where << ": " << f << " is made by " << made[f]
                              << " commands under a figure (or shown twice)";
        EXPECT_TRUE(fs::exists(kRoot / f)) << where << ": " << f;
        made.erase(f);
    }
    for (const auto& [file, count] : made) {
        ADD_FAILURE() << file << " is made (" << count << "x) but is no figure of the docs";
    }
    // The script's own list of what it runs: the same lines, in the same order.
    const auto listed = test::runProcess(
        "/bin/bash", {(kRoot / "scripts/make-doc-images.sh").string(), "--list"}, {});
    ASSERT_EQ(listed.exitCode, 0) << listed.err;
    std::vector<std::string> lines;
    std::istringstream in(listed.out);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    EXPECT_EQ(lines, commands);
}

// A figure of a page in docs/learn/ is found where its link points, from the project's folder.
TEST(DocFigures, AFiguresPathIsRelativeToItsPage) {
    EXPECT_EQ(figurePath(kRoot / "docs/learn/diffuse.md", "../images/a.png"), "docs/images/a.png");
    EXPECT_EQ(figurePath(kRoot / "README.md", "docs/images/a.png"), "docs/images/a.png");
    EXPECT_EQ(figurePath(kRoot / "docs/reference/lab.md", "../../docs/images/a.png"),
              "docs/images/a.png");
}

}  // namespace
}  // namespace phonglab
