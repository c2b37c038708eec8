// Grading the learner's own chapter code: the exercises, a battery of scenes each, the learner's
// constants found from their images, every image held to the reference, and when one fails the
// classic mistake or the term that is wrong named. No GL here: the caller draws the learner's
// images (cli/check_command.cpp) and this holds them to the CPU reference.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "image/image.h"
#include "lighting/mistake.h"
#include "scene/scene.h"

namespace phonglab {

// The chapter's programming exercises.
// Materials is the next chapter's: its shader reads `uniform Material material;` and `uniform
// Light light;`, which phonglab sets (a table material, the chapter's light terms), so it has
// no constants of the learner's: the images must be the chapter's at those values.
// LightingMaps and Emission are the Lighting maps chapter's: the material's diffuse and specular
// (and emission) maps are sampler2Ds at the units phonglab binds, the light's terms as Materials.
// InvertedSpecular and ColouredSpecular are its exercises 1 and 2: phonglab binds the crate's
// specular map and the learner inverts it, or binds a coloured one the shader must use whole.
enum class Exercise {
    Diffuse,
    Specular,
    Blinn,
    ViewSpace,
    Gouraud,
    Materials,
    LightingMaps,
    InvertedSpecular,
    ColouredSpecular,
    Emission
};
inline constexpr std::array<std::string_view, 10> kExerciseNames = {
    "diffuse",           "specular",  "blinn",         "view-space",
    "gouraud",           "materials", "lighting-maps", "inverted-specular",
    "coloured-specular", "emission"};
inline constexpr std::array<std::string_view, 10> kExerciseMeanings = {
    "ambient + diffuse",
    "the full Phong of the chapter (ambient + diffuse + specular)",
    "Blinn-Phong: the specular term from the half vector",
    "exercise 3: Phong in view space",
    "exercise 4: the lighting per vertex (Gouraud)",
    "the Materials chapter: each term the light's colour times the material's (uniform Material "
    "material and Light light, set by phonglab)",
    "the Lighting maps chapter: the ambient and diffuse colour from the diffuse map, the specular "
    "from the specular map (sampler2D material.diffuse and material.specular, bound by phonglab)",
    "the Lighting maps chapter's exercise 1: the specular map inverted (1.0 - its texel), so the "
    "wood shines and the steel does not",
    "the Lighting maps chapter's exercise 2: a specular map in colour (copper steel, blue "
    "bevels), each channel used",
    "the Lighting maps chapter's emission map added to the lit colour (sampler2D "
    "material.emission too)"};
// The exercises whose every uniform phonglab sets (Materials and Lighting maps): the images are
// held to the reference at those values, and what is found of them are scales (1: as set).
// The Lighting maps exercises, whose battery and uniforms have maps.
constexpr bool usesMaps(Exercise e) {
    return e == Exercise::LightingMaps || e == Exercise::InvertedSpecular ||
           e == Exercise::ColouredSpecular || e == Exercise::Emission;
}
constexpr bool phonglabSetsUniforms(Exercise e) {
    return e == Exercise::Materials || usesMaps(e);
}
std::optional<Exercise> exerciseNamed(std::string_view name);
// "diffuse (ambient + diffuse), specular (...), ...": what a flag naming one accepts.
std::string exerciseListText();
// "one of diffuse (...), ... (did you mean specular?)": for a name that is none of them.
std::string exerciseRefusalText(const std::string& given);

// One scene of an exercise's battery: its flags say it (the `phonglab render` line of it).
struct BatteryScene {
    std::string name;
    std::vector<std::string> flags;  // scene flags, the exercise's shading included
    Scene scene;                     // sceneFromArgs(flags)
};
// At least 12 scenes (cube and sphere; rotations, non-uniform scales, translations;
// several cameras; lights in front, beside and behind faces, grazing) at 320x240, each of the eight
// mistakes visible in at least three of them (for the exercises that have the terms it breaks).
std::vector<BatteryScene> exerciseBattery(Exercise e);

// The learner's constants: the strengths, the exponent and whether highlights are kept off faces
// turned away from the light (the guard; the chapter has none). For the materials exercise,
// what the images have of phonglab's uniforms: each term's scale (1: material.ambient as set)
// and the exponent's (1: material.shininess as set), which must all be 1.
struct LearnerConstants {
    float ambient = 0.1f;
    float diffuse = 1.0f;
    float specular = 0.5f;
    float shininess = 32.0f;
    bool specularGuard = false;
    friend bool operator==(const LearnerConstants&, const LearnerConstants&) = default;
};
// The exercises whose uniforms phonglab sets (Materials, Lighting maps): each strength as it is
// set, 1 (the colours carry the strengths), the shininess as set, no guard.
inline constexpr LearnerConstants kConstantsAsSet{1.0f, 1.0f, 1.0f, 1.0f, false};
// "ambient 0.1, diffuse 1, specular 0.5, shininess 32, no guard" (only the exercise's terms).
std::string constantsText(Exercise e, const LearnerConstants& c);

struct SceneVerdict {
    std::string name;
    bool passed = false;
    int max = 0;        // the lit object's largest difference, 1/255 steps
    double mean = 0.0;  // its mean, 1/255 steps per channel
    int worstX = -1, worstY = -1;
};

enum class TermVerdict { Ok, Wrong };
struct Diagnosis {
    std::optional<Mistake> mistake;  // the named mistake every failing scene matches
    TermVerdict ambient = TermVerdict::Ok, diffuse = TermVerdict::Ok, specular = TermVerdict::Ok;
    std::string pixelScene;  // the worst pixel
    int x = -1, y = -1;
    Rgba8 yours, expected;
    std::string ledger;   // the expected pixel's figures, as a line
    std::string message;  // the diagnosis in words
};

struct CheckReport {
    Exercise exercise = Exercise::Specular;
    bool passed = false;
    LearnerConstants found;
    bool fixedConstants = false;  // given with --strengths, not found
    std::vector<SceneVerdict> scenes;
    std::optional<Diagnosis> diagnosis;
    std::vector<std::string> hints;  // said as hints, not verdicts
    // Terms the exercise asks for that the images do not have (found at strength 0): an image
    // of the ambient term alone matches the reference at "diffuse 0", yet the exercise is the
    // diffuse term.
    std::vector<std::string> missingTerms;
    std::vector<Image> expected;  // each scene's reference image at the found constants
};

// What the learner's program source says, for the hints.
struct LearnerSource {
    std::string vertex;
    std::string fragment;
};

// Holds the learner's images (one per battery scene, in its order) to the reference. `fixed`:
// the constants a teacher grades with (--strengths); otherwise they are found from the images.
// `coarseWeights`: the images are a sampler's with coarser filter weights than llvmpipe's (a
// browser's SwiftShader), so a map's sharp texel edges are left out (compareWithReference's);
// only the maps exercises have them, and those are graded at the uniforms phonglab sets.
CheckReport gradeExercise(Exercise e, const std::vector<BatteryScene>& battery,
                          const std::vector<Image>& yours,
                          const std::optional<LearnerConstants>& fixed, const LearnerSource& source,
                          bool coarseWeights = false);

// The found constants alone (least squares over the reference's terms where nothing clips, the
// shininess by a search, the guard whichever fits), with `mistake` in the reference.
LearnerConstants findConstants(Exercise e, const std::vector<BatteryScene>& battery,
                               const std::vector<Image>& yours, Mistake mistake = Mistake::None);

// "passed: 16 of 16 scenes within the thresholds (max 3/255, mean 0.5/255)"
std::string verdictText(const CheckReport& r);
// "at (212, 97) of 'sphere': yours (255, 130, 80), expected ... = (...)": the worst pixel's
// line; empty when the diagnosis has no pixel.
std::string pixelText(const Diagnosis& d);

// The battery scene as the reference draws it for the exercise at those constants.
Scene expectedScene(Exercise e, const BatteryScene& b, const LearnerConstants& c,
                    Mistake mistake = Mistake::None);

}  // namespace phonglab
