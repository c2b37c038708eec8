// A fresh, empty folder under the build tree for one test's files.
#pragma once

#include <cstddef>
#include <filesystem>
#include <iterator>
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

}  // namespace phonglab::test
