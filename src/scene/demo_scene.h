// Demo scenes: one built-in scene for each switch that changes nothing in the default view (the
// specular guard, the normal matrix, Gouraud), set up so that the switch shows at once, and the
// later chapters' own scenes (Materials, Lighting maps, Light casters, Multiple lights).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "scene/scene.h"

namespace phonglab {

// `--scene demo:NAME` names a demo instead of a file.
inline constexpr std::string_view kDemoPrefix = "demo:";

struct DemoSceneInfo {
    std::string_view name;
    std::string_view shows;   // what the learner sees, in a line
    std::string_view hidden;  // why its switch changes nothing in many views
    std::string_view keys;    // the lab's keys that show it: "Press KEYS to see it."
};
inline constexpr std::array<DemoSceneInfo, 10> kDemoScenes = {{
    {"guard",
     "the specular guard: a plane lit from behind and below at a grazing angle, seen towards the "
     "reflection; without the guard its unlit side gets a highlight",
     "it only removes highlights where N.L <= 0 (a face turned from the light but towards a "
     "reflection)",
     "G"},
    {"normal-matrix",
     "the normal matrix: a squashed, tilted sphere; through mat3(model) its normals tilt, and the "
     "shading and the highlight move",
     "a cube's faces keep their normals under mat3(model) (each is along an axis)", "N"},
    {"gouraud",
     "Gouraud against Phong: the cube's front face with the highlight at its corner, and a coarse "
     "sphere, edges on; per vertex, the corner's highlight runs along the diagonal and the "
     "sphere's becomes a star",
     "a highlight inside a face, where no vertex is, is never seen per vertex",
     "2 (Gouraud) and 1 (Phong)"},
    {"materials",
     "the Materials chapter's scene: the light's colour changing over time (its diffuse half "
     "of it, its ambient a fifth of that, its specular white), the light cube in its colour; "
     "play runs the clock",
     "the light keeps its one colour without the animation",
     "P (play: the light's colour runs, the light stays)"},
    {"lighting-maps",
     "the Lighting maps chapter's crate: its diffuse map (wood and steel) as the ambient and "
     "diffuse colour, its specular map (the steel bright, the wood almost black) as the specular "
     "colour, so only the steel frame shines",
     "without maps every texel is the one material colour",
     "T (the term views: uv, diffuse-map, specular-map)"},
    {"light-casters-directional",
     "Light casters' sun (5.1): the chapter's ten crates lit by a directional light shining "
     "along (-0.2, -1, -0.3), the same direction at every crate, near or far",
     "one crate in front of a light shows little of what a light at no distance does",
     "W, A, S and D (fly among the crates: each is lit alike)"},
    {"light-casters-point",
     "Light casters' point light (5.2): the ten crates lit from (1.2, 1, 2), fading with "
     "distance as 1 / (1 + 0.09 d + 0.032 d^2), so the far crates are dim",
     "one crate near its light shows little of the falloff",
     "W, A, S and D (fly away from the light and back)"},
    {"light-casters-spot",
     "Light casters' flashlight (5.3): a spot light at the camera, shining where it looks, "
     "lighting only inside 12.5 degrees, the ambient alone outside it; it follows the camera",
     "a spot light left in one place lights one patch",
     "W, A, S and D, or a drag (the flashlight follows the camera)"},
    {"light-casters-spot-soft",
     "Light casters' flashlight with a soft edge (5.4): full light inside 12.5 degrees, none "
     "outside 17.5, smooth between; the ambient attenuated; it follows the camera",
     "a hard edge and a soft one differ only at the cone's rim",
     "W, A, S and D, or a drag (the flashlight follows the camera)"},
    {"multiple-lights",
     "Multiple lights (6): the ten crates under the sun, four point lights (their cubes drawn) "
     "and the flashlight, each light's colour added to the sum",
     "one light at a time shows nothing of the sum",
     "W, A, S and D, or a drag (the flashlight follows the camera)"},
}};

// The Light casters and Multiple lights chapters' scene: cubePositions, each crate turned by
// 20 degrees times its index about (1, 0.3, 0.5), and pointLightPositions.
inline constexpr std::array<glm::vec3, 10> kChapterCratePositions = {{{0.0f, 0.0f, 0.0f},
                                                                      {2.0f, 5.0f, -15.0f},
                                                                      {-1.5f, -2.2f, -2.5f},
                                                                      {-3.8f, -2.0f, -12.3f},
                                                                      {2.4f, -0.4f, -3.5f},
                                                                      {-1.7f, 3.0f, -7.5f},
                                                                      {1.3f, -2.0f, -2.5f},
                                                                      {1.5f, 2.0f, -2.5f},
                                                                      {1.5f, 0.2f, -1.5f},
                                                                      {-1.3f, 1.0f, -1.5f}}};
inline constexpr std::array<glm::vec3, 4> kChapterPointLightPositions = {
    {{0.7f, 0.2f, 2.0f}, {2.3f, -3.3f, -4.0f}, {-4.0f, 2.0f, -12.0f}, {0.0f, 0.0f, -3.0f}}};

std::optional<std::size_t> demoSceneNamed(std::string_view name);
// "guard, normal-matrix, ... or multiple-lights", each name after `prefix` ("demo:").
std::string demoSceneList(std::string_view prefix = "");
// The demo's scene, the switch it shows left as the default (on, or Phong).
Scene demoScene(std::size_t demo);
// The demo that shows the specular guard, the normal matrix or Gouraud.
std::size_t demoSceneFor(std::string_view name);

}  // namespace phonglab
