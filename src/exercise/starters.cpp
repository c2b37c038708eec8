// The starters, found among the embedded files by the row's names, and their README.
#include "exercise/starters.h"

#include <stdexcept>

#include "render/embedded_shaders.h"

namespace phonglab {

namespace {

std::string_view embedded(std::string_view name) {
    for (const EmbeddedShader& s : embeddedStarters()) {
        if (s.name == name) return s.text;
    }
    throw std::logic_error("no embedded starter " + std::string(name));
}

}  // namespace

ExerciseStarter exerciseStarter(Exercise e) {
    return {embedded(e->vertexStarter), embedded(e->fragmentStarter)};
}

std::string starterReadme(Exercise e, const std::string& vert, const std::string& frag) {
    const std::string name = e.name();
    return "# Exercise: " + name + "\n\n" + std::string(e->meaning) + ".\n\n## What to write\n\n" +
           std::string(e->task) +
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
               e->traits.setsUniforms()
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

}  // namespace phonglab
