// libFuzzer target: the shader folder's #include assembly (render/shader_library), on any bytes.
// The input is up to eight files, separated by a 0x01 byte, written as main.frag, 1.glsl ...
// 7.glsl in a folder of this process's own; assembling main.frag must end in its text or a
// std::runtime_error naming the file, never a crash, a hang, or a read outside the folder.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "render/shader_library.h"

using namespace phonglab;

namespace {
// The folder, removed when the fuzzer exits.
struct Folder {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("phonglab-include-fuzz-" + std::to_string(::getpid()));
    Folder() { std::filesystem::create_directories(path); }
    ~Folder() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
};

const std::filesystem::path& folder() {
    static const Folder dir;
    return dir.path;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    const std::filesystem::path& dir = folder();
    std::size_t start = 0;
    for (int i = 0; i < 8; ++i) {
        const std::string name = i == 0 ? "main.frag" : std::to_string(i) + ".glsl";
        const std::size_t end = std::min(input.find('\x01', start), input.size());
        std::ofstream(dir / name, std::ios::binary | std::ios::trunc)
            << (start <= input.size() ? input.substr(start, end - start) : std::string_view());
        start = end + 1;
    }
    try {
        const auto stage = ShaderLibrary(dir).stage(GL_FRAGMENT_SHADER, "main.frag", {});
        // Every line of the assembly is traced to a file of the folder or a built-in one.
        if (stage.origins.empty()) std::abort();
        for (const auto& origin : stage.origins) {
            if (origin.source < 0 ||
                static_cast<std::size_t>(origin.source) >= stage.sourceNames.size()) {
                std::abort();
            }
        }
    } catch (const std::runtime_error&) {
        // A refused file: what the messages say is checked by the GL tests.
    }
    return 0;
}
