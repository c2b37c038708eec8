// `phonglab lab` (and `phonglab` alone): the interactive lab, started from render's scene flags.
#include <memory>

#include "app/lab_app.h"
#include "cli/commands.h"
#include "cli/scene_flags.h"

namespace phonglab {

namespace {
struct LabArgs {
    SceneArgs scene;
    bool hidePanel = false;
    bool animate = false;
    bool msaa = false;
    bool noVsync = false;
    int frames = 0;
    RenderPath path = RenderPath::Instanced;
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
    addRenderPathOption(*cmd, args->path);
    addWholeNumberOption(
        *cmd, "--frames", args->frames, 1, 1000000,
        "run this many frames with vsync off, print 'frames N median X ms p95 Y ms', exit");
    cmd->footer(
        "--size sets the window's initial size. Without a display this exits 1: use "
        "`phonglab render -o FILE.png` instead.");
    return [args] {
        LabOptions o;
        o.scene = buildScene(args->scene);
        o.hidePanel = args->hidePanel;
        o.animate = args->animate;
        o.msaa = args->msaa;
        o.vsync = !args->noVsync;
        o.frames = args->frames;
        o.path = args->path;
        return runLab(o);
    };
}

}  // namespace phonglab
