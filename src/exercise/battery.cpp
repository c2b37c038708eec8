// The battery's scenes, by flags: the geometry, cameras and lights every exercise shares, and
// what an exercise's uniforms add to each (a table material, the row's maps).
#include "exercise/battery.h"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string_view>

#include <glm/geometric.hpp>
#include <glm/gtx/rotate_vector.hpp>
#include <glm/trigonometric.hpp>

#include "scene/material_table.h"
#include "scene/scene_flags.h"

namespace phonglab {

namespace {

// The exercise's shading is the reference's (expectedScene), since the learner's program is its
// own shading.
struct BatteryRow {
    const char* name;
    std::vector<std::string> flags;
};
const std::vector<BatteryRow>& batteryRows() {
    static const std::vector<BatteryRow> rows = {
        {"cube, the chapter's view", {}},
        {"cube turned", {"--rotate", "35,1,1,0"}},
        {"cube stretched and turned", {"--scale", "2,0.5,1", "--rotate", "30,0,1,1"}},
        {"cube moved", {"--translate", "0.6,-0.3,-0.5"}},
        {"cube from above", {"--camera", "1.5,2.5,2.5"}},
        {"cube, light beside", {"--light-pos", "3,0.2,0"}},
        {"cube, light behind", {"--light-pos", "-1,0.5,-2.5", "--camera", "-1.6,1.2,2.6"}},
        {"cube, light grazing the top", {"--light-pos", "0.3,2.5,0.1", "--camera", "1,2,3"}},
        {"cube tall, seen from the side",
         {"--scale", "0.6,1.8,1", "--rotate", "60,1,0,0", "--camera", "-2,1,2.5"}},
        {"sphere", {"--mesh", "sphere"}},
        {"sphere squashed and turned",
         {"--mesh", "sphere", "--scale", "1.6,0.6,1", "--rotate", "40,0,0,1"}},
        {"sphere stretched, light left",
         {"--mesh", "sphere", "--scale", "0.7,1.5,0.8", "--rotate", "25,1,0,0", "--light-pos",
          "-1.8,0.8,1.6"}},
        {"sphere flattened, from above",
         {"--mesh", "sphere", "--scale", "1.3,0.5,1.3", "--camera", "0.8,2.4,2.4"}},
        {"sphere, light left",
         {"--mesh", "sphere", "--light-pos", "-2,0.5,1.5", "--camera", "0.5,0.3,3"}},
        // Convex shapes only: where a surface hides part of itself (a torus), the line between
        // the two falls on either pixel by a driver's depth precision, a difference no learner
        // could help.
        {"sphere stretched, light close",
         {"--mesh", "sphere", "--scale", "1.4,0.8,1", "--light-pos", "0.5,0.5,0.9"}},
        {"sphere, coloured light and object",
         {"--mesh", "sphere", "--camera", "2,1,4", "--light-color", "1,0.8,0.6", "--object-color",
          "0.3,0.6,1"}},
    };
    return rows;
}

// The chapters' light for the exercises whose uniforms phonglab sets: ambient 0.2, diffuse 0.5,
// specular 1, every fourth scene's in colours of its own (a term's light and its material's
// told apart).
std::string chapterLight(std::size_t i) {
    return i % 4 == 3 ? "point:ambient=0.25,0.15,0.1:diffuse=0.4,0.55,0.7:specular=1,0.9,0.6"
                      : "point:ambient=0.2,0.2,0.2:diffuse=0.5,0.5,0.5:specular=1,1,1";
}

// "-3,-0.2,0" for "3,0.2,0": a row's light position as the direction from it to the origin.
std::string negated(const std::string& xyz) {
    std::string out;
    std::size_t start = 0;
    while (start <= xyz.size()) {
        const std::size_t comma = std::min(xyz.find(',', start), xyz.size());
        const std::string part = xyz.substr(start, comma - start);
        if (!out.empty()) out += ",";
        out += part.rfind('-', 0) == 0 ? part.substr(1) : "-" + part;
        start = comma + 1;
    }
    return out;
}

// "0.5", "-1.25": a battery's number, as short as it reads back.
std::string number(float v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", static_cast<double>(v));
    return text;
}
std::string vec3Text(const glm::vec3& v) {
    return number(v.x) + "," + number(v.y) + "," + number(v.z);
}

// The flags without their lights (--light, --light-pos), and the position the row gives its
// light if it does.
struct Unlit {
    std::vector<std::string> flags;
    std::optional<std::string> lightPosition;
};
Unlit withoutLights(const std::vector<std::string>& flags) {
    Unlit out;
    for (std::size_t k = 0; k < flags.size(); ++k) {
        if (flags[k] == "--light" || flags[k] == "--light-pos") {
            if (flags[k] == "--light-pos" && k + 1 < flags.size()) out.lightPosition = flags[k + 1];
            ++k;
            continue;
        }
        out.flags.push_back(flags[k]);
    }
    return out;
}

// How the flashlight's cone is cut and what dims its ambient term, in each chapter.
struct Flashlight {
    const char* cone;           // ":cutoff=...:ambient-falloff=...", its light key
    const char* terms;          // its terms' colours, "ambient=...:diffuse=...:specular=..."
    const char* colouredTerms;  // every fourth scene's
};
// 5.3: a hard edge at 12.5 degrees, its ambient not dimmed; 5.4: soft to 17.5, attenuated.
constexpr Flashlight kHardFlashlight{
    ":cutoff=12.5,12.5:ambient-falloff=none",
    "ambient=0.1,0.1,0.1:diffuse=0.8,0.8,0.8:specular=1,1,1",
    "ambient=0.12,0.08,0.05:diffuse=0.7,0.8,0.9:specular=1,0.9,0.6"};
constexpr Flashlight kSoftFlashlight{":cutoff=12.5,17.5", kHardFlashlight.terms,
                                     kHardFlashlight.colouredTerms};
// Multiple lights': soft from 12.5 to 15 degrees, all three terms times attenuation and
// intensity; the chapter's ambient is 0, every fourth scene's is not, so that its cone shows.
constexpr Flashlight kMultipleLightsFlashlight{
    ":cutoff=12.5,15:ambient-falloff=attenuated-and-cone",
    "ambient=0,0,0:diffuse=1,1,1:specular=1,1,1",
    "ambient=0.2,0.15,0.1:diffuse=0.8,0.9,1:specular=1,0.9,0.7"};

// Light casters' flashlight: the light at the scene's camera, shining where it looks, with the
// chapter's cut-offs, terms (every fourth scene's in colours of its own) and attenuation, aimed
// at the object's centre. Every third scene aims it a little past the centre, so that the
// cone's edge crosses the object, and every third after that further still, the object half
// outside it. `turn` turns it that many degrees further away about the view's up (the object
// then outside the cone, where it is lit by an angle taken for a cosine). No light cube: it
// would be at the eye.
std::vector<std::string> withFlashlight(const std::vector<std::string>& flags, std::size_t i,
                                        const Flashlight& torch, float turn = 0.0f) {
    std::vector<std::string> rest = withoutLights(flags).flags;
    const Scene scene = sceneFromArgs(rest);
    const Camera& camera = scene.camera;
    // Aimed at the object (the battery's cameras look near it, not at it).
    const glm::vec3 forward = scene.objects.at(0).translate - camera.position;
    const glm::vec3 side = glm::normalize(glm::cross(forward, camera.up));
    // tan 6 and tan 12 degrees to the side.
    const float off = i % 3 == 1 ? 0.105f : i % 3 == 2 ? 0.213f : 0.0f;
    const glm::vec3 direction = forward + off * glm::length(forward) * side;
    // Every other scene holds the torch out beside the head (0.8 to the side and 0.4 up, or
    // 2.5 and 1.25), still aimed at the object: the light is then not the viewer, so that a
    // surface turned from it can be seen, and L and V differ.
    const glm::vec3 up = glm::normalize(glm::cross(side, forward));
    const float out = i % 4 == 1 ? 0.8f : i % 4 == 3 ? 2.5f : 0.0f;
    const glm::vec3 at = camera.position + out * side + 0.5f * out * up;
    glm::vec3 aim = direction - (at - camera.position);
    if (turn != 0.0f) aim = glm::rotate(aim, glm::radians(turn), up);
    rest.insert(
        rest.end(),
        {"--light-cubes", "off", "--light",
         "spot:position=" + vec3Text(at) + ":direction=" + vec3Text(aim) + torch.cone + ":" +
             (i % 4 == 3 ? torch.colouredTerms : torch.terms) + ":attenuation=1,0.09,0.032"});
    return rest;
}

// Multiple lights' six: the sun (the chapter's 0.05, 0.4, 0.5, from where the row puts its
// light, else the chapter's (-0.2, -1, -0.3)), four point lights about the object at distances
// of 1.5 to 3 (the chapter's 0.05, 0.8, 1 and its attenuation; every other scene's each in a
// colour of its own, so that a light left out of the sum shows in its colour) and the
// flashlight. No light cubes: the flashlight's would be at (or beside) the eye.
std::vector<std::string> withChaptersSixLights(const std::vector<std::string>& flags,
                                               std::size_t i) {
    const Unlit unlit = withoutLights(flags);
    const std::string direction =
        unlit.lightPosition ? negated(*unlit.lightPosition) : std::string("-0.2,-1,-0.3");
    std::vector<std::string> out = withFlashlight(unlit.flags, i, kMultipleLightsFlashlight);
    std::vector<std::string> lights = {"directional:direction=" + direction +
                                       ":ambient=0.05,0.05,0.05:diffuse=0.4,0.4,0.4:"
                                       "specular=0.5,0.5,0.5"};
    const glm::vec3 places[] = {
        {1.2f, 1.0f, 2.0f}, {-2.0f, 0.8f, 1.2f}, {0.4f, -1.8f, 1.4f}, {1.4f, 1.6f, -2.2f}};
    const glm::vec3 colours[] = {
        {1.0f, 0.35f, 0.3f}, {0.35f, 1.0f, 0.4f}, {0.35f, 0.5f, 1.0f}, {1.0f, 0.85f, 0.3f}};
    for (std::size_t k = 0; k < std::size(places); ++k) {
        const glm::vec3 c = i % 2 == 1 ? colours[k] : glm::vec3(1.0f);
        lights.push_back("point:position=" + vec3Text(places[k]) + ":color=" + vec3Text(c) +
                         ":ambient=" + vec3Text(0.05f * c) + ":diffuse=" + vec3Text(0.8f * c) +
                         ":specular=" + vec3Text(c) + ":attenuation=1,0.09,0.032");
    }
    // The spot (withFlashlight's) last, as the chapter adds it.
    const auto spot = std::find(out.begin(), out.end(), "--light");
    std::vector<std::string> result(out.begin(), spot);
    for (const std::string& l : lights) result.insert(result.end(), {"--light", l});
    result.insert(result.end(), spot, out.end());
    return result;
}

}  // namespace

std::vector<BatteryScene> exerciseBattery(Exercise e) {
    std::vector<BatteryScene> out;
    std::vector<BatteryRow> rows = batteryRows();
    // A light far off, where the attenuation's quadratic term is most of it.
    if (e->traits.attenuated) rows.push_back({"cube, light far", {"--light-pos", "3,2.5,5"}});
    // The flashlight turned 70 degrees from the object: the object outside the cone, the
    // ambient alone (an angle compared with the cut-off's cosine lights it).
    const bool flashlight = e->traits.light == LightKind::Spot && !e->traits.multipleLights;
    constexpr const char* kTurnedAway = "cube, torch turned away";
    if (flashlight) rows.push_back({kTurnedAway, {}});
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const BatteryRow& r = rows[i];
        std::vector<std::string> flags = {"--size", "320x240"};
        std::string name = r.name;
        std::vector<std::string> rowFlags = r.flags;
        std::string light = chapterLight(i);
        if (e->traits.light == LightKind::Directional && !e->traits.multipleLights) {
            // Light casters' sun: the row's light as a direction, shining from where the row
            // puts the light towards the origin; the chapter's (-0.2, -1, -0.3) where it puts
            // none. The light's terms are the chapter's.
            std::string direction = "-0.2,-1,-0.3";
            const auto at = std::find(rowFlags.begin(), rowFlags.end(), "--light-pos");
            if (at != rowFlags.end() && at + 1 != rowFlags.end()) {
                direction = negated(*(at + 1));
                rowFlags.erase(at, at + 2);
            }
            light.replace(0, std::string_view("point:").size(),
                          "directional:direction=" + direction + ":");
        }
        // Light casters' point light: the chapter's falloff, at distances of about 1 (the light
        // close) to 6 (the far light's row).
        if (e->traits.attenuated) light += ":attenuation=1,0.09,0.032";
        if (e->traits.uniforms == ExerciseUniforms::Materials) {
            // A table material each (16 of the 24, dark and bright, metals, stones, plastics and
            // rubbers), under the chapter's light.
            const TableMaterial& m = kMaterialTable[(i * 5) % kMaterialTable.size()];
            flags.insert(flags.end(), {"--material", std::string(m.name), "--light", light});
            name += ", " + std::string(m.name);
        }
        if (e->traits.usesMaps()) {
            // The row's maps, the chapter's light and its material.shininess: Lighting maps' 64,
            // Light casters' and Multiple lights' 32 (every third 16: a wide highlight over the
            // wood and steel). The strengths are the light's here, as the chapter has them: the
            // material's are 1.
            const ExerciseMaps& maps = e->maps;
            const bool lightCasters = e->traits.light != LightKind::Point || e->traits.attenuated ||
                                      e->traits.multipleLights;
            flags.insert(flags.end(), {"--diffuse-map", std::string(maps.diffuse), "--specular-map",
                                       std::string(maps.specular), "--ambient", "1", "--diffuse",
                                       "1", "--specular", "1", "--shininess",
                                       i % 3 == 2     ? "16"
                                       : lightCasters ? "32"
                                                      : "64",
                                       "--light", light});
            if (!maps.emission.empty()) {
                flags.insert(flags.end(), {"--emission-map", std::string(maps.emission)});
            }
        }
        flags.insert(flags.end(), rowFlags.begin(), rowFlags.end());
        if (e->traits.multipleLights) {
            flags = withChaptersSixLights(flags, i);
            name = name.substr(0, name.find(", light")) + (i % 2 == 1 ? ", lights in colour" : "") +
                   (i % 3 == 1   ? ", torch's edge across"
                    : i % 3 == 2 ? ", torch half off"
                                 : "");
        } else if (e->traits.light == LightKind::Spot) {
            const bool away = name == kTurnedAway;
            flags = withFlashlight(flags, i, e->traits.hardEdge ? kHardFlashlight : kSoftFlashlight,
                                   away ? 70.0f : 0.0f);
            // The row's light is the flashlight's now: its name says where that is.
            if (!away)
                name = name.substr(0, name.find(", light")) +
                       (i % 3 == 1   ? ", cone's edge across"
                        : i % 3 == 2 ? ", half out of the cone"
                                     : "") +
                       (i % 4 == 1   ? ", torch aside"
                        : i % 4 == 3 ? ", torch far aside"
                                     : "");
        }
        out.push_back({name, flags, sceneFromArgs(flags)});
    }
    return out;
}

std::vector<std::string> exerciseSceneFlags(Exercise e) {
    std::vector<std::string> flags = exerciseBattery(e).front().flags;
    const auto size = std::find(flags.begin(), flags.end(), "--size");
    if (size != flags.end()) flags.erase(size, size + 2);
    return flags;
}

}  // namespace phonglab
