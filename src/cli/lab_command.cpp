// `phonglab lab` (and `phonglab` alone): the interactive lab, started from render's scene flags.
#include <filesystem>
#include <memory>

#include "app/lab_app.h"
#include "cli/commands.h"
#include "cli/scene_flags.h"
#include "exercise/battery.h"
#include "exercise/exercise.h"
#include "scene/usage_error.h"
#include "util/regular_file.h"

namespace phonglab {

namespace {
struct LabArgs {
    SceneArgs scene;
    bool hidePanel = false;
    bool animate = false;
    bool msaa = false;
    bool noVsync = false;
    bool noPanelCache = false;
    bool fullSwap = false;
    int frames = 0;
    RenderPath path = RenderPath::Instanced;
    std::string shaderDir;
    std::string custom;
    std::string exercise;  // --exercise, empty when not given
};
}  // namespace

CommandRunner addLabCommand(CLI::App& app) {
    auto args = std::make_shared<LabArgs>();
    CLI::App* cmd = app.add_subcommand(
        "lab", "Open the interactive lab window (the default when no command is given)");
    addSceneFlags(*cmd, args->scene);
    cmd->add_flag("--hide-panel", args->hidePanel, "start with the panel hidden (Tab toggles it)");
    cmd->add_flag("--animate", args->animate,
                  "start the light moving on exercise 1's path (from --time, else 0)");
    cmd->add_flag("--msaa", args->msaa, "make the window with 4x MSAA (switchable in the panel)");
    cmd->add_flag("--no-vsync", args->noVsync, "start with vsync off");
    cmd->add_flag("--no-panel-cache", args->noPanelCache,
                  "draw the panel's triangles every frame rather than from its picture while it "
                  "does not change (what it costs: scripts/bench-panel.sh)");
    cmd->add_flag("--full-swap", args->fullSwap,
                  "swap the whole window every frame, the panel's picture copied in; with a "
                  "software renderer the lab otherwise shows the view alone while the panel "
                  "does not change (what it saves: scripts/bench-panel.sh)");
    addRenderPathOption(*cmd, args->path);
    cmd->add_option("--shader-dir", args->shaderDir,
                    "read the shaders from this folder (a copy made by phonglab shaders --export "
                    "DIR) and rebuild them whenever a file there is saved; a file that does not "
                    "compile keeps the last good image and shows the compiler's messages")
        ->type_name("DIR");
    addCustomOption(*cmd, args->custom);
    addLearnerOptions(*cmd, args->scene);
    cmd->add_option("--exercise", args->exercise,
                    "check your program (--vertex, --fragment) against this exercise at the start "
                    "and after each save, in the panel's Exercise section: " +
                        exerciseListText())
        ->type_name("NAME");
    addWholeNumberOption(
        *cmd, "--frames", args->frames, 1, 1000000,
        "run this many frames with vsync off, print 'frames N median X ms p95 Y ms', exit");
    cmd->footer(
        "--size sets the window's initial size. Without a display this exits 1: use "
        "`phonglab render -o FILE.png` instead.");
    return [args] {
        LabOptions o;
        o.scene = buildScene(args->scene);
        useCustomModel(o.scene, args->scene, args->custom);
        if (!args->shaderDir.empty()) {
            std::error_code ec;
            if (!std::filesystem::is_directory(args->shaderDir, ec) ||
                std::filesystem::is_empty(args->shaderDir, ec)) {
                throw UsageError("--shader-dir", args->shaderDir,
                                 "a folder of shaders (make one with phonglab shaders --export "
                                 "DIR)");
            }
            o.shaderDir = args->shaderDir;
        }
        (void)shaderLibraryWith(args->custom);  // --custom: a readable file, before any window
        if (!args->exercise.empty()) {
            const auto e = exerciseNamed(args->exercise);
            if (!e)
                throw UsageError("--exercise", args->exercise, exerciseRefusalText(args->exercise));
            if (!o.scene.program) {
                throw UsageError(
                    "--exercise checks your own program: give --vertex FILE "
                    "--fragment FILE too");
            }
            o.exercise = static_cast<int>(e->index());
            // Without a scene of the learner's, the exercise's own (its maps, its lights), the
            // flags given on top: a correct program then draws what the check expects.
            if (args->scene.sceneFile.empty()) {
                o.scene = applyFlags(sceneFromArgs(exerciseSceneFlags(*e)), args->scene.given);
                o.scene.program = args->scene.learner;
            }
        }
        if (o.scene.program) {
            // Readable files before any window; a compile error is shown in the lab instead.
            for (const std::string& f : {o.scene.program->vertex, o.scene.program->fragment}) {
                try {
                    (void)readRegularFile(f, kMaxShaderFileBytes, "a shader file");
                } catch (const InputFileError& e) {
                    throw UsageError(std::string(e.what()));
                }
            }
        }
        o.custom = args->custom;
        o.hidePanel = args->hidePanel;
        o.animate = args->animate;
        o.msaa = args->msaa;
        o.vsync = !args->noVsync;
        o.panelCache = !args->noPanelCache;
        o.partialPresent = !args->fullSwap;
        o.frames = args->frames;
        o.path = args->path;
        return runLab(o);
    };
}

}  // namespace phonglab
