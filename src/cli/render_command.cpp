// `phonglab render`: the scene, headless, to a PNG.
#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "cli/commands.h"
#include "cli/output_file.h"
#include "cli/pixel_option.h"
#include "cli/scene_flags.h"
#include "gl/gl_error.h"
#include "image/atomic_file.h"
#include "image/heat_map.h"
#include "image/image_compare.h"
#include "image/png_io.h"
#include "io/scene_file.h"
#include "platform/headless_context.h"
#include "reference/inspect_arrows.h"
#include "render/render_image.h"
#include "scene/demo_scene.h"
#include "scene/scene_schema.h"
#include "scene/usage_error.h"
#include "util/utf8.h"

namespace phonglab {

namespace {
struct RenderArgs {
    std::string output;
    std::string saveScene;       // --save-scene, empty when not given
    std::string compareMistake;  // --compare-mistake, empty when not given
    std::string inspect;         // --inspect X,Y, empty when not given
    RenderPath path = RenderPath::Instanced;
    std::string custom;  // --custom, empty when not given
    SceneArgs scene;
};

// The scene with the mistake called `name`, from the schema's own row (its names and message).
Scene withMistake(Scene scene, const std::string& name) {
    for (const Param<Scene>& p : sceneParams()) {
        if (p.spec.key != "mistake") continue;
        if (!setFromText(p.spec, p.bind(scene), name) || name == "none") {
            throw UsageError(
                "--compare-mistake", name,
                "one of the mistakes (" + refusalText(p.spec, name) + ", except none)");
        }
        return scene;
    }
    throw std::logic_error("the schema has no mistake row");
}

// Right | mistake | their difference amplified, one row: the mistake and what it changes, and
// how many pixels that is.
struct MistakeComparison {
    Image image;
    std::size_t changed = 0;
};
MistakeComparison mistakeComparison(SceneRenderer& renderer, const Scene& scene,
                                    const std::string& name) {
    Scene right = scene;
    right.shading.mistake = Mistake::None;
    const Image a = renderImage(renderer, right);
    const Image b = renderImage(renderer, withMistake(right, name));
    constexpr double kAmplify = 2.0;  // small differences blue, large ones red to white
    const Image images[] = {a, b, heatMap(a, b, kAmplify)};
    return {sideBySide(images, 4, {255, 255, 255, 255}), pixelsOver(a, b, 0)};
}

// Where a mistake that changes nothing in this view does show.
std::string whereItShows(const std::string& name) {
    if (name == "no-normal-matrix") {
        const DemoSceneInfo& demo = kDemoScenes[demoSceneFor("normal-matrix")];
        return std::string(demo.hidden) + "; try the demo of a squashed sphere: --scene " +
               std::string(kDemoPrefix) + std::string(demo.name);
    }
    if (name == "view-pos-origin") {
        return "with --space view the camera is at the origin anyway; try --space world";
    }
    return "the terms it breaks are not in this view; try another light or camera (--light-pos, "
           "--camera), or phonglab check's battery";
}

int runRender(const RenderArgs& args) {
    // Both files are checked before any GL work, and the PNG exists as a hidden temporary: a bad
    // name or folder is a usage error, and a failure leaves neither file.
    OutputFile output("-o", args.output, ".png");
    if (!args.saveScene.empty()) checkOutputPath("--save-scene", args.saveScene, ".json");
    Scene scene = buildScene(args.scene);
    useCustomModel(scene, args.scene, args.custom);
    if (scene.program && !args.compareMistake.empty()) {
        throw UsageError(
            "--compare-mistake draws phonglab's own programs; it does not go with "
            "--vertex and --fragment (phonglab check grades those)");
    }
    ShaderLibrary shaders = shaderLibraryWith(args.custom);
    // The scene file's text is made now: a name it cannot hold is a usage error before any work.
    std::string sceneText;
    if (!args.saveScene.empty()) {
        try {
            sceneText = sceneFileText(args.saveScene, scene);
        } catch (const UsageError& e) {
            throw UsageError("--save-scene " + escapeNonUtf8(args.saveScene) + ": " + e.what());
        }
    }
    MeshLibrary meshes;
    loadSceneInputs(meshes, scene);

    HeadlessContext context;
    RendererOptions options;
    options.path = args.path;
    SceneRenderer renderer(std::move(shaders), options, meshes.source());
    OverlayLines overlays;
    if (!args.inspect.empty()) {
        const auto [x, y] = parsePixelOption("--inspect", args.inspect, scene);
        overlays.onTop = inspectArrows(scene, x, y, meshes.source());
    }
    const std::optional<LearnerProgram> learner = learnerProgramFor(scene, renderer.shaders().es());
    DrawDescription d = DrawDescription{}.withOverlays(overlays);
    if (learner) d = d.withProgram(*learner);
    std::optional<MistakeComparison> compared;
    if (!args.compareMistake.empty()) {
        compared = mistakeComparison(renderer, scene, args.compareMistake);
    }
    const Image img = compared ? compared->image : renderImage(renderer, scene, d);
    output.write(encodePng(img));
    // The scene file is written before the PNG is committed: a failure leaves neither.
    if (!args.saveScene.empty()) {
        writeFileAtomically(
            args.saveScene,
            std::span(reinterpret_cast<const std::uint8_t*>(sceneText.data()), sceneText.size()));
    }
    output.commit();
    std::cout << "phonglab: wrote "
              << std::filesystem::absolute(args.output).lexically_normal().string() << " ("
              << img.width() << "x" << img.height() << ", " << describe(scene.shading) << "; "
              << gl::rendererString() << ", " << context.platformName() << ")\n";
    if (compared) {
        // A black difference panel says nothing by itself.
        if (compared->changed == 0) {
            std::cout << "phonglab: the mistake " << args.compareMistake
                      << " changes no pixel of this view: " << whereItShows(args.compareMistake)
                      << "\n";
        } else {
            std::cout << "phonglab: the mistake " << args.compareMistake << " changes "
                      << compared->changed << " of " << scene.width * scene.height
                      << " pixels of this view\n";
        }
    }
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
    cmd->add_option("--compare-mistake", args->compareMistake,
                    "write the right image, the image with this mistake (see --mistake) and "
                    "their difference amplified, side by side")
        ->type_name("NAME");
    cmd->add_option("--inspect", args->inspect,
                    "draw the vectors at the surface point under this pixel as arrows 0.5 long: "
                    "N blue, L yellow (each light), V white, R red, H green")
        ->type_name("X,Y");
    addRenderPathOption(*cmd, args->path);
    addCustomOption(*cmd, args->custom);
    addLearnerOptions(*cmd, args->scene);
    addSceneFlags(*cmd, args->scene);
    cmd->footer(
        "Exit status: 0 written, 1 failure at run time (no GL, shader error), 2 bad usage.");
    return [args] { return runRender(*args); };
}

}  // namespace phonglab
