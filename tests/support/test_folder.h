// A fresh, empty folder under the build tree for one test's files.
#pragma once

#include <filesystem>
#include <string>

namespace phonglab::test {

// PHONGLAB_TEST_TMP/NAME, emptied and made again.
inline std::filesystem::path freshTestFolder(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(PHONGLAB_TEST_TMP) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace phonglab::test
