// libFuzzer target: the scene flags as the command line gives them (CLI11, then every value
// checked by the schema): the input is the arguments separated by NUL bytes.
#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/scene_flags.h"
#include "scene/usage_error.h"

using namespace phonglab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> args = {"render"};
    std::string current;
    for (std::size_t i = 0; i < size; ++i) {
        if (data[i] == 0) {
            args.push_back(current);
            current.clear();
        } else {
            current.push_back(static_cast<char>(data[i]));
        }
    }
    if (!current.empty()) args.push_back(current);
    // Files are not the flag parser's business (the scene file has its own target).
    for (std::string& a : args) {
        if (a.rfind("--scene", 0) == 0) a = "--size";
    }
    CLI::App app{"fuzz"};
    SceneArgs sceneArgs;
    addSceneFlags(app, sceneArgs);
    app.allow_extras();
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    try {
        app.parse(static_cast<int>(argv.size()), argv.data());
        (void)buildScene(sceneArgs);
    } catch (const CLI::ParseError&) {
    } catch (const UsageError&) {
    }
    return 0;
}
