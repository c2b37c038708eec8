// The presets' values.
#include "scene/preset.h"

namespace phonglab {

std::optional<std::size_t> presetNamed(std::string_view name) {
    for (std::size_t i = 0; i < kPresets.size(); ++i) {
        if (kPresets[i].name == name) return i;
    }
    return std::nullopt;
}

std::string presetList() {
    std::string s;
    for (std::size_t i = 0; i < kPresets.size(); ++i) {
        s += (i == 0                     ? ""
              : i + 1 == kPresets.size() ? " or "
                                         : ", ") +
             std::string(kPresets[i].name) + " (" + std::string(kPresets[i].meaning) + ")";
    }
    return s;
}

void applyPreset(Scene& scene, std::size_t preset) {
    const Scene defaults;
    MaterialSpec& m = scene.materials.at(0);
    const MaterialSpec& d = defaults.materials.at(0);
    m.ambient = d.ambient;
    m.diffuse = d.diffuse;
    m.specular = d.specular;
    m.shininess = d.shininess;
    // The chapter's terms are strengths: a colour of a term's own would hide them.
    m.ambientColor = d.ambientColor;
    m.diffuseColor = d.diffuseColor;
    m.specularColor = d.specularColor;
    scene.shading.specularGuard = defaults.shading.specularGuard;
    scene.camera = defaults.camera;
    if (kPresets.at(preset).name == "learnopengl") {
        // LearnOpenGL's basic_lighting_specular.fs and its main loop's camera.
        m.ambient = 0.1f;
        scene.shading.specularGuard = false;
        scene.camera.position = {0.0f, 0.0f, 3.0f};
        scene.camera.target = {0.0f, 0.0f, 0.0f};
    }
}

}  // namespace phonglab
