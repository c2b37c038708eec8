// The scene flags shared by `render`, `bench` and `lab`, declared on CLI11 from the schema's
// flag list: a scene file first, then the flags on top.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "io/mesh_library.h"
#include "render/learner_program.h"
#include "render/shader_library.h"
#include "scene/scene.h"
#include "scene/scene_flags.h"

namespace phonglab {

struct SceneArgs {
    std::string sceneFile;  // --scene, empty when not given
    GivenFlags given;
    LearnerShaderFiles learner;  // --vertex and --fragment, on the commands that draw them
};

// Declares --scene and every scene flag on app, storing what is given into args; the flags in
// `except` are left to the command (animate's --time is a range).
void addSceneFlags(CLI::App& app, SceneArgs& args, const std::vector<std::string>& except = {});

// The default scene, or the --scene file's, with the flags applied (--vertex and --fragment as
// its program). A scene whose light moves (--time) or whose path is drawn (--light-path on),
// with no scene file and no camera flag, is seen from lightPathCamera. Throws UsageError.
Scene buildScene(const SceneArgs& args);
// That rule by itself, for animate, whose times are its own: `moving` says the light moves.
void framePathUnlessCameraGiven(Scene& scene, const SceneArgs& args, bool moving);

// --custom FILE.glsl: the custom lighting function (docs/CUSTOM_LIGHTING.md).
void addCustomOption(CLI::App& app, std::string& target);
// The shaders of PHONGLAB_SHADER_DIR (or the built-in ones) with --custom's file, if given, as
// the custom lighting function; a file that cannot be read is a UsageError naming --custom.
ShaderLibrary shaderLibraryWith(const std::string& custom);
// --custom given without --shading or --lighting-model: the scene's model becomes custom, since
// that is what giving the file asks for.
void useCustomModel(Scene& scene, const SceneArgs& args, const std::string& custom);

// --vertex FILE and --fragment FILE: the learner's own program with the chapter's interface.
void addLearnerOptions(CLI::App& app, LearnerShaderFiles& target);
void addLearnerOptions(CLI::App& app, SceneArgs& args);
// Whether they were given; one without the other is a UsageError naming the missing one.
bool learnerFilesGiven(const LearnerShaderFiles& files);
// Builds them (a GL context must be current): a file that cannot be read or does not compile
// is a UsageError (exit 2: the learner's error, like a bad flag) with file:line:column and the
// line; each warning goes to stderr.
LearnerProgram buildLearnerProgram(const LearnerShaderFiles& files, bool es = false);
// The scene's program built, or none when it has none.
std::optional<LearnerProgram> learnerProgramFor(const Scene& scene, bool es = false);
// For a command that draws phonglab's own programs only: a scene with a program of its own (a
// scene file's "program") is a UsageError naming the command, not silently drawn without it.
void refuseLearnerProgram(const Scene& scene, const std::string& command);

// Makes every mesh and reads every lighting map the scene names now, so that a bad OBJ or image
// file is reported (exit 2) before any GL work; the reader's warnings go to stderr, one line
// each.
void loadSceneInputs(MeshLibrary& meshes, const Scene& scene);

}  // namespace phonglab
