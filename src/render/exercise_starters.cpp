// Which embedded files start which exercise.
#include "render/exercise_starters.h"

#include <iterator>
#include <stdexcept>
#include <string>

#include "render/embedded_shaders.h"

namespace phonglab {

namespace {
constexpr const char* kFiles[][2] = {
    {"world.vert", "diffuse.frag"},      {"world.vert", "specular.frag"},
    {"world.vert", "blinn.frag"},        {"view_space.vert", "view_space.frag"},
    {"gouraud.vert", "gouraud.frag"},    {"world.vert", "materials.frag"},
    {"maps.vert", "lighting_maps.frag"}, {"maps.vert", "inverted_specular.frag"},
    {"maps.vert", "lighting_maps.frag"}, {"maps.vert", "emission.frag"}};
static_assert(std::size(kFiles) == kExerciseNames.size());

std::string_view embedded(const char* name) {
    for (const EmbeddedShader& s : embeddedStarters()) {
        if (s.name == name) return s.text;
    }
    throw std::logic_error(std::string("no embedded starter ") + name);
}
}  // namespace

ExerciseStarter exerciseStarter(Exercise e) {
    const auto i = static_cast<std::size_t>(e);
    return {embedded(kFiles[i][0]), embedded(kFiles[i][1])};
}

}  // namespace phonglab
