// The page's panel and scene files: the schema it builds its rows from, each value set through
// the command line's flag tables, the scene as a link, a command and a file.
#include "web/web_lab.h"

namespace phonglab::web {

namespace {

nlohmann::json errorsJson() {
    nlohmann::json out = nlohmann::json::array();
    for (const QueryError& e : lab().errors) {
        out.push_back({{"parameter", e.parameter}, {"message", e.message}});
    }
    return out;
}

std::string widgetName(Widget w) {
    switch (w) {
        case Widget::Slider:
            return "slider";
        case Widget::LogSlider:
            return "log-slider";
        case Widget::Drag:
            return "drag";
        case Widget::Color:
            return "color";
        case Widget::Radio:
            return "radio";
        case Widget::Combo:
            return "combo";
        case Widget::Checkbox:
            return "checkbox";
        case Widget::None:
            break;
    }
    return "text";
}

// Sets `flag` to `value` on the scene through the command line's tables; the message if not.
std::optional<std::string> setFlag(const std::string& flag, const std::string& value) {
    WebLab& l = lab();
    GivenFlags given;
    if (flag == "--light") {
        // The whole list, one light a line: the panel's light list.
        std::vector<std::string> lights;
        std::size_t start = 0;
        while (start <= value.size()) {
            std::size_t end = value.find('\n', start);
            if (end == std::string::npos) end = value.size();
            if (end > start) lights.push_back(value.substr(start, end - start));
            start = end + 1;
        }
        given[flag] = lights;
    } else {
        given[flag] = {value};
    }
    try {
        Scene next = applyFlags(l.state.scene, given);
        if (usesMeshFiles(next)) return "--mesh \"" + value + "\": " + std::string(kNoObjFiles);
        l.state.scene = std::move(next);
    } catch (const UsageError& e) {
        return std::string(e.what());
    }
    if (flag == "--camera" || flag == "--target" || flag == "--fov") {
        l.camera->reset(l.state.scene.camera);
        l.camera->setMode(l.state.cameraMode);
    }
    if (flag == "--time") {
        l.state.animation.onPath = l.state.scene.time.has_value();
        l.state.animation.time = l.state.scene.time.value_or(0.0);
    }
    return std::nullopt;
}

// The panel section a flag's row is in (lab/panel_sections.h): the scene's own by the lab model,
// a light's, a material's and an object's (their help says "light 0's", ...) in theirs.
std::string_view sectionOf(const SceneFlagInfo& f) {
    PanelSection section = PanelSection::Lights;
    if (f.flag == "--shading") section = PanelSection::Shading;
    if (f.flag == "--material") section = PanelSection::Materials;  // the table's entry
    if (f.flag == "--preset") section = PanelSection::View;  // the seed's or LearnOpenGL's view
    for (const Param<Scene>& p : sceneParams()) {
        if (&p.spec == f.spec) section = sceneParamSection(p.group, p.spec.key);
    }
    if (f.help.starts_with("material 0's")) section = PanelSection::Materials;
    if (f.help.starts_with("object 0's")) section = PanelSection::Objects;
    return panelSection(section).name;
}

}  // namespace

}  // namespace phonglab::web

using namespace phonglab;
using namespace phonglab::web;

extern "C" {

// The URL's (and the last set's) errors: [{parameter, message}].
EMSCRIPTEN_KEEPALIVE const char* pl_errors() {
    return give(jsonText(errorsJson()));
}

// The panel's sections in the lab model's order (lab/panel_sections.h): [{name, title}].
EMSCRIPTEN_KEEPALIVE const char* pl_sections() {
    nlohmann::json out = nlohmann::json::array();
    for (const PanelSectionRow& r : kPanelSections) {
        out.push_back({{"name", std::string(r.name)}, {"title", std::string(r.title)}});
    }
    return give(jsonText(out));
}

// The page's own parameters from the URL: {"hide-panel": "1"}.
EMSCRIPTEN_KEEPALIVE const char* pl_page() {
    return lab().pageJson.c_str();
}

// Every scene flag: its name (the flag without dashes), shape, help, widget, range, choices
// and current values, for the panel.
EMSCRIPTEN_KEEPALIVE const char* pl_schema() {
    const Scene& s = lab().state.scene;
    nlohmann::json out = nlohmann::json::array();
    for (const SceneFlagInfo& f : sceneFlags()) {
        nlohmann::json p = {{"name", f.flag.substr(2)},   {"section", std::string(sectionOf(f))},
                            {"shape", f.shape},           {"help", f.help},
                            {"repeatable", f.repeatable}, {"values", flagValues(s, f.flag)}};
        if (f.spec != nullptr) {
            p["widget"] = widgetName(f.spec->widget);
            p["key"] = std::string(f.spec->key);
            p["lo"] = f.spec->lo;
            p["hi"] = f.spec->hi;
            p["panelLo"] = f.spec->panelLo;
            p["panelHi"] = f.spec->panelHi;
            nlohmann::json choices = nlohmann::json::array();
            for (const std::string_view c : f.spec->choices) choices.push_back(std::string(c));
            p["choices"] = choices;
        } else if (f.flag == "--shading") {
            p["widget"] = "radio";
            if (const auto name = shorthandOf(s.shading)) p["values"] = {std::string(*name)};
            nlohmann::json choices = nlohmann::json::array();
            for (const ShadingShorthand& h : kShadingShorthands)
                choices.push_back(std::string(h.name));
            p["choices"] = choices;
        } else {
            p["widget"] = f.flag == "--light" ? "lights" : "none";
        }
        out.push_back(std::move(p));
    }
    return give(jsonText(out));
}

// Every scene flag's current values alone, in pl_schema's order: what the panel reads after a
// change (the schema's names, help and ranges are read once, at start).
EMSCRIPTEN_KEEPALIVE const char* pl_values() {
    const Scene& s = lab().state.scene;
    nlohmann::json out = nlohmann::json::array();
    for (const SceneFlagInfo& f : sceneFlags()) {
        if (f.spec == nullptr && f.flag == "--shading") {
            const auto name = shorthandOf(s.shading);
            out.push_back(name ? nlohmann::json::array({std::string(*name)})
                               : nlohmann::json(flagValues(s, f.flag)));
        } else {
            out.push_back(flagValues(s, f.flag));
        }
    }
    return give(jsonText(out));
}

// Sets one parameter (its name without dashes) through the schema: "" when taken, else the
// message, which is also kept in pl_errors().
EMSCRIPTEN_KEEPALIVE const char* pl_set(const char* name, const char* value) {
    const Touch touch;
    WebLab& l = lab();
    const std::string n = name;
    std::erase_if(l.errors, [&](const QueryError& e) { return e.parameter == n; });
    const auto error = setFlag("--" + n, value);
    if (error) {
        l.errors.push_back({n, *error});
        // A map the page cannot read is refused before it reaches the scene: its slot keeps
        // what it had, and the map's problem is said as the window says it (lab/map_check).
        for (std::size_t k = 0; k < kMapSlotNames.size(); ++k) {
            if (n == std::string(kMapSlotNames[k]) + "-map") {
                l.state.mapError = mapProblem(0, k, value);
            }
        }
        return give(*error);
    }
    if (n == "size") resizeCanvas();
    return give("");
}

// The `phonglab render` command that draws what the canvas shows.
EMSCRIPTEN_KEEPALIVE const char* pl_command() {
    const Scene& s = lab().state.scene;
    if (auto c = renderCommandFor(s, "phonglab.png")) return give(*c);
    return give("phonglab render --scene phonglab-scene.json -o phonglab.png");
}

// The query that gives the scene back (a link to it).
EMSCRIPTEN_KEEPALIVE const char* pl_query() {
    return give(queryFor(lab().state.scene));
}

// The scene file (the same JSON as `--scene` reads).
EMSCRIPTEN_KEEPALIVE const char* pl_scene_json() {
    return give(sceneJsonText(lab().state.scene));
}

// Opens a scene file's text: "" when it is taken, else the message (file:line).
EMSCRIPTEN_KEEPALIVE const char* pl_load_scene(const char* text, const char* name) {
    const Touch touch;
    WebLab& l = lab();
    try {
        Scene s = parseSceneText(text, name);
        if (usesMeshFiles(s)) return give(std::string(name) + ": " + kNoObjFiles);
        l.state.scene = std::move(s);
        l.camera->reset(l.state.scene.camera);
        l.state.animation.onPath = l.state.scene.time.has_value();
        l.state.animation.time = l.state.scene.time.value_or(0.0);
        resizeCanvas();
        return give("");
    } catch (const std::exception& e) {
        return give(e.what());
    }
}

// A lighting map the reader opened on the page, decoded by the browser (RGBA, rows top first, as
// stb_image gives a file's): kept under the file's name, which a map parameter then names. ""
// when taken, else why not.
EMSCRIPTEN_KEEPALIVE const char* pl_map(const char* name, int width, int height,
                                        const unsigned char* rgba) {
    const Touch touch;
    if (width < 1 || height < 1 || width > kMaxTextureSide || height > kMaxTextureSide) {
        return give(std::string(name) + ": is " + std::to_string(width) + "x" +
                    std::to_string(height) + "; a map's sides are 1 to " +
                    std::to_string(kMaxTextureSide) + " pixels");
    }
    if (rgba == nullptr) return give(std::string(name) + ": out of memory for its pixels");
    try {
        Image image(width, height);
        std::copy_n(rgba, static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4,
                    image.bytes());
        registerMap(name, std::move(image));
    } catch (const std::bad_alloc&) {
        return give(std::string(name) + ": out of memory for its mip levels (" +
                    std::to_string(width) + "x" + std::to_string(height) + ")");
    }
    return give("");
}

}  // extern "C"
