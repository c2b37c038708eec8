// An exercise of the check: one row of kExercises (exercise_table.cpp) says all there is of it,
// its name, what it asks, its starters, its traits and what phonglab binds; the grader reads
// nothing else of one exercise.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "lighting/light_terms.h"
#include "lighting/shading.h"

namespace phonglab {

// Whose constants the images are graded at. Constants: the learner's own strengths and
// shininess (the Basic Lighting exercises), found from the images. Materials: phonglab sets
// `uniform Material material;` and `uniform Light light;` (a table material, the chapter's light
// terms). Maps: the Lighting maps chapter's, the material's diffuse, specular (and emission) maps
// as sampler2Ds at the units phonglab binds, the light as Materials.
enum class ExerciseUniforms { Constants, Materials, Maps };

// How the reference shades the exercise's scenes.
struct ExerciseTraits {
    Evaluate evaluate = Evaluate::Fragment;  // Vertex: Gouraud
    bool specular = true;                    // false: ambient and diffuse only
    SpecularModel specularModel = SpecularModel::Phong;
    LightingSpace space = LightingSpace::World;
    ExerciseUniforms uniforms = ExerciseUniforms::Constants;
    // The light caster the battery's light is (Light casters: a directional light).
    LightKind light = LightKind::Point;
    // The battery's light fades with distance, as Light casters' point light: 1 / (1 + 0.09 d +
    // 0.032 d^2), each term times it.
    bool attenuated = false;
    // The flashlight of Light casters' 5.3: a hard edge (lit where theta > cutOff) and the
    // ambient neither attenuated nor cut by the cone; else 5.4's soft edge.
    bool hardEdge = false;
    // Multiple lights: the chapter's six, a directional light, four point lights and the
    // flashlight (its ambient times the cone's intensity), each a struct of its own.
    bool multipleLights = false;

    // The images are held to the reference at the uniforms as phonglab sets them; what is
    // found of them are scales (1: as set).
    constexpr bool setsUniforms() const { return uniforms != ExerciseUniforms::Constants; }
    constexpr bool usesMaps() const { return uniforms == ExerciseUniforms::Maps; }
    friend constexpr bool operator==(const ExerciseTraits&, const ExerciseTraits&) = default;
};

// The maps phonglab binds for a Maps exercise (built-in names; empty: none), and what the
// reference reads in place of the specular map when the exercise changes it (exercise 1 inverts
// it: the reference reads the inverted map).
struct ExerciseMaps {
    std::string_view diffuse, specular, emission;
    std::string_view expectedSpecular;  // empty: the specular map as bound
};

struct ExerciseRow {
    std::string_view name;     // `phonglab check NAME`
    std::string_view meaning;  // what it asks, in a few words
    std::string_view task;     // what the learner writes (the README `exercise start` writes)
    std::string_view vertexStarter, fragmentStarter;  // files of exercises/ (embedded)
    ExerciseTraits traits;
    ExerciseMaps maps;
    // The chapter's slips it tries when its images fail, in this order (exercise/slips.h's
    // names); empty entries end the list.
    std::array<std::string_view, 8> slips{};
};

// The rows, in the order `check --help` and the panels list them.
std::span<const ExerciseRow> exerciseRows();

// One exercise: a row of exerciseRows(), by its place.
class Exercise {
  public:
    constexpr Exercise() = default;  // the first row
    constexpr explicit Exercise(std::size_t index) : index_(index) {}
    std::size_t index() const { return index_; }
    const ExerciseRow& row() const { return exerciseRows()[index_]; }
    const ExerciseRow* operator->() const { return &row(); }
    std::string name() const { return std::string(row().name); }
    friend constexpr bool operator==(Exercise, Exercise) = default;

  private:
    std::size_t index_ = 0;
};

std::optional<Exercise> exerciseNamed(std::string_view name);
// The exercise of that name, which must be one (the code's own names; a learner's are checked
// with exerciseNamed).
Exercise exercise(std::string_view name);
// The first exercise with these traits (the per-fragment lighting a Gouraud program is told it
// has); none when no row has them.
std::optional<Exercise> exerciseWith(const ExerciseTraits& traits);
// "diffuse (ambient + diffuse), specular (...), ...": what a flag naming one accepts.
std::string exerciseListText();
// "one of diffuse (...), ... (did you mean specular?)": for a name that is none of them.
std::string exerciseRefusalText(const std::string& given);

}  // namespace phonglab
