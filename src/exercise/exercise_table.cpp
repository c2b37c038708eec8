// The exercises, a row each: everything the check, `exercise start`, the lab and the page know of
// one exercise is here and in its starter files (exercises/).
#include "exercise/exercise.h"

#include <stdexcept>
#include <vector>

#include "util/suggest.h"

namespace phonglab {

namespace {

constexpr ExerciseTraits kPhong{};
constexpr ExerciseTraits kDiffuseOnly{.specular = false};
constexpr ExerciseTraits kBlinn{.specularModel = SpecularModel::Blinn};
constexpr ExerciseTraits kViewSpace{.space = LightingSpace::View};
constexpr ExerciseTraits kGouraud{.evaluate = Evaluate::Vertex};
constexpr ExerciseTraits kMaterials{.uniforms = ExerciseUniforms::Materials};
constexpr ExerciseTraits kMaps{.uniforms = ExerciseUniforms::Maps};

constexpr ExerciseTraits kDirectional{.uniforms = ExerciseUniforms::Maps,
                                      .light = LightKind::Directional};
constexpr ExerciseTraits kPointAttenuated{.uniforms = ExerciseUniforms::Maps, .attenuated = true};
constexpr ExerciseTraits kSpotHard{.uniforms = ExerciseUniforms::Maps,
                                   .light = LightKind::Spot,
                                   .attenuated = true,
                                   .hardEdge = true};
constexpr ExerciseTraits kSpotSoft{
    .uniforms = ExerciseUniforms::Maps, .light = LightKind::Spot, .attenuated = true};
constexpr ExerciseTraits kMultipleLights{.uniforms = ExerciseUniforms::Maps,
                                         .light = LightKind::Directional,
                                         .attenuated = true,
                                         .multipleLights = true};
constexpr ExerciseMaps kCrate{"builtin:crate", "builtin:crate-specular", "", ""};

const ExerciseRow kRows[] = {
    {"diffuse",
     "ambient + diffuse",
     "In the fragment shader, the diffuse term: normalize the normal and the direction from the "
     "fragment to the light, take their dot product, keep it from going below zero with max(), "
     "and multiply by lightColor. The ambient term is done.",
     "world.vert",
     "diffuse.frag",
     kDiffuseOnly,
     {},
     {}},
    {"specular",
     "the full Phong of the chapter (ambient + diffuse + specular)",
     "In the fragment shader, the diffuse term and the specular term: the direction to the "
     "viewer (viewPos - FragPos), the light's direction reflected about the normal (reflect() "
     "takes the direction from the light: -lightDir), their dot product kept from going below "
     "zero, to the power 32, times 0.5 and lightColor.",
     "world.vert",
     "specular.frag",
     kPhong,
     {},
     {}},
    {"blinn",
     "Blinn-Phong: the specular term from the half vector",
     "In the fragment shader, the diffuse term and Blinn's specular term: the half vector "
     "normalize(lightDir + viewDir), its dot product with the normal (not below zero) to a "
     "power, times the strength and lightColor.",
     "world.vert",
     "blinn.frag",
     kBlinn,
     {},
     {}},
    {"view-space",
     "exercise 3: Phong in view space",
     "Exercise 3: Phong in view space. In the vertex shader, FragPos, Normal and LightPos in "
     "view space (the view matrix on each; the normal through transpose(inverse(mat3(view * "
     "model)))); in the fragment shader, the diffuse and specular terms with the viewer at the "
     "origin. The image must be the same as in world space.",
     "view_space.vert",
     "view_space.frag",
     kViewSpace,
     {},
     {"light-left-in-world-space"}},
    {"gouraud",
     "exercise 4: the lighting per vertex (Gouraud)",
     "Exercise 4: Gouraud shading. In the vertex shader, the diffuse and specular terms per "
     "vertex (the chapter's Gouraud uses a specular strength of 1.0); the fragment shader only "
     "multiplies the interpolated colour by objectColor. Then look at the cube: why does the "
     "highlight look wrong?",
     "gouraud.vert",
     "gouraud.frag",
     kGouraud,
     {},
     {}},
    {"materials",
     "the Materials chapter: each term the light's colour times the material's (uniform Material "
     "material and Light light, set by phonglab)",
     "The Materials chapter: in the fragment shader, the diffuse term (light.diffuse times N.L "
     "kept from going below zero times material.diffuse) and the specular term (light.specular "
     "times the reflected light's dot product with the direction to the viewer, to the power "
     "material.shininess, times material.specular). phonglab sets material from the table "
     "(--material NAME; its shininess the table's times 128) and light with the chapter's "
     "ambient 0.2, diffuse 0.5 and specular 1. The ambient term is done.",
     "world.vert",
     "materials.frag",
     kMaterials,
     {},
     {"material-terms-swapped", "light-terms-swapped", "shininess-not-times-128"}},
    {"lighting-maps",
     "the Lighting maps chapter: the ambient and diffuse colour from the diffuse map, the specular "
     "from the specular map (sampler2D material.diffuse and material.specular, bound by phonglab)",
     "The Lighting maps chapter: in the fragment shader, the diffuse term (light.diffuse times "
     "N.L kept from going below zero times the diffuse map's texel, texture(material.diffuse, "
     "TexCoords).rgb) and the specular term (light.specular times spec times the specular map's "
     "texel). phonglab binds the crate's maps to material.diffuse (unit 0) and material.specular "
     "(unit 1), sets material.shininess and light with the chapter's ambient 0.2, diffuse 0.5 "
     "and specular 1. The ambient term is done; the vertex shader passes TexCoords on.",
     "maps.vert",
     "lighting_maps.frag",
     kMaps,
     kCrate,
     {"maps-swapped", "specular-map-unused"}},
    {"inverted-specular",
     "the Lighting maps chapter's exercise 1: the specular map inverted (1.0 - its texel), so the "
     "wood shines and the steel does not",
     "The Lighting maps chapter's exercise 1: invert the specular map in the fragment shader "
     "(vec3(1.0) minus its texel), so that the wood shines and the steel does not. The terms are "
     "done.",
     "maps.vert",
     "inverted_specular.frag",
     kMaps,
     {"builtin:crate", "builtin:crate-specular", "", "builtin:crate-specular-inverted"},
     {"maps-swapped", "specular-map-unused", "specular-map-not-inverted"}},
    {"coloured-specular",
     "the Lighting maps chapter's exercise 2: a specular map in colour (copper steel, blue "
     "bevels), each channel used",
     "The Lighting maps chapter's exercise 2: phonglab binds a specular map in colour "
     "(builtin:crate-specular-colour: copper steel, blue bevels); your lighting-maps shader, "
     "with the specular map's .rgb, gives each channel its own highlight.",
     "maps.vert",
     "lighting_maps.frag",
     kMaps,
     {"builtin:crate", "builtin:crate-specular-colour", "", ""},
     {"maps-swapped", "specular-map-unused", "specular-map-one-channel"}},
    {"emission",
     "the Lighting maps chapter's emission map added to the lit colour (sampler2D "
     "material.emission too)",
     "The Lighting maps chapter's emission exercise: add the emission map's texel "
     "(texture(material.emission, TexCoords).rgb, bound at unit 2) to the lit colour: the "
     "surface's own light, lit or not. The diffuse and specular maps' terms are done.",
     "maps.vert",
     "emission.frag",
     kMaps,
     {"builtin:crate", "builtin:crate-specular", "builtin:crate-emission", ""},
     {"maps-swapped", "specular-map-unused", "emission-not-added"}},
    {"light-casters-directional",
     "Light casters: a directional light (struct Light's direction, the same at every fragment), "
     "with the crate's maps",
     "Light casters, a directional light: in the fragment shader, the direction to the light "
     "from light.direction (the direction the light shines in: negate it, normalize it), then "
     "the diffuse and specular terms as in Lighting maps. phonglab sets light.direction (the "
     "chapter's (-0.2, -1, -0.3) in its first scene), the light's ambient 0.2, diffuse 0.5 and "
     "specular 1, and binds the crate's maps. The ambient term is done.",
     "maps.vert",
     "light_casters_directional.frag",
     kDirectional,
     kCrate,
     {"direction-not-negated", "maps-swapped", "specular-map-unused"}},
    {"light-casters-point",
     "Light casters: a point light that fades with distance (light.constant, .linear and "
     ".quadratic), with the crate's maps",
     "Light casters, a point light: in the fragment shader, the distance from the fragment to "
     "light.position, the attenuation 1.0 / (light.constant + light.linear * distance + "
     "light.quadratic * (distance * distance)), and each of the three terms times it. phonglab "
     "sets the chapter's constant 1, linear 0.09 and quadratic 0.032, the light's ambient 0.2, "
     "diffuse 0.5 and specular 1, and binds the crate's maps. The terms are done.",
     "maps.vert",
     "light_casters_point.frag",
     kPointAttenuated,
     kCrate,
     {"attenuation-missing", "attenuation-not-squared", "ambient-not-attenuated",
      "attenuation-off-diffuse", "attenuation-off-specular", "maps-swapped",
      "specular-map-unused"}},
    {"light-casters-spot",
     "Light casters: the flashlight, a spot light at the camera lighting only inside its "
     "cut-off (light.cutOff), with the crate's maps",
     "Light casters, a spot light: in the fragment shader, theta (the cosine of the angle "
     "between lightDir and the spot's direction: dot(lightDir, normalize(-light.direction))); "
     "where theta > light.cutOff, the lighting of the point light (the diffuse and specular "
     "terms attenuated, the ambient not), else the ambient alone (light.ambient times the "
     "diffuse map's texel). phonglab puts the light at the camera, shining where it looks, with "
     "the chapter's cut-off (the cosine of 12.5 degrees), ambient 0.1, diffuse 0.8, specular 1 "
     "and attenuation 1, 0.09, 0.032. The lighting is done: cut it at the cone.",
     "maps.vert",
     "light_casters_spot.frag",
     kSpotHard,
     kCrate,
     {"spot-direction-not-negated", "cutoff-wrong-sign", "cutoff-as-angle", "attenuation-missing",
      "attenuation-not-squared", "maps-swapped"}},
    {"light-casters-spot-soft",
     "Light casters: the flashlight, a spot light at the camera with a soft edge (light.cutOff "
     "and light.outerCutOff), attenuated, with the crate's maps",
     "Light casters, a spot light with a soft edge: in the fragment shader, theta (the cosine "
     "of the angle between lightDir and the spot's direction: dot(lightDir, "
     "normalize(-light.direction))), epsilon = light.cutOff - light.outerCutOff, the intensity "
     "clamp((theta - light.outerCutOff) / epsilon, 0.0, 1.0), and the diffuse and specular "
     "terms times it. phonglab puts the light at the camera, shining where it looks, with the "
     "chapter's cut-offs (the cosines of 12.5 and 17.5 degrees), ambient 0.1, diffuse 0.8, "
     "specular 1 and attenuation 1, 0.09, 0.032. The terms and the attenuation are done.",
     "maps.vert",
     "light_casters_spot_soft.frag",
     kSpotSoft,
     kCrate,
     {"spot-direction-not-negated", "epsilon-swapped", "intensity-off-diffuse",
      "intensity-off-specular", "attenuation-missing", "attenuation-not-squared",
      "ambient-not-attenuated", "maps-swapped"}},
    {"multiple-lights",
     "Multiple lights: a directional light, four point lights and the flashlight, each a "
     "struct of its own (dirLight, pointLights[4], spotLight), summed through helper functions",
     "Multiple lights: in the fragment shader, CalcPointLight (a point light's three terms, "
     "attenuated) and CalcSpotLight (the flashlight's, attenuated and times the cone's "
     "intensity, its ambient too), then main's sum: the directional light, each of the "
     "NR_POINT_LIGHTS point lights in a loop, the spot light. phonglab sets dirLight (the "
     "chapter's 0.05, 0.4, 0.5), pointLights[0..3] (0.05, 0.8, 1, attenuation 1, 0.09, 0.032), "
     "spotLight at the camera (0, 1, 1, cut-offs 12.5 and 15 degrees) and binds the crate's "
     "maps. CalcDirLight is done.",
     "maps.vert",
     "multiple_lights.frag",
     kMultipleLights,
     kCrate,
     {"point-light-left-out", "spot-light-left-out", "spot-ambient-not-coned",
      "direction-not-negated", "spot-direction-not-negated", "attenuation-not-squared"}},
};

}  // namespace

std::span<const ExerciseRow> exerciseRows() {
    return kRows;
}

std::optional<Exercise> exerciseNamed(std::string_view name) {
    for (std::size_t i = 0; i < std::size(kRows); ++i) {
        if (kRows[i].name == name) return Exercise(i);
    }
    return std::nullopt;
}

Exercise exercise(std::string_view name) {
    if (const auto e = exerciseNamed(name)) return *e;
    throw std::logic_error("no exercise " + std::string(name));
}

std::optional<Exercise> exerciseWith(const ExerciseTraits& traits) {
    for (std::size_t i = 0; i < std::size(kRows); ++i) {
        if (kRows[i].traits == traits) return Exercise(i);
    }
    return std::nullopt;
}

std::string exerciseListText() {
    std::string s;
    for (const ExerciseRow& r : kRows) {
        s += (s.empty() ? "" : ", ") + std::string(r.name) + " (" + std::string(r.meaning) + ")";
    }
    return s;
}

std::string exerciseRefusalText(const std::string& given) {
    std::vector<std::string> names;
    for (const ExerciseRow& r : kRows) names.emplace_back(r.name);
    return "one of " + exerciseListText() + didYouMean(given, names);
}

}  // namespace phonglab
