// Presets: named starting values for the chapter's scene. The seed's (the chapter text's
// strengths with a specular guard, phonglab's camera: the defaults) and LearnOpenGL's published
// code (ambient 0.1, no guard, its camera at (0, 0, 3)), so a learner comparing with that code
// sees the same image.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "scene/scene.h"

namespace phonglab {

struct Preset {
    std::string_view name;
    std::string_view meaning;
};
inline constexpr std::array<Preset, 2> kPresets = {{
    {"seed", "the seed's defaults: ambient 0.5, a specular guard, phonglab's camera"},
    {"learnopengl",
     "LearnOpenGL's published code: ambient 0.1, no guard, the camera at (0, 0, 3) looking at "
     "the origin"},
}};

std::optional<std::size_t> presetNamed(std::string_view name);
// "seed (...) or learnopengl (...)": what --preset accepts.
std::string presetList();

// Material 0's strengths, the guard and the camera as the preset has them; the rest is kept.
void applyPreset(Scene& scene, std::size_t preset);

}  // namespace phonglab
