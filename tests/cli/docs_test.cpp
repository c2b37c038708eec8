// The documentation holds to the program: the flag reference is what `phonglab help --markdown`
// makes of the command line, and every link between the Markdown files resolves (a file that
// is there, and a heading of it for an #anchor).
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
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
const fs::path kSource = PHONGLAB_SOURCE_DIR;

TEST(Docs, TheFlagReferenceIsWhatTheCommandLineMakes) {
#ifndef PHONGLAB_HAVE_LAB
    GTEST_SKIP() << "this build has no lab, whose flags the reference lists too";
#endif
    const test::ProcessResult r = test::runPhonglab({"help", "--markdown"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string committed = test::fileText(kSource / "docs/reference/flags.md");
    if (r.out != committed) {
        const fs::path made = test::freshTestFolder("flag-reference") / "flags.md";
        std::ofstream(made) << r.out;
        ADD_FAILURE() << "docs/reference/flags.md differs from what the command line makes ("
                      << made << "): run `phonglab help --markdown > docs/reference/flags.md` "
                      << "(make docs-reference)";
    }
    // It is the whole command line: every command, and a flag of each kind.
    for (const char* part :
         {"## The scene flags", "## phonglab render", "## phonglab lab", "## phonglab check",
          "## phonglab exercise", "`--ambient`", "`-o, --output`", "`--diffuse-map`"}) {
        EXPECT_NE(r.out.find(part), std::string::npos) << part;
    }
}

// GitHub's anchor of each heading: lower case, spaces to '-', punctuation dropped.
std::set<std::string> anchorsOf(const std::string& text) {
    std::set<std::string> out;
    std::istringstream in(text);
    bool fenced = false;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("```", 0) == 0) fenced = !fenced;
        if (fenced || line.empty() || line[0] != '#') continue;
        const std::size_t start = line.find_first_not_of('#');
        if (start == std::string::npos || line[start] != ' ') continue;
        std::string a;
        for (const char c : line.substr(start + 1)) {
            const auto u = static_cast<unsigned char>(c);
            if (std::isalnum(u) != 0 || c == '-' || c == '_') {
                a += static_cast<char>(std::tolower(u));
            } else if (c == ' ') {
                a += '-';
            }
        }
        out.insert(a);
    }
    return out;
}

TEST(Docs, EveryLinkBetweenTheMarkdownFilesResolves) {
    static const std::regex link(R"(\]\(([^)\s]+)\))");
    std::size_t checked = 0;
    for (const fs::path& file : test::markdownFiles()) {
        const std::string text = test::fileText(file);
        // Code is not prose: a link-like run in a fence or in backticks is not a link.
        std::string prose;
        std::istringstream in(text);
        bool fenced = false;
        for (std::string line; std::getline(in, line);) {
            if (line.rfind("```", 0) == 0) fenced = !fenced;
            if (!fenced) prose += std::regex_replace(line, std::regex("`[^`]*`"), "") + "\n";
        }
        for (auto m = std::sregex_iterator(prose.begin(), prose.end(), link);
             m != std::sregex_iterator(); ++m) {
            const std::string target = (*m)[1].str();
            if (target.find("://") != std::string::npos || target.rfind("mailto:", 0) == 0) {
                continue;
            }
            ++checked;
            const std::size_t hash = target.find('#');
            const std::string path = target.substr(0, hash);
            const fs::path resolved = path.empty() ? file : file.parent_path() / path;
            const std::string where = fs::relative(file, kSource).string() + ": " + target;
            if (!fs::exists(resolved)) {
                ADD_FAILURE() << where << ": no such file";
                continue;
            }
            if (hash != std::string::npos && resolved.extension() == ".md") {
                const std::string anchor = target.substr(hash + 1);
                EXPECT_TRUE(anchorsOf(test::fileText(resolved)).contains(anchor))
                    << where << ": no heading #" << anchor;
            }
        }
    }
    EXPECT_GT(checked, 10u);  // the README and the guide link each other
}

// The link check can fail: a file that is not there and a heading that is not there.
TEST(Docs, TheLinkCheckFindsAMissingHeading) {
    const std::set<std::string> a =
        anchorsOf("# Flag reference\n## The scene flags\n```\n# no\n```\n");
    EXPECT_TRUE(a.contains("flag-reference"));
    EXPECT_TRUE(a.contains("the-scene-flags"));
    EXPECT_FALSE(a.contains("no"));
}

}  // namespace
}  // namespace phonglab
