// `phonglab exercise start EXERCISE FOLDER`: the exercise's starter files (the chapter's
// interface declared, a TODO where the term goes) and a README saying what to write and how to
// check it, into a folder; nothing is overwritten.
#include <filesystem>
#include <iostream>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "image/atomic_file.h"
#include "reference/exercise_check.h"
#include "render/exercise_starters.h"
#include "scene/usage_error.h"
#include "util/utf8.h"

namespace phonglab {

namespace {

// What the learner writes in each exercise's starters (render/exercise_starters).
constexpr const char* kTasks[] = {
    "In the fragment shader, the diffuse term: normalize the normal and the direction from the "
    "fragment to the light, take their dot product, keep it from going below zero with max(), "
    "and multiply by lightColor. The ambient term is done.",
    "In the fragment shader, the diffuse term and the specular term: the direction to the "
    "viewer (viewPos - FragPos), the light's direction reflected about the normal (reflect() "
    "takes the direction from the light: -lightDir), their dot product kept from going below "
    "zero, to the power 32, times 0.5 and lightColor.",
    "In the fragment shader, the diffuse term and Blinn's specular term: the half vector "
    "normalize(lightDir + viewDir), its dot product with the normal (not below zero) to a "
    "power, times the strength and lightColor.",
    "Exercise 3: Phong in view space. In the vertex shader, FragPos, Normal and LightPos in "
    "view space (the view matrix on each; the normal through transpose(inverse(mat3(view * "
    "model)))); in the fragment shader, the diffuse and specular terms with the viewer at the "
    "origin. The image must be the same as in world space.",
    "Exercise 4: Gouraud shading. In the vertex shader, the diffuse and specular terms per "
    "vertex (the chapter's Gouraud uses a specular strength of 1.0); the fragment shader only "
    "multiplies the interpolated colour by objectColor. Then look at the cube: why does the "
    "highlight look wrong?",
    "The Materials chapter: in the fragment shader, the diffuse term (light.diffuse times N.L "
    "kept from going below zero times material.diffuse) and the specular term (light.specular "
    "times the reflected light's dot product with the direction to the viewer, to the power "
    "material.shininess, times material.specular). phonglab sets material from the table "
    "(--material NAME; its shininess the table's times 128) and light with the chapter's "
    "ambient 0.2, diffuse 0.5 and specular 1. The ambient term is done.",
    "The Lighting maps chapter: in the fragment shader, the diffuse term (light.diffuse times "
    "N.L kept from going below zero times the diffuse map's texel, texture(material.diffuse, "
    "TexCoords).rgb) and the specular term (light.specular times spec times the specular map's "
    "texel). phonglab binds the crate's maps to material.diffuse (unit 0) and material.specular "
    "(unit 1), sets material.shininess and light with the chapter's ambient 0.2, diffuse 0.5 "
    "and specular 1. The ambient term is done; the vertex shader passes TexCoords on.",
    "The Lighting maps chapter's exercise 1: invert the specular map in the fragment shader "
    "(vec3(1.0) minus its texel), so that the wood shines and the steel does not. The terms are "
    "done.",
    "The Lighting maps chapter's exercise 2: phonglab binds a specular map in colour "
    "(builtin:crate-specular-colour: copper steel, blue bevels); your lighting-maps shader, "
    "with the specular map's .rgb, gives each channel its own highlight.",
    "The Lighting maps chapter's emission exercise: add the emission map's texel "
    "(texture(material.emission, TexCoords).rgb, bound at unit 2) to the lit colour: the "
    "surface's own light, lit or not. The diffuse and specular maps' terms are done.",
};
static_assert(std::size(kTasks) == kExerciseNames.size());

std::string readmeText(Exercise e, const std::string& vert, const std::string& frag) {
    const auto i = static_cast<std::size_t>(e);
    const std::string name(kExerciseNames[i]);
    return "# Exercise: " + name + "\n\n" + std::string(kExerciseMeanings[i]) +
           ".\n\n## What to write\n\n" + kTasks[i] +
           " Every TODO marks a place.\n\n"
           "## The interface (the chapter's)\n\n"
           "- `#version 330 core`; inputs `aPos` (location 0), `aNormal` (location 1) and "
           "`aTexCoords` (location 2);\n"
           "- uniforms phonglab sets when you declare them: `model`, `view`, `projection` "
           "(mat4), `lightPos`, `viewPos`, `lightColor`, `objectColor` (vec3), `time` (float, "
           "seconds), and the Materials chapter's `material` (`ambient`, `diffuse`, `specular`, "
           "`shininess`) and `light` (`position`, `ambient`, `diffuse`, `specular`); the "
           "Lighting maps chapter's `sampler2D` `material.diffuse`, `material.specular` and "
           "`material.emission`, bound to units 0, 1 and 2;\n"
           "- one `vec4` output. " +
           std::string(
               phonglabSetsUniforms(e)
                   ? "The colours (or maps) and the shininess are phonglab's uniforms: your "
                     "images must be the chapter's at them."
                   : "The strengths and the shininess are constants in your shaders: "
                     "phonglab finds them from your images.") +
           "\n\n"
           "## Check it\n\n"
           "    phonglab check " +
           name + " --vertex " + vert + " --fragment " + frag +
           "\n\n"
           "draws your program on a battery of scenes, holds each image to phonglab's CPU "
           "reference and, when one fails, names the classic mistake or the term that is "
           "wrong. Add `-o out` for your image, the expected one and their difference.\n\n"
           "## Watch it\n\n"
           "    phonglab lab --vertex " +
           vert + " --fragment " + frag + " --exercise " + name +
           "\n\n"
           "draws your program; each save is rebuilt and checked in the panel's Exercise "
           "section (a compile error is shown over the view, the last good image kept).\n";
}

struct ExerciseArgs {
    std::string action;
    std::string exercise;
    std::string folder;
};

int runExerciseStart(const ExerciseArgs& args) {
    if (args.action != "start") {
        throw UsageError("ACTION", args.action, "start (phonglab exercise start EXERCISE FOLDER)");
    }
    const std::optional<Exercise> e = exerciseNamed(args.exercise);
    if (!e) throw UsageError("EXERCISE", args.exercise, exerciseRefusalText(args.exercise));
    const std::filesystem::path folder(args.folder);
    std::error_code ec;
    if (std::filesystem::exists(folder, ec) && !std::filesystem::is_directory(folder, ec)) {
        throw UsageError("FOLDER", args.folder, "a folder (made if missing)");
    }
    const std::string name(kExerciseNames[static_cast<std::size_t>(*e)]);
    const ExerciseStarter s = exerciseStarter(*e);
    const std::string vert = name + ".vert", frag = name + ".frag";
    const std::pair<std::string, std::string> files[] = {{vert, std::string(s.vertex)},
                                                         {frag, std::string(s.fragment)},
                                                         {"README.md", readmeText(*e, vert, frag)}};
    // Nothing is overwritten: a learner's work in the folder stays as it is.
    for (const auto& [file, text] : files) {
        if (std::filesystem::exists(folder / file, ec) ||
            std::filesystem::is_symlink(folder / file, ec)) {
            throw UsageError("FOLDER " + escapeNonUtf8(args.folder) + " already has " + file +
                             "; nothing was written (phonglab never overwrites your files: "
                             "choose another folder, or move it away)");
        }
    }
    const bool made = !std::filesystem::exists(folder, ec);
    std::vector<std::filesystem::path> written;
    try {
        std::filesystem::create_directories(folder);
        for (const auto& [file, text] : files) {
            writeFileAtomically(
                folder / file,
                std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
            written.push_back(folder / file);
        }
    } catch (const std::exception& ex) {
        // All or nothing: the files written so far go, and the folder if it was made here.
        for (const auto& p : written) std::filesystem::remove(p, ec);
        if (made) std::filesystem::remove(folder, ec);
        throw UsageError("FOLDER", args.folder,
                         "a folder phonglab can write (" + std::string(ex.what()) + ")");
    }
    std::cout << "phonglab: wrote " << (folder / vert).string() << ", " << (folder / frag).string()
              << " and " << (folder / "README.md").string() << "\n"
              << "next: cd " << args.folder << " && phonglab lab --vertex " << vert
              << " --fragment " << frag << " --exercise " << name << "\n";
    return 0;
}

}  // namespace

CommandRunner addExerciseCommand(CLI::App& app) {
    auto args = std::make_shared<ExerciseArgs>();
    CLI::App* cmd = app.add_subcommand(
        "exercise",
        "Start one of the chapter's exercises: phonglab exercise start EXERCISE FOLDER writes "
        "starter shaders and a README there (never over existing files)");
    cmd->add_option("ACTION", args->action, "start")->required();
    cmd->add_option("EXERCISE", args->exercise, exerciseListText())->required();
    cmd->add_option("FOLDER", args->folder, "the folder for the files (made if missing)")
        ->required();
    cmd->footer("Exit status: 0 written, 2 bad usage (a file already there: nothing written).");
    return [args] { return runExerciseStart(*args); };
}

}  // namespace phonglab
