// Scene <-> JSON through the schema tables.
#include "scene/scene_json.h"

#include "scene/material_table.h"
#include "scene/scene_flags.h"
#include "scene/scene_schema.h"
#include "scene/usage_error.h"
#include "util/utf8.h"

namespace phonglab {

namespace {

using OJson = nlohmann::ordered_json;
using Json = nlohmann::json;

std::string shown(const Json& j) {
    std::string s = j.dump();
    if (s.size() > 60) s = s.substr(0, 57) + "...";
    return s;
}

std::string typeName(const Json& j) {
    return j.is_object() ? "an object" : j.is_array() ? "a list" : shown(j);
}

class Reader {
  public:
    explicit Reader(std::string label) : label_(std::move(label)) {}

    [[noreturn]] void fail(const std::string& path, const std::string& message) const {
        throw UsageError(label_ + ": " + (path.empty() ? "/" : path) + ": " + message);
    }

    const Json& object(const Json& j, const std::string& path) const {
        if (!j.is_object()) fail(path, "expected an object, got " + typeName(j));
        return j;
    }

    const Json& list(const Json& j, const std::string& path, std::size_t lo, std::size_t hi) const {
        if (!j.is_array()) fail(path, "expected a list, got " + typeName(j));
        if (j.size() < lo || j.size() > hi) {
            fail(path, "expected " + std::to_string(lo) + " to " + std::to_string(hi) +
                           " entries, got " + std::to_string(j.size()));
        }
        return j;
    }

    // Every key of `j` must be one of the table's (or of `extra`), and have an accepted value.
    template <typename Owner>
    void fields(const Json& j, const std::string& path, std::span<const Param<Owner>> table,
                Owner& owner, std::string_view group, const std::vector<std::string>& extra,
                bool (*has)(const Param<Owner>&, const Owner&)) const {
        for (const auto& [key, value] : j.items()) {
            if (std::find(extra.begin(), extra.end(), key) != extra.end()) continue;
            const Param<Owner>* param = nullptr;
            for (const Param<Owner>& p : table) {
                if (p.group == group && p.spec.key == key) param = &p;
            }
            if (param == nullptr)
                fail(path + "/" + key,
                     "unknown key; expected " + keys(table, group, owner, has, extra));
            if (!has(*param, owner))
                fail(path + "/" + key, "not a key of this kind of light; expected " +
                                           keys(table, group, owner, has, extra));
            if (!setFromJson(param->spec, param->bind(owner), value)) {
                fail(path + "/" + key,
                     "expected " + acceptedJson(param->spec) + ", got " + shown(value));
            }
        }
    }

  private:
    template <typename Owner>
    static std::string keys(std::span<const Param<Owner>> table, std::string_view group,
                            const Owner& owner, bool (*has)(const Param<Owner>&, const Owner&),
                            const std::vector<std::string>& extra) {
        std::string s;
        for (const std::string& e : extra) s += (s.empty() ? "" : ", ") + e;
        for (const Param<Owner>& p : table) {
            if (p.group != group || !has(p, owner)) continue;
            s += (s.empty() ? "" : ", ") + std::string(p.spec.key);
        }
        return s;
    }
    std::string label_;
};

template <typename Owner>
bool always(const Param<Owner>&, const Owner&) {
    return true;
}
bool lightHas(const Param<Light>& p, const Light& l) {
    return hasKey(p, l.kind);
}

// The list under `key`, if there is one: 1 to `max` objects, each read with `table` after
// `first` (what the other keys depend on).
template <typename Element, typename First>
void readList(const Reader& r, const Json& doc, const std::string& key,
              std::span<const Param<Element>> table, std::vector<Element>& out, std::size_t max,
              bool (*has)(const Param<Element>&, const Element&), First first,
              const std::vector<std::string>& extra = {}) {
    if (!doc.contains(key)) return;
    const Json& list = r.list(doc[key], "/" + key, 1, max);
    out.assign(list.size(), Element{});
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string path = "/" + key + "/" + std::to_string(i);
        const Json& e = r.object(list[i], path);
        first(e, path, out[i]);
        r.fields(e, path, table, out[i], "", extra, has);
    }
}

template <typename Owner>
OJson element(std::span<const Param<Owner>> table, const Owner& owner,
              bool (*has)(const Param<Owner>&, const Owner&)) {
    OJson j = OJson::object();
    for (const Param<Owner>& p : table) {
        if (has(p, owner)) j[std::string(p.spec.key)] = toJson(p.spec, bindConst(p, owner));
    }
    return j;
}

// Inline JSON: ", " between items and ": " after keys, so that one element reads as one line.
void inlineText(const OJson& j, std::string& out) {
    if (j.is_object()) {
        out += '{';
        bool first = true;
        for (const auto& [k, v] : j.items()) {
            if (!first) out += ", ";
            first = false;
            out += OJson(k).dump() + ": ";
            inlineText(v, out);
        }
        out += '}';
    } else if (j.is_array()) {
        out += '[';
        for (std::size_t i = 0; i < j.size(); ++i) {
            if (i > 0) out += ", ";
            inlineText(j[i], out);
        }
        out += ']';
    } else {
        out += j.dump();
    }
}

}  // namespace

OJson sceneToJson(const Scene& s) {
    OJson j = OJson::object();
    j["format"] = kSceneFormat;
    j["version"] = kSceneVersion;
    for (const std::string_view group : {"", "camera", "shading"}) {
        OJson& target = group.empty() ? j : (j[std::string(group)] = OJson::object());
        for (const Param<Scene>& p : sceneParams()) {
            if (p.group == group) target[std::string(p.spec.key)] = toJson(p.spec, bindConst(p, s));
        }
    }
    OJson& lights = j["lights"] = OJson::array();
    for (const Light& l : s.lights) lights.push_back(element(lightParams(), l, &lightHas));
    OJson& materials = j["materials"] = OJson::array();
    for (const MaterialSpec& m : s.materials) {
        materials.push_back(element(materialParams(), m, &always<MaterialSpec>));
    }
    OJson& objects = j["objects"] = OJson::array();
    for (const Object& o : s.objects)
        objects.push_back(element(objectParams(), o, &always<Object>));
    if (s.program) {
        j["program"] = {{"vertex", s.program->vertex}, {"fragment", s.program->fragment}};
    }
    return j;
}

namespace {
// The JSON path of the first string in `j` that is not UTF-8 (a file name's bytes), or empty.
std::string firstNonUtf8(const OJson& j, const std::string& path, std::string& value) {
    if (j.is_string()) {
        if (isUtf8(j.get_ref<const std::string&>())) return {};
        value = j.get<std::string>();
        return path.empty() ? "/" : path;
    }
    if (j.is_object()) {
        for (const auto& [k, v] : j.items()) {
            std::string at = firstNonUtf8(v, path + "/" + k, value);
            if (!at.empty()) return at;
        }
    } else if (j.is_array()) {
        for (std::size_t i = 0; i < j.size(); ++i) {
            std::string at = firstNonUtf8(j[i], path + "/" + std::to_string(i), value);
            if (!at.empty()) return at;
        }
    }
    return {};
}
}  // namespace

std::string sceneJsonText(const Scene& scene) {
    const OJson j = sceneToJson(scene);
    // File names are bytes and JSON holds only UTF-8: such a name is refused by where it is,
    // never written changed (a U+FFFD in its place would name another file).
    std::string bytes;
    if (const std::string at = firstNonUtf8(j, "", bytes); !at.empty()) {
        throw UsageError(at + ": \"" + escapeNonUtf8(bytes) +
                         "\" is not UTF-8 text, and a scene file (JSON) holds only UTF-8");
    }
    std::string out = "{\n";
    bool first = true;
    for (const auto& [key, value] : j.items()) {
        if (!first) out += ",\n";
        first = false;
        out += "  " + OJson(key).dump() + ": ";
        if (value.is_array() && !value.empty() && value[0].is_object()) {
            out += "[\n";
            for (std::size_t i = 0; i < value.size(); ++i) {
                out += "    ";
                inlineText(value[i], out);
                out += i + 1 < value.size() ? ",\n" : "\n";
            }
            out += "  ]";
        } else {
            inlineText(value, out);
        }
    }
    return out + "\n}\n";
}

namespace {
// "program": {"vertex": FILE, "fragment": FILE}, both given, nothing else.
LearnerShaderFiles readProgram(const Reader& r, const Json& j) {
    r.object(j, "/program");
    LearnerShaderFiles files;
    for (const auto& [key, value] : j.items()) {
        if (key != "vertex" && key != "fragment") {
            r.fail("/program/" + key,
                   "unknown key; expected vertex and fragment (the learner's "
                   "two shader files)");
        }
        // A NUL ends a file name for the system: "a\0b" would open "a".
        if (!value.is_string() || value.get_ref<const std::string&>().empty() ||
            value.get_ref<const std::string&>().find('\0') != std::string::npos) {
            r.fail("/program/" + key, "expected a file name, got " + shown(value));
        }
        (key == "vertex" ? files.vertex : files.fragment) = value.get<std::string>();
    }
    for (const char* key : {"vertex", "fragment"}) {
        if (!j.contains(key)) {
            r.fail(std::string("/program/") + key,
                   "missing; a program needs both stages, \"vertex\" and \"fragment\"");
        }
    }
    return files;
}
}  // namespace

Scene sceneFromJson(const Json& doc, const std::string& label) {
    const Reader r(label);
    r.object(doc, "");
    if (!doc.contains("format")) r.fail("/format", "missing; expected \"phonglab-scene\"");
    if (doc["format"] != kSceneFormat) {
        r.fail("/format", "expected \"phonglab-scene\", got " + shown(doc["format"]));
    }
    if (!doc.contains("version")) r.fail("/version", "missing; expected 1");
    // A whole number: nlohmann compares 1.0 equal to 1.
    if (!doc["version"].is_number_integer() || doc["version"] != kSceneVersion) {
        r.fail("/version", "this phonglab reads version 1, got " + shown(doc["version"]));
    }
    Scene s;
    const std::vector<std::string> topExtra = {"format", "version",   "camera",  "shading",
                                               "lights", "materials", "objects", "program"};
    r.fields(doc, "", sceneParams(), s, "", topExtra, &always<Scene>);
    for (const std::string group : {"camera", "shading"}) {
        if (doc.contains(group)) {
            r.fields(r.object(doc[group], "/" + group), "/" + group, sceneParams(), s, group, {},
                     &always<Scene>);
        }
    }
    // A light's kind is read before its other keys, which depend on it.
    auto lightKind = [&](const Json& e, const std::string& path, Light& l) {
        if (!e.contains("kind")) return;
        const Param<Light>& kind = lightParams()[0];
        if (!setFromJson(kind.spec, kind.bind(l), e["kind"])) {
            r.fail(path + "/kind",
                   "expected " + acceptedJson(kind.spec) + ", got " + shown(e["kind"]));
        }
    };
    auto nothingFirst = [](const Json&, const std::string&, auto&) {};
    readList(r, doc, "lights", lightParams(), s.lights, kMaxLights, &lightHas, lightKind);
    // A material's table entry is applied before its other keys, which may change it.
    auto tableEntry = [&](const Json& e, const std::string& path, MaterialSpec& m) {
        if (!e.contains("material")) return;
        const ParamSpec& spec = tableMaterialSpec();
        const TableMaterial* entry = e["material"].is_string()
                                         ? findTableMaterial(e["material"].get<std::string>())
                                         : nullptr;
        if (entry == nullptr) {
            const std::string given =
                e["material"].is_string() ? e["material"].get<std::string>() : std::string();
            r.fail(path + "/material",
                   "expected " + refusalText(spec, given) + ", got " + shown(e["material"]));
        }
        m = withTableMaterial(m, *entry);
    };
    readList(r, doc, "materials", materialParams(), s.materials, kMaxMaterials,
             &always<MaterialSpec>, tableEntry, {"material"});
    readList(r, doc, "objects", objectParams(), s.objects, kMaxObjects, &always<Object>,
             nothingFirst);
    if (doc.contains("program")) s.program = readProgram(r, doc["program"]);
    validateScene(s, label);
    return s;
}

}  // namespace phonglab
