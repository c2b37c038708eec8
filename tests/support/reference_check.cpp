// Failure artifacts: actual, expected and difference images.
#include "support/reference_check.h"

#include <filesystem>

#include "image/png_io.h"

namespace phonglab::test {

std::string writeArtifacts(const std::string& name, const Image& actual, const Image& expected,
                           const std::vector<bool>& mask) {
    const std::filesystem::path dir = PHONGLAB_ARTIFACT_DIR;
    std::filesystem::create_directories(dir);
    writePng(dir / (name + "-actual.png"), actual);
    writePng(dir / (name + "-expected.png"), expected);
    writePng(dir / (name + "-diff.png"), differenceImage(actual, expected, mask));
    return dir.string();
}

}  // namespace phonglab::test
