// CLI11 declarations of the scene flags (every occurrence kept and checked) and of the options
// the commands share.
#include "cli/scene_flags.h"

#include <algorithm>
#include <iostream>
#include <stdexcept>

#include "cli/commands.h"
#include "image/map_source.h"
#include "io/scene_file.h"
#include "scene/demo_scene.h"
#include "scene/light_path_view.h"
#include "scene/usage_error.h"
#include "scene/value_parsing.h"
#include "util/float_text.h"
#include "util/regular_file.h"
#include "util/suggest.h"

namespace phonglab {

void addSceneFlags(CLI::App& app, SceneArgs& args, const std::vector<std::string>& except) {
    app.add_option("--scene", args.sceneFile,
                   "a scene file (docs/SCENE_FORMAT.md; a regular file of up to 4 MiB), or a "
                   "built-in demo where a switch shows: " +
                       demoSceneList(kDemoPrefix) + "; the flags below apply on top of it")
        ->type_name("FILE.json");
    for (const SceneFlagInfo& f : sceneFlags()) {
        const std::string flag = f.flag;
        if (std::find(except.begin(), except.end(), flag) != except.end()) continue;
        if (f.shape.empty()) {
            app.add_flag_callback(
                flag, [&args, flag] { args.given[flag].push_back(""); }, f.help);
            continue;
        }
        app.add_option_function<std::vector<std::string>>(
               flag,
               [&args, flag](const std::vector<std::string>& values) {
                   auto& all = args.given[flag];
                   all.insert(all.end(), values.begin(), values.end());
               },
               f.help)
            ->type_name(f.shape)
            ->allow_extra_args(false)
            // Every occurrence reaches the scene, which checks each and keeps the last.
            ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    }
}

namespace {
// --scene's file, or the built-in scene demo:NAME.
Scene baseScene(const std::string& sceneFile) {
    if (sceneFile.empty()) return Scene{};
    if (!sceneFile.starts_with(kDemoPrefix)) return loadSceneFile(sceneFile);
    const std::string name = sceneFile.substr(kDemoPrefix.size());
    const auto demo = demoSceneNamed(name);
    if (!demo) {
        std::vector<std::string> names;
        for (const DemoSceneInfo& d : kDemoScenes) names.emplace_back(d.name);
        throw UsageError(
            "--scene", sceneFile,
            "a scene file or demo:NAME, NAME one of " + demoSceneList() + didYouMean(name, names));
    }
    return demoScene(*demo);
}
}  // namespace

void framePathUnlessCameraGiven(Scene& scene, const SceneArgs& args, bool moving) {
    if (!moving && !showsLightPath(scene)) return;
    if (!args.sceneFile.empty()) return;  // a scene file has its camera
    for (const char* flag : {"--camera", "--target", "--fov", "--preset"}) {
        if (args.given.contains(flag)) return;
    }
    scene.camera = lightPathCamera(scene);
}

Scene buildScene(const SceneArgs& args) {
    const Scene base = baseScene(args.sceneFile);
    Scene scene = applyFlags(base, args.given);
    framePathUnlessCameraGiven(scene, args, false);
    if (learnerFilesGiven(args.learner)) {
        scene.program = args.learner;  // over the file's
        validateScene(scene);          // again: what the scene allows may depend on it (gamma)
    }
    return scene;
}

void addWholeNumberOption(CLI::App& cmd, const std::string& name, int& target, int lo, int hi,
                          const std::string& help) {
    cmd.add_option_function<std::string>(
           name,
           [&target, name, lo, hi](const std::string& v) {
               const auto n = parseWholeNumber(v, lo, hi);
               if (!n) {
                   throw UsageError(
                       name, v, "a whole number " + std::to_string(lo) + ".." + std::to_string(hi));
               }
               target = static_cast<int>(*n);
           },
           help)
        ->type_name("N");
}

void addNumberOption(CLI::App& cmd, const std::string& name, double& target, double lo, double hi,
                     const std::string& typeName, const std::string& help) {
    cmd.add_option_function<std::string>(
           name,
           [&target, name, lo, hi](const std::string& v) {
               const auto x = parseFinite(v);
               if (!x || *x < lo || *x > hi) {
                   throw UsageError(name, v,
                                    "a number in [" + shortestDoubleText(lo) + ", " +
                                        shortestDoubleText(hi) + "]");
               }
               target = *x;
           },
           help)
        ->type_name(typeName);
}

void addRenderPathOption(CLI::App& cmd, RenderPath& target) {
    cmd.add_option_function<std::string>(
           "--render-path",
           [&target](const std::string& v) {
               for (std::size_t i = 0; i < kRenderPathNames.size(); ++i) {
                   if (kRenderPathNames[i] == v) {
                       target = static_cast<RenderPath>(i);
                       return;
                   }
               }
               throw UsageError("--render-path", v, "instanced or naive");
           },
           "instanced (the default: one draw per mesh, culled, nearest first) or naive (the "
           "chapter's way, the benchmarks' baseline: a draw per object, uniforms set by name, "
           "inverse() per vertex)")
        ->type_name("PATH");
}

void addCustomOption(CLI::App& app, std::string& target) {
    app.add_option("--custom", target,
                   "your own lighting function: a GLSL file defining customLight (up to 1 MiB; the "
                   "interface "
                   "and an example: docs/CUSTOM_LIGHTING.md); the shading custom uses it, and "
                   "giving it selects that shading unless --shading or --lighting-model says "
                   "otherwise")
        ->type_name("FILE.glsl");
}

ShaderLibrary shaderLibraryWith(const std::string& custom) {
    ShaderLibrary library = ShaderLibrary::fromEnvironment();
    if (!custom.empty()) {
        try {
            library.setFile("custom_light.glsl", custom);
        } catch (const std::runtime_error& e) {
            throw UsageError(
                "--custom", custom,
                "a readable GLSL file defining customLight (" + std::string(e.what()) + ")");
        }
    }
    return library;
}

void useCustomModel(Scene& scene, const SceneArgs& args, const std::string& custom) {
    if (custom.empty()) return;
    if (args.given.count("--shading") == 0 && args.given.count("--lighting-model") == 0) {
        scene.shading.model = LightingModel::Custom;
        return;
    }
    // `--custom mine.glsl --shading gouraud` had drawn the built-in Gouraud, the file unread: a
    // wrong "own Gouraud" passed by accident.
    if (scene.shading.model != LightingModel::Custom) {
        throw UsageError(
            "--custom " + valueForMessage(custom) + " is given, but the shading asks for the " +
            std::string(kLightingModelNames[static_cast<std::size_t>(scene.shading.model)]) +
            " lighting model, which does not read it: add --lighting-model custom "
            "(with --evaluate vertex it runs per vertex, Gouraud's way), or leave "
            "out --custom");
    }
}

void addLearnerOptions(CLI::App& app, LearnerShaderFiles& target) {
    app.add_option("--vertex", target.vertex,
                   "your own vertex shader, the chapter's interface (#version 330 core; in vec3 "
                   "aPos at location 0, aNormal at 1; uniforms model, view, projection, "
                   "lightPos, viewPos, lightColor, objectColor, time as declared); with "
                   "--fragment, it draws the lit objects")
        ->type_name("FILE.vert");
    app.add_option("--fragment", target.fragment,
                   "your own fragment shader, with --vertex (one vec4 output)")
        ->type_name("FILE.frag");
}

void addLearnerOptions(CLI::App& app, SceneArgs& args) {
    addLearnerOptions(app, args.learner);
}

std::optional<LearnerProgram> learnerProgramFor(const Scene& scene, bool es) {
    if (!scene.program) return std::nullopt;
    return buildLearnerProgram(*scene.program, es);
}

void refuseLearnerProgram(const Scene& scene, const std::string& command) {
    if (!scene.program) return;
    throw UsageError("the scene's program (" + valueForMessage(scene.program->vertex) + ", " +
                     valueForMessage(scene.program->fragment) + ") is not drawn by " + command +
                     ", which draws phonglab's own programs; render, lab, sweep and animate "
                     "draw it");
}

bool learnerFilesGiven(const LearnerShaderFiles& files) {
    if (files.vertex.empty() && files.fragment.empty()) return false;
    if (files.fragment.empty()) {
        throw UsageError("--vertex is given without --fragment: your program needs both stages");
    }
    if (files.vertex.empty()) {
        throw UsageError("--fragment is given without --vertex: your program needs both stages");
    }
    return true;
}

LearnerProgram buildLearnerProgram(const LearnerShaderFiles& files, bool es) {
    try {
        LearnerProgram p = LearnerProgram::build(files, es);
        for (const std::string& w : p.warnings()) std::cerr << "phonglab: warning: " << w << '\n';
        return p;
    } catch (const InputFileError& e) {
        throw UsageError(std::string(e.what()));
    } catch (const gl::ShaderCompileError& e) {
        throw UsageError(std::string(e.what()));
    }
}

void loadSceneInputs(MeshLibrary& meshes, const Scene& scene) {
    for (const std::string& w : meshes.load(scene)) std::cerr << "phonglab: warning: " << w << '\n';
    // Each map once now (loadMap keeps it for the renderers): a bad one is named before any
    // drawing, with the material and the map it is.
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        const MaterialSpec& m = scene.materials[i];
        for (std::size_t k = 0; k < m.maps.size(); ++k) {
            if (m.maps[k].empty()) continue;
            try {
                (void)loadMap(m.maps[k]);
            } catch (const InputFileError& e) {
                throw UsageError("material " + std::to_string(i) + "'s " +
                                 std::string(kMapSlotNames[k]) + " map (--" +
                                 std::string(kMapSlotNames[k]) + "-map) " + e.what());
            }
        }
    }
}

}  // namespace phonglab
