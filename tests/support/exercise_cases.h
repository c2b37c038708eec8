// Every exercise's solution and the slip files the check names, in one table: the command line's
// tests and the page's hold both faces to the same verdicts with them.
#pragma once

#include <filesystem>
#include <vector>

namespace phonglab::test {

inline const std::filesystem::path kExerciseData =
    std::filesystem::path(PHONGLAB_SOURCE_DIR) / "tests/data/exercises";
inline const std::filesystem::path kExerciseStarters =
    std::filesystem::path(PHONGLAB_SOURCE_DIR) / "exercises";
inline const std::filesystem::path kMapsVertex = kExerciseStarters / "maps.vert";

struct ExerciseFiles {
    const char* name;  // the case's
    const char* exercise;
    std::filesystem::path vert, frag;
    // What the diagnosis must say; null: the files are a solution, which passes; "": a wrong
    // program, which fails, named or not.
    const char* named;
};

// A solution of every exercise.
inline const std::vector<ExerciseFiles>& exerciseSolutions() {
    const auto& d = kExerciseData;
    static const std::vector<ExerciseFiles> c = {
        {"diffuse", "diffuse", d / "phong.vert", d / "diffuse.frag", nullptr},
        {"specular", "specular", d / "phong.vert", d / "phong.frag", nullptr},
        {"blinn", "blinn", d / "phong.vert", d / "blinn.frag", nullptr},
        {"view_space", "view-space", d / "view_space.vert", d / "view_space.frag", nullptr},
        {"gouraud", "gouraud", d / "gouraud.vert", d / "gouraud.frag", nullptr},
        {"materials", "materials", d / "phong.vert", d / "materials.frag", nullptr},
        {"lighting_maps", "lighting-maps", kMapsVertex, d / "lighting_maps.frag", nullptr},
        {"inverted_specular", "inverted-specular", kMapsVertex, d / "inverted_specular.frag",
         nullptr},
        {"coloured_specular", "coloured-specular", kMapsVertex, d / "lighting_maps.frag", nullptr},
        {"emission", "emission", kMapsVertex, d / "emission.frag", nullptr},
        {"directional", "light-casters-directional", kMapsVertex,
         d / "light_casters_directional.frag", nullptr},
        {"point", "light-casters-point", kMapsVertex, d / "light_casters_point.frag", nullptr},
        {"spot", "light-casters-spot", kMapsVertex, d / "light_casters_spot.frag", nullptr},
        {"spot_soft", "light-casters-spot-soft", kMapsVertex, d / "light_casters_spot_soft.frag",
         nullptr},
        {"multiple_lights", "multiple-lights", kMapsVertex, d / "multiple_lights.frag", nullptr},
        {"multiple_lights_other_order", "multiple-lights", kMapsVertex,
         d / "multiple_lights_other_order.frag", nullptr},
    };
    return c;
}

// The slips the check names, each file failing with its slip named.
inline const std::vector<ExerciseFiles>& exerciseSlips() {
    const auto& d = kExerciseData;
    const auto& s = kExerciseStarters;
    const auto& v = kMapsVertex;
    static const std::vector<ExerciseFiles> c = {
        // Exercise 3's usual slip: the light left in world space while the surface moved to
        // view space (the starter has no viewPos: the viewer is the origin).
        {"view_space_light_world", "view-space", d / "view_space_light_world.vert",
         d / "view_space.frag", "light-left-in-world-space"},
        {"materials_swapped", "materials", d / "phong.vert", d / "materials_swapped.frag",
         "material-terms-swapped"},
        {"materials_light_swapped", "materials", d / "phong.vert",
         d / "materials_light_swapped.frag", "light-terms-swapped"},
        {"materials_shininess", "materials", d / "phong.vert", d / "materials_shininess.frag",
         "shininess-not-times-128"},
        {"swapped", "lighting-maps", v, d / "lighting_maps_swapped.frag", "maps-swapped"},
        {"no_specular_map", "lighting-maps", v, d / "lighting_maps_no_specular_map.frag",
         "specular-map-unused"},
        {"emission_not_added", "emission", v, d / "emission_not_added.frag", "emission-not-added"},
        {"not_inverted", "inverted-specular", v, d / "lighting_maps.frag",
         "specular-map-not-inverted"},
        {"inverted_starter", "inverted-specular", v, s / "inverted_specular.frag",
         "specular-map-not-inverted"},
        {"one_channel", "coloured-specular", v, d / "lighting_maps_red.frag",
         "specular-map-one-channel"},
        // The lighting-maps shader has no emission: the emission exercise says so.
        {"no_emission", "emission", v, d / "lighting_maps.frag", "emission-not-added"},
        {"emission_starter", "emission", v, s / "emission.frag", "emission-not-added"},
        {"maps_starter", "lighting-maps", v, s / "lighting_maps.frag",
         "no diffuse or specular term"},
        // Light casters' sun: its direction used unnegated is named; the starter's TODOs
        // found; the point light's code (light.position, which a directional light has not)
        // fails.
        {"direction_not_negated", "light-casters-directional", v,
         d / "light_casters_directional_not_negated.frag", "direction-not-negated"},
        {"directional_starter", "light-casters-directional", v,
         s / "light_casters_directional.frag", "no diffuse or specular term"},
        {"point_light_code", "light-casters-directional", v, d / "lighting_maps.frag", ""},
        // Light casters' point light: the distance not squared named; the starter (its
        // attenuation 1) found without any; the ambient left unattenuated named (its line is
        // line_analysis_test's); the sun's code (no position, no falloff) fails.
        {"not_squared", "light-casters-point", v, d / "light_casters_point_not_squared.frag",
         "attenuation-not-squared"},
        {"diffuse_unattenuated", "light-casters-point", v,
         d / "light_casters_point_diffuse_unattenuated.frag", "attenuation-off-diffuse"},
        {"point_starter", "light-casters-point", v, s / "light_casters_point.frag",
         "attenuation-missing"},
        {"ambient_unattenuated", "light-casters-point", v,
         d / "light_casters_point_ambient_unattenuated.frag", "ambient-not-attenuated"},
        {"sun_code", "light-casters-point", v, d / "light_casters_directional.frag", ""},
        // The hard-edged flashlight (5.3): its ambient attenuated fails, its starter (theta 1:
        // every fragment inside) fails, 5.4's soft edge fails; the cut-off's sign and an angle
        // for its cosine are named.
        {"hard_spot_ambient_attenuated", "light-casters-spot", v,
         d / "light_casters_spot_ambient_attenuated.frag", ""},
        {"hard_spot_starter", "light-casters-spot", v, s / "light_casters_spot.frag", ""},
        {"hard_spot_soft_code", "light-casters-spot", v, d / "light_casters_spot_soft.frag", ""},
        {"hard_spot_wrong_sign", "light-casters-spot", v, d / "light_casters_spot_wrong_sign.frag",
         "cutoff-wrong-sign"},
        {"hard_spot_angle", "light-casters-spot", v, d / "light_casters_spot_angle.frag",
         "cutoff-as-angle"},
        // The soft flashlight (5.4): theta from the unnegated direction, inner and outer
        // swapped and the specular left out of the cone named; the starter (no cone), an
        // unclamped intensity and the point light's code fail.
        {"epsilon_swapped", "light-casters-spot-soft", v,
         d / "light_casters_spot_soft_epsilon_swapped.frag", "epsilon-swapped"},
        {"specular_unconed", "light-casters-spot-soft", v,
         d / "light_casters_spot_soft_specular_unconed.frag", "intensity-off-specular"},
        {"spot_unnegated", "light-casters-spot-soft", v,
         d / "light_casters_spot_soft_unnegated.frag", "spot-direction-not-negated"},
        {"spot_starter", "light-casters-spot-soft", v, s / "light_casters_spot_soft.frag", ""},
        {"spot_unclamped", "light-casters-spot-soft", v,
         d / "light_casters_spot_soft_unclamped.frag", ""},
        {"spot_point_code", "light-casters-spot-soft", v, d / "light_casters_point.frag", ""},
        // Multiple lights: the loop a light short, the flashlight never added and its ambient
        // not coned are named; the starter (the sun alone) fails; 5.4's one flashlight fails.
        {"loop_short", "multiple-lights", v, d / "multiple_lights_loop_short.frag",
         "point-light-left-out"},
        {"no_spot", "multiple-lights", v, d / "multiple_lights_no_spot.frag",
         "spot-light-left-out"},
        {"spot_ambient_not_coned", "multiple-lights", v, d / "multiple_lights_spot_ambient.frag",
         "spot-ambient-not-coned"},
        {"multiple_starter", "multiple-lights", v, s / "multiple_lights.frag", ""},
        {"multiple_one_spot", "multiple-lights", v, d / "light_casters_spot_soft.frag", ""},
        // The Materials chapter's shader has colours where the maps are: not this exercise.
        {"materials_colours", "lighting-maps", d / "phong.vert", d / "materials.frag", ""},
    };
    return c;
}

}  // namespace phonglab::test
