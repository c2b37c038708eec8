// Demo scenes: one built-in scene for each switch that changes nothing in the default view (the
// specular guard, the normal matrix, Gouraud), set up so that the switch shows at once.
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
inline constexpr std::array<DemoSceneInfo, 5> kDemoScenes = {{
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
}};

std::optional<std::size_t> demoSceneNamed(std::string_view name);
// "guard, normal-matrix, gouraud, materials or lighting-maps", each name after `prefix` ("demo:").
std::string demoSceneList(std::string_view prefix = "");
// The demo's scene, the switch it shows left as the default (on, or Phong).
Scene demoScene(std::size_t demo);
// The demo that shows the specular guard, the normal matrix or Gouraud.
std::size_t demoSceneFor(std::string_view name);

}  // namespace phonglab
