// The battery's scenes, by flags: the geometry, cameras and lights every exercise shares, and
// what an exercise's uniforms add to each (a table material, the row's maps).
#include "exercise/battery.h"

#include <algorithm>
#include <cstdio>
#include <string_view>

#include <glm/geometric.hpp>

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

// Light casters' flashlight: the light at the scene's camera, shining where it looks, with the
// chapter's cut-offs (12.5 and 17.5 degrees; 5.3's hard edge at 12.5, its ambient not dimmed),
// terms (ambient 0.1, diffuse 0.8, specular 1; every fourth scene's in colours of its own) and
// attenuation, aimed at the object's centre. Every third scene aims it a little past the centre, so
// that the cone's edge crosses the object, and every third after that further still, the object
// half outside it. No light cube: it would be at the eye.
std::vector<std::string> withFlashlight(std::vector<std::string> flags, std::size_t i,
                                        bool hardEdge) {
    std::vector<std::string> rest;
    for (std::size_t k = 0; k < flags.size(); ++k) {
        if (flags[k] == "--light" || flags[k] == "--light-pos") {
            ++k;
            continue;
        }
        rest.push_back(flags[k]);
    }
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
    const glm::vec3 aim = i % 2 == 1 ? direction - (at - camera.position) : direction;
    const std::string terms = i % 4 == 3
                                  ? "ambient=0.12,0.08,0.05:diffuse=0.7,0.8,0.9:specular=1,0.9,0.6"
                                  : "ambient=0.1,0.1,0.1:diffuse=0.8,0.8,0.8:specular=1,1,1";
    rest.insert(rest.end(),
                {"--light-cubes", "off", "--light",
                 "spot:position=" + vec3Text(at) + ":direction=" + vec3Text(aim) +
                     (hardEdge ? ":cutoff=12.5,12.5:ambient-falloff=none:" : ":cutoff=12.5,17.5:") +
                     terms + ":attenuation=1,0.09,0.032"});
    return rest;
}

}  // namespace

std::vector<BatteryScene> exerciseBattery(Exercise e) {
    std::vector<BatteryScene> out;
    std::vector<BatteryRow> rows = batteryRows();
    // A light far off, where the attenuation's quadratic term is most of it.
    if (e->traits.attenuated) rows.push_back({"cube, light far", {"--light-pos", "3,2.5,5"}});
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const BatteryRow& r = rows[i];
        std::vector<std::string> flags = {"--size", "320x240"};
        std::string name = r.name;
        std::vector<std::string> rowFlags = r.flags;
        std::string light = chapterLight(i);
        if (e->traits.light == LightKind::Directional) {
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
            // The row's maps, the chapter's light and material.shininess 64 (every third 16: a
            // wide highlight over the wood and steel). The strengths are the light's here, as the
            // chapter has them: the material's are 1.
            const ExerciseMaps& maps = e->maps;
            flags.insert(flags.end(), {"--diffuse-map", std::string(maps.diffuse), "--specular-map",
                                       std::string(maps.specular), "--ambient", "1", "--diffuse",
                                       "1", "--specular", "1", "--shininess",
                                       i % 3 == 2 ? "16" : "64", "--light", light});
            if (!maps.emission.empty()) {
                flags.insert(flags.end(), {"--emission-map", std::string(maps.emission)});
            }
        }
        flags.insert(flags.end(), rowFlags.begin(), rowFlags.end());
        if (e->traits.light == LightKind::Spot) {
            flags = withFlashlight(flags, i, e->traits.hardEdge);
            // The row's light is the flashlight's now: its name says where that is.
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

}  // namespace phonglab
