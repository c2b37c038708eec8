// Scene flags from the schema: declaration data, application with every value checked, and
// the way back to a command line.
#include "scene/scene_flags.h"

#include <algorithm>
#include <sstream>

#include <glm/geometric.hpp>

#include "scene/light_path_view.h"
#include "scene/lighting_frame.h"
#include "scene/material_table.h"
#include "scene/preset.h"
#include "scene/scene_schema.h"
#include "scene/usage_error.h"
#include "util/shell_word.h"
#include "util/suggest.h"

namespace phonglab {

namespace {

enum class ListKind { Lights, Materials, Objects };

// The flags for light 0, material 0 and object 0: each row of the lists' tables that names a
// flag (scene_schema.cpp), in the tables' order, so a new row with a flag needs nothing here.
struct ElementFlag {
    std::string_view flag;
    ListKind list;
    std::string_view key;
};
template <typename Owner>
void addElementFlags(std::vector<ElementFlag>& out, std::span<const Param<Owner>> table,
                     ListKind list) {
    for (const Param<Owner>& p : table) {
        if (!p.spec.flag.empty()) out.push_back({p.spec.flag, list, p.spec.key});
    }
}
const std::vector<ElementFlag>& elementFlags() {
    static const std::vector<ElementFlag> flags = [] {
        std::vector<ElementFlag> out;
        addElementFlags(out, lightParams(), ListKind::Lights);
        addElementFlags(out, materialParams(), ListKind::Materials);
        addElementFlags(out, objectParams(), ListKind::Objects);
        return out;
    }();
    return flags;
}

template <typename Owner>
const Param<Owner>& paramNamed(std::span<const Param<Owner>> table, std::string_view key) {
    for (const Param<Owner>& p : table) {
        if (p.spec.key == key) return p;
    }
    throw std::logic_error("no parameter " + std::string(key));
}

// An element flag's parameter bound to element 0 of its list in `s`: the one place that tells
// the lists apart. `kinds` is the light kinds that have it (every kind for the other lists).
struct ElementParam {
    const ParamSpec* spec;
    ValueRef value;
    unsigned kinds = kAllLightKinds;
    std::string help;  // "light 0's position; ..."
};

template <typename Owner>
std::string helpFor(const Param<Owner>& p, const std::string& prefix);

ElementParam elementParam(const ElementFlag& e, Scene& s) {
    switch (e.list) {
        case ListKind::Lights: {
            const Param<Light>& p = paramNamed(lightParams(), e.key);
            return {&p.spec, p.bind(s.lights[0]), p.kinds, helpFor(p, "light 0's ")};
        }
        case ListKind::Materials: {
            const Param<MaterialSpec>& p = paramNamed(materialParams(), e.key);
            return {&p.spec, p.bind(s.materials[0]), kAllLightKinds, helpFor(p, "material 0's ")};
        }
        case ListKind::Objects: {
            const Param<Object>& p = paramNamed(objectParams(), e.key);
            return {&p.spec, p.bind(s.objects[0]), kAllLightKinds, helpFor(p, "object 0's ")};
        }
    }
    throw std::logic_error("unknown list");
}

// The same, for reading only.
ElementParam elementParam(const ElementFlag& e, const Scene& s) {
    return elementParam(e, const_cast<Scene&>(s));
}

template <typename Owner>
std::string helpFor(const Param<Owner>& p, const std::string& prefix) {
    // Every type says what it accepts, in the words its error message uses (acceptedText covers
    // them all); a switch, cutoff, rotation or index flag had said nothing.
    return prefix + std::string(p.spec.help) + "; " + acceptedText(p.spec) + " (default " +
           defaultText(p) + ")";
}

std::string shorthandHelp() {
    std::string h =
        "shorthand for --evaluate, --specular-model, --shading-normals and --lighting-model:";
    for (const ShadingShorthand& s : kShadingShorthands) {
        h.append(" ").append(s.name).append(" (").append(s.meaning).append(");");
    }
    return h + " explicit axis flags apply on top";
}

template <typename Owner>
void apply(const Param<Owner>& p, Owner& owner, const std::string& flag,
           const std::vector<std::string>& values) {
    for (const std::string& v : values) {
        if (!setFromText(p.spec, p.bind(owner), v))
            throw UsageError(flag, v, refusalText(p.spec, v));
    }
}

std::string keyList(LightKind kind) {
    std::string s;
    for (const Param<Light>& p : lightParams()) {
        if (p.spec.key == "kind" || !hasKey(p, kind)) continue;
        s += (s.empty() ? "" : ", ") + std::string(p.spec.key);
    }
    return s;
}

// Every light key with its shape, from the table: "position (X,Y,Z), ...".
std::string allLightKeys() {
    std::string s;
    for (const Param<Light>& p : lightParams()) {
        if (p.spec.key == "kind") continue;
        s += (s.empty() ? "" : ", ") + std::string(p.spec.key) + " (" + std::string(p.spec.shape) +
             ")";
    }
    return s;
}

std::string fmt(const glm::vec3& v) {
    return shortestText(v.x) + "," + shortestText(v.y) + "," + shortestText(v.z);
}

}  // namespace

const std::vector<SceneFlagInfo>& sceneFlags() {
    static const std::vector<SceneFlagInfo> flags = [] {
        std::vector<SceneFlagInfo> out;
        out.push_back({"--light", "KIND:KEY=VALUE:...",
                       "a light, repeatable (1 to 8); when given, the lights are exactly these. "
                       "KIND is " +
                           lightKindList() + "; keys: " + allLightKeys() +
                           "; omitted keys take their defaults",
                       true});
        out.push_back(
            {"--preset", "NAME", "starting values, under the other flags: " + presetList()});
        out.push_back({"--shading", "MODEL", shorthandHelp()});
        const ParamSpec& table = tableMaterialSpec();
        out.push_back({std::string(table.flag), std::string(table.shape),
                       std::string(table.help) + "; " + acceptedText(table), false, &table});
        for (const Param<Scene>& p : sceneParams()) {
            out.push_back({std::string(p.spec.flag), std::string(p.spec.shape), helpFor(p, ""),
                           false, &p.spec});
        }
        out.push_back({"--no-light-cube", "", "the same as --light-cubes off"});
        static const Scene defaults;
        for (const ElementFlag& e : elementFlags()) {
            const ElementParam p = elementParam(e, defaults);
            const std::string shape = e.key == "mesh" ? "MESH" : std::string(p.spec->shape);
            out.push_back({std::string(e.flag), shape, p.help, false, p.spec});
        }
        out.push_back({"--no-fit", "", "the same as --fit off"});
        return out;
    }();
    return flags;
}

Light parseLightSpec(const std::string& text, std::size_t index) {
    const std::string flag = "--light " + std::to_string(index);
    std::vector<std::string> parts;
    std::stringstream in(text);
    for (std::string part; std::getline(in, part, ':');) parts.push_back(part);
    Light light;
    const Param<Light>& kind = lightParams()[0];
    if (parts.empty() || !setFromText(kind.spec, kind.bind(light), parts[0])) {
        throw UsageError(flag, text, "KIND:KEY=VALUE:... with KIND one of " + lightKindList());
    }
    std::vector<std::string> seen;
    for (std::size_t i = 1; i < parts.size(); ++i) {
        const std::size_t eq = parts[i].find('=');
        const std::string key = parts[i].substr(0, eq);
        // The second of two had silently won.
        if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
            throw UsageError(flag + ": key \"" + key + "\" in \"" + valueForMessage(text) +
                             "\" is given twice; each key is given once");
        }
        seen.push_back(key);
        const std::string value = eq == std::string::npos ? "" : parts[i].substr(eq + 1);
        const Param<Light>* param = nullptr;
        for (const Param<Light>& p : lightParams()) {
            if (p.spec.key == key && key != "kind" && hasKey(p, light.kind)) param = &p;
        }
        if (param == nullptr || eq == std::string::npos) {
            throw UsageError(flag + ": key \"" + key + "\" in \"" + text + "\": a " +
                             std::string(parts[0]) + " light takes " + keyList(light.kind) +
                             ", each as KEY=VALUE");
        }
        if (!setFromText(param->spec, param->bind(light), value)) {
            throw UsageError(flag + ": " + key, value, refusalText(param->spec, value));
        }
    }
    return light;
}

std::string lightSpecText(const Light& light) {
    std::string s = std::string(kLightKindNames[static_cast<std::size_t>(light.kind)]);
    for (const Param<Light>& p : lightParams()) {
        if (p.spec.key == "kind" || !hasKey(p, light.kind)) continue;
        const std::string value = toText(p.spec, bindConst(p, light));
        // A term of the light's one colour is the default: left out, as it was before terms.
        if (p.spec.type == ValueType::OptionalColor && value == "color") continue;
        s.append(":").append(p.spec.key).append("=").append(value);
    }
    return s;
}

Scene applyFlags(Scene s, const GivenFlags& flags) {
    s = applyFlagValues(std::move(s), flags);
    validateScene(s);
    return s;
}

Scene applyFlagValues(Scene s, const GivenFlags& flags) {
    auto given = [&](const std::string& flag) -> const std::vector<std::string>* {
        const auto it = flags.find(flag);
        return it == flags.end() || it->second.empty() ? nullptr : &it->second;
    };
    // First: the other flags say what differs from the preset.
    if (const auto* preset = given("--preset")) {
        for (const std::string& v : *preset) {
            const auto found = presetNamed(v);
            if (!found) {
                std::vector<std::string> names;
                for (const Preset& p : kPresets) names.emplace_back(p.name);
                throw UsageError("--preset", v, "one of " + presetList() + didYouMean(v, names));
            }
            applyPreset(s, *found);
        }
    }
    // Then the table's material, which the material flags below may change term by term.
    if (const auto* names = given("--material")) {
        for (const std::string& v : *names) {
            const TableMaterial* entry = findTableMaterial(v);
            if (entry == nullptr) {
                throw UsageError("--material", v, refusalText(tableMaterialSpec(), v));
            }
            s.materials.at(0) = withTableMaterial(s.materials.at(0), *entry);
        }
    }
    if (const auto* lights = given("--light")) {
        if (lights->size() > kMaxLights) {
            throw UsageError("--light: at most " + std::to_string(kMaxLights) + " lights, got " +
                             std::to_string(lights->size()));
        }
        s.lights.clear();
        for (const std::string& spec : *lights)
            s.lights.push_back(parseLightSpec(spec, s.lights.size()));
    }
    if (const auto* shading = given("--shading")) {
        for (const std::string& v : *shading) {
            const ShadingShorthand* found = nullptr;
            for (const ShadingShorthand& h : kShadingShorthands) {
                if (h.name == v) found = &h;
            }
            if (found == nullptr) {
                std::vector<std::string> names;
                for (const ShadingShorthand& h : kShadingShorthands) names.emplace_back(h.name);
                throw UsageError(
                    "--shading", v,
                    "one of phong, gouraud, blinn, flat, custom" + didYouMean(v, names));
            }
            applyShorthand(s.shading, *found);
        }
    }
    if (given("--no-light-cube")) s.lightCubes = false;
    for (const Param<Scene>& p : sceneParams()) {
        if (const auto* v = given(std::string(p.spec.flag)))
            apply(p, s, std::string(p.spec.flag), *v);
    }
    for (const ElementFlag& e : elementFlags()) {
        const auto* values = given(std::string(e.flag));
        if (values == nullptr) continue;
        const ElementParam p = elementParam(e, s);
        const LightKind kind = s.lights[0].kind;
        if (((p.kinds >> static_cast<unsigned>(kind)) & 1u) == 0) {
            throw UsageError(std::string(e.flag) + ": light 0 is a " +
                             std::string(kLightKindNames[static_cast<std::size_t>(kind)]) +
                             " light, which has no " + std::string(e.key));
        }
        for (const std::string& v : *values) {
            if (!setFromText(*p.spec, p.value, v)) {
                throw UsageError(std::string(e.flag), v, refusalText(*p.spec, v));
            }
        }
    }
    if (given("--no-fit")) s.objects[0].mesh.fit = false;
    // Exercise 1's path moves light 0's position; a kind without one has no path, and the time
    // had been taken and done nothing (while --light-pos was refused for it).
    if (given("--time") && s.time && !hasPosition(s.lights[0].kind)) {
        throw UsageError(
            "--time: light 0 is a " +
            std::string(kLightKindNames[static_cast<std::size_t>(s.lights[0].kind)]) +
            " light, which has no position for exercise 1's path to move (make light 0 a " +
            lightKindList(lightKindMask([](const LightKindTraits& t) { return t.positioned; })) +
            " light)");
    }
    return s;
}

std::vector<std::string> flagValues(const Scene& s, const std::string& flag) {
    if (flag == "--light") {
        std::vector<std::string> out;
        for (const Light& l : s.lights) out.push_back(lightSpecText(l));
        return out;
    }
    for (const Param<Scene>& p : sceneParams()) {
        if (p.spec.flag == flag) return {toText(p.spec, bindConst(p, s))};
    }
    // Not stored: the entry material 0 is exactly, if any.
    if (flag == tableMaterialSpec().flag) {
        if (const auto i = tableMaterialOf(s.materials.at(0))) {
            return {std::string(kMaterialTableNames[*i])};
        }
        return {};
    }
    for (const ElementFlag& e : elementFlags()) {
        if (e.flag != flag) continue;
        const ElementParam mine = elementParam(e, s);
        if (((mine.kinds >> static_cast<unsigned>(s.lights[0].kind)) & 1u) == 0) return {};
        return {toText(*mine.spec, mine.value)};
    }
    return {};
}

void validateScene(const Scene& s, const std::string& where) {
    const bool file = !where.empty();
    auto fail = [&](const std::string& path, const std::string& flagText, const std::string& msg) {
        throw UsageError(file ? where + ": " + path + ": " + msg : flagText + msg);
    };
    // lookAt needs a view direction that is neither zero nor parallel to up = (0, 1, 0).
    const glm::vec3 dir = s.camera.target - s.camera.position;
    if (!(glm::length(dir) >= 1e-6f)) {
        fail("/camera", "--camera and --target ",
             "must differ (both are " + fmt(s.camera.position) + ")");
    }
    if (glm::length(glm::cross(glm::normalize(dir), s.camera.up)) < 1e-4f) {
        fail("/camera", "--camera and --target: ",
             "the view direction must not be straight up or down, because up is (0, 1, 0)");
    }
    if (s.lights.empty() || s.lights.size() > kMaxLights) {
        fail("/lights", "--light: ",
             "1 to " + std::to_string(kMaxLights) + " lights, got " +
                 std::to_string(s.lights.size()));
    }
    if (s.materials.empty() || s.materials.size() > kMaxMaterials) {
        fail("/materials", "",
             "1 to " + std::to_string(kMaxMaterials) + " materials, got " +
                 std::to_string(s.materials.size()));
    }
    if (s.objects.empty() || s.objects.size() > kMaxObjects) {
        fail("/objects", "",
             "1 to " + std::to_string(kMaxObjects) + " objects, got " +
                 std::to_string(s.objects.size()));
    }
    if (frameObjectCount(s) > kMaxObjects) {
        fail("/grid", "--grid: ",
             "the grid's " + std::to_string(frameObjectCount(s) - (s.objects.size() - 1)) +
                 " copies and the other " + std::to_string(s.objects.size() - 1) +
                 " objects make more than " + std::to_string(kMaxObjects));
    }
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
        const int m = s.objects[i].material;
        if (m < 0 || static_cast<std::size_t>(m) >= s.materials.size()) {
            fail("/objects/" + std::to_string(i) + "/material", "",
                 "material " + std::to_string(m) + " does not exist (there " +
                     (s.materials.size() == 1
                          ? "is 1 material"
                          : "are " + std::to_string(s.materials.size()) + " materials") +
                     ", numbered from 0)");
        }
    }
    // Gouraud lights the vertices, and a map's texel belongs to a fragment: phonglab does not
    // interpolate a per-vertex light under per-fragment texels (the chapter does not either).
    if (s.shading.evaluate == Evaluate::Vertex) {
        for (std::size_t i = 0; i < s.materials.size(); ++i) {
            if (mapBits(s.materials[i]) == 0) continue;
            fail("/shading/evaluate", "--evaluate: ",
                 "vertex (Gouraud) lights each vertex, and material " + std::to_string(i) +
                     "'s lighting maps are sampled per fragment: use fragment, or drop the maps");
        }
    }
    // Your program writes its colour as it is: an encoding of phonglab's would leave its
    // objects linear beside sRGB light cubes and background.
    if (s.program && s.shading.gamma != Gamma::Linear) {
        fail("/shading/gamma", "--gamma: ",
             "srgb encodes phonglab's own shading, and your program (--vertex/--fragment) "
             "writes its colour as it is: leave gamma linear (or encode in your shader)");
    }
}

Scene sceneFromArgs(const std::vector<std::string>& args, const Scene& base) {
    GivenFlags flags;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        const SceneFlagInfo* info = nullptr;
        for (const SceneFlagInfo& f : sceneFlags()) {
            if (f.flag == a) info = &f;
        }
        if (info == nullptr) throw UsageError("unknown flag " + a);
        if (info->shape.empty()) {
            flags[a].push_back("");
        } else {
            if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
            flags[a].push_back(args[++i]);
        }
    }
    return applyFlags(base, flags);
}

std::optional<std::vector<std::string>> flagsFor(const Scene& s) {
    if (s.materials.size() != 1 || s.objects.size() != 1 || s.objects[0].material != 0) {
        return std::nullopt;
    }
    static const Scene d;
    std::vector<std::string> out;
    auto add = [&](std::string_view flag, std::string value) {
        out.emplace_back(flag);
        out.push_back(std::move(value));
    };
    // Light 0's own flags say its position and colour only: anything else is said by --light.
    const bool simpleLight = s.lights.size() == 1 && s.lights[0].kind == LightKind::Point &&
                             s.lights[0].attenuation == d.lights[0].attenuation &&
                             s.lights[0].ambientFalloff == d.lights[0].ambientFalloff &&
                             !s.lights[0].followCamera && !s.lights[0].ambient &&
                             !s.lights[0].diffuse && !s.lights[0].specular;
    if (!simpleLight) {
        for (const Light& l : s.lights) add("--light", lightSpecText(l));
    }
    // With the light moving or its path drawn, the camera is always said: without it, render
    // would see the path from lightPathCamera (cli/scene_flags.h), not from this camera.
    const bool sayCamera = showsLightPath(s);
    for (const Param<Scene>& p : sceneParams()) {
        const bool camera = p.spec.flag == "--camera" || p.spec.flag == "--target";
        if (!sameValue(bindConst(p, s), bindConst(p, d)) || (camera && sayCamera))
            add(p.spec.flag, toText(p.spec, bindConst(p, s)));
    }
    for (const ElementFlag& e : elementFlags()) {
        if (e.list == ListKind::Lights && !simpleLight) continue;  // said by --light above
        const ElementParam mine = elementParam(e, s);
        if (!sameValue(mine.value, elementParam(e, d).value)) {
            add(e.flag, toText(*mine.spec, mine.value));
        }
    }
    return out;
}

std::optional<std::string> renderCommandFor(const Scene& scene, const std::string& output) {
    const auto flags = flagsFor(scene);
    if (!flags) return std::nullopt;
    // Each word quoted as a shell needs it: a mesh named "my model.obj" or with the byte FF.
    std::string cmd = "phonglab render -o " + shellWord(output);
    for (const std::string& f : *flags) cmd += " " + shellWord(f);
    // Not scene flags (a scene file's "program", or the commands' own options), yet part of the
    // image: the line must draw with the same program.
    if (scene.program) {
        cmd += " --vertex " + shellWord(scene.program->vertex) + " --fragment " +
               shellWord(scene.program->fragment);
    }
    return cmd;
}

}  // namespace phonglab
