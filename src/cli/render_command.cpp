// `phonglab render`: the scene, headless, to a PNG.
#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/scene_flags.h"
#include "gl/gl_error.h"
#include "image/atomic_file.h"
#include "image/png_io.h"
#include "io/scene_file.h"
#include "platform/headless_context.h"
#include "render/render_image.h"
#include "scene/usage_error.h"

namespace phonglab {

namespace {
struct RenderArgs {
    std::string output;
    std::string saveScene;  // --save-scene, empty when not given
    SceneArgs scene;
};

bool endsWithPng(const std::string& name) {
    if (name.size() < 5) return false;
    std::string ext = name.substr(name.size() - 4);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".png";
}

int runRender(const RenderArgs& args) {
    if (!endsWithPng(args.output)) {
        throw UsageError("-o", args.output, "a file name ending in .png");
    }
    if (const std::string why = whyOutputFolderUnusable(args.output); !why.empty()) {
        throw UsageError("-o", args.output, "a file in an existing, writable folder (" + why + ")");
    }
    if (!args.saveScene.empty()) {
        const std::string& s = args.saveScene;
        if (s.size() < 6 || s.substr(s.size() - 5) != ".json") {
            throw UsageError("--save-scene", s, "a file name ending in .json");
        }
        if (const std::string why = whyOutputFolderUnusable(s); !why.empty()) {
            throw UsageError("--save-scene", s,
                             "a file in an existing, writable folder (" + why + ")");
        }
    }
    const Scene scene = buildScene(args.scene);
    // The output file exists (as a hidden temporary) before any GL work, so a folder where no
    // file can be made is a usage error, not a failure after rendering.
    std::unique_ptr<AtomicFileWriter> output;
    try {
        output = std::make_unique<AtomicFileWriter>(args.output);
    } catch (const FileCreateError& e) {
        // A folder the user cannot write to is a bad -o; a full disk or too many open files is
        // a failure at run time.
        switch (e.code) {
            case EACCES:
            case EPERM:
            case EROFS:
            case ENOENT:
            case ENOTDIR:
            case ENAMETOOLONG:
            case EISDIR:
                throw UsageError("-o", args.output,
                                 std::string("a file in a writable folder (") + e.what() + ")");
            default:
                throw;
        }
    }

    HeadlessContext context;
    SceneRenderer renderer;
    const Image img = renderImage(renderer, scene);
    output->write(encodePng(img));
    // The scene file is written before the PNG is committed: a failure leaves neither.
    if (!args.saveScene.empty()) saveSceneFile(args.saveScene, scene);
    output->commit();
    std::cout << "phonglab: wrote "
              << std::filesystem::absolute(args.output).lexically_normal().string() << " ("
              << scene.width << "x" << scene.height << ", " << describe(scene.shading) << "; "
              << gl::rendererString() << ", " << context.platformName() << ")\n";
    return 0;
}
}  // namespace

CommandRunner addRenderCommand(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand(
        "render", "Draw the scene headless (EGL, no window) and write it to a PNG");
    cmd->add_option("-o,--output", args->output, "the PNG file to write")
        ->required()
        ->type_name("FILE.png");
    cmd->add_option("--save-scene", args->saveScene,
                    "also write the complete scene (every value, defaults included) to this file")
        ->type_name("FILE.json");
    addSceneFlags(*cmd, args->scene);
    cmd->footer(
        "Exit status: 0 written, 1 failure at run time (no GL, shader error), 2 bad usage.");
    return [args] { return runRender(*args); };
}

}  // namespace phonglab
