// `phonglab shaders`: the built-in GLSL files, listed or copied into a folder to edit live
// (`phonglab lab --shader-dir DIR`) or to start a custom lighting function from.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <system_error>
#include <vector>

#include "cli/commands.h"
#include "image/atomic_file.h"
#include "image/file_series.h"
#include "render/embedded_shaders.h"
#include "scene/usage_error.h"

namespace phonglab {

namespace {
struct ShadersArgs {
    std::string exportDir;  // --export, empty when not given
    bool force = false;
};

int runShaders(const ShadersArgs& args) {
    const auto& shaders = embeddedShaders();
    if (args.exportDir.empty()) {
        for (const EmbeddedShader& s : shaders) {
            std::cout << s.name << "  (" << std::count(s.text.begin(), s.text.end(), '\n')
                      << " lines)\n";
        }
        std::cout << "copy them with: phonglab shaders --export DIR\n";
        return 0;
    }
    namespace fs = std::filesystem;
    const fs::path dir = args.exportDir;
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
        throw UsageError("--export", args.exportDir, "a folder (this is a file)");
    }
    // Nothing is overwritten unless asked: an edited shader is somebody's work.
    std::vector<std::string> there;
    for (const EmbeddedShader& s : shaders) {
        if (fs::exists(dir / s.name, ec)) there.emplace_back(s.name);
    }
    if (!there.empty() && !args.force) {
        std::string list;
        for (const std::string& n : there) list += (list.empty() ? "" : ", ") + n;
        throw UsageError("--export " + args.exportDir + ": " + list +
                         (there.size() == 1 ? " is" : " are") +
                         " there already; nothing was written (--force replaces them)");
    }
    // The files are staged in a hidden folder inside DIR and renamed into place together: a
    // full disk or a signal leaves none of them and none of the folders made (it had left 5 of
    // 13 files, and a rerun then needed --force).
    std::unique_ptr<MadeFolders> made;
    try {
        made = std::make_unique<MadeFolders>(dir);
    } catch (const std::system_error& e) {
        throw UsageError("--export", args.exportDir,
                         "a folder that can be made (" + std::string(e.what()) + ")");
    }
    // A folder that is read-only, on a read-only file system, or holding a read-only copy: the
    // same usage error, before anything is written.
    for (const EmbeddedShader& s : shaders) {
        const std::string why = whyOutputFolderUnusable(dir / s.name);
        if (!why.empty()) {
            throw UsageError("--export", args.exportDir,
                             "a folder phonglab can write (" + why + ")");
        }
    }
    std::vector<std::string> names;
    {
        FileSeries series(dir);
        for (const EmbeddedShader& s : shaders) {
            names.push_back((dir / s.name).string());
            series.write(names.back(),
                         {reinterpret_cast<const std::uint8_t*>(s.text.data()), s.text.size()});
        }
        series.commit(names);
    }
    made->keep();
    std::cout << "phonglab: wrote " << shaders.size() << " shaders to "
              << fs::absolute(dir).lexically_normal().string()
              << "\nedit them live with: phonglab lab --shader-dir " << args.exportDir
              << "\nor start a lighting function from custom_light.glsl: phonglab lab --custom "
              << (dir / "custom_light.glsl").string() << '\n';
    return 0;
}
}  // namespace

CommandRunner addShadersCommand(CLI::App& app) {
    auto args = std::make_shared<ShadersArgs>();
    CLI::App* cmd = app.add_subcommand(
        "shaders", "List the built-in GLSL files, or copy them into a folder to edit live");
    cmd->add_option("--export", args->exportDir,
                    "copy every shader into this folder (made if needed) for phonglab lab "
                    "--shader-dir DIR; files already there are refused unless --force")
        ->type_name("DIR");
    cmd->add_flag("--force", args->force, "with --export: replace the files already there");
    cmd->footer("Exit status: 0 listed or written, 1 failure at run time, 2 bad usage.");
    return [args] { return runShaders(*args); };
}

}  // namespace phonglab
