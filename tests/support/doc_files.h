// The project's Markdown files (README.md and docs/**.md), in one order: the docs' tests read
// the same list.
#pragma once

#include <algorithm>
#include <filesystem>
#include <vector>

namespace phonglab::test {

// README.md first, then docs/**.md in the order of their paths.
inline std::vector<std::filesystem::path> markdownFiles() {
    const std::filesystem::path root = PHONGLAB_SOURCE_DIR;
    std::vector<std::filesystem::path> docs;
    for (const auto& e : std::filesystem::recursive_directory_iterator(root / "docs")) {
        if (e.is_regular_file() && e.path().extension() == ".md") docs.push_back(e.path());
    }
    std::sort(docs.begin(), docs.end());
    docs.insert(docs.begin(), root / "README.md");
    return docs;
}

}  // namespace phonglab::test
