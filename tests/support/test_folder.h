// A fresh, empty folder under the build tree for one test's files, and reading them back.
#pragma once

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

namespace phonglab::test {

// PHONGLAB_TEST_TMP/NAME, emptied and made again.
inline std::filesystem::path freshTestFolder(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(PHONGLAB_TEST_TMP) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

// The number of entries in `dir` (files and folders, not recursive).
inline std::size_t filesIn(const std::filesystem::path& dir) {
    return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(dir),
                                                  std::filesystem::directory_iterator()));
}

// The whole of the text file `path` ("" when it cannot be read: the caller's check fails).
inline std::string fileText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace phonglab::test
