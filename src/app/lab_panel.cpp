// Panel widgets from the schema, grouped as the chapter introduces them.
#include "app/lab_panel.h"

#include <map>
#include <tuple>

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>

#include <imgui.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "exercise/exercise.h"
#include "geometry/mesh_spec.h"
#include "image/map_source.h"
#include "lab/key_bindings.h"
#include "lab/lab_controller.h"
#include "lab/panel_sections.h"
#include "lighting/lobe.h"
#include "lighting/normal_matrix.h"
#include "lighting/vector_colours.h"
#include "scene/demo_scene.h"
#include "scene/lighting_frame.h"
#include "scene/material_table.h"
#include "scene/preset.h"
#include "scene/scene_schema.h"

namespace phonglab {

namespace {

constexpr float kTwoPi = 6.2831853f;
// Dear ImGui 1.86 clamps a value typed with Ctrl+click only with this flag.
constexpr ImGuiSliderFlags kClamp = ImGuiSliderFlags_AlwaysClamp;

void record(const PanelContext& c, const std::string& name) {
    if (c.layout != nullptr) c.layout->recordLastItem(name);
}

// "open/NAME" over the last item (a section's header) while the section is open: a rectangle
// only, so that what is hovered keeps the header's own name.
void recordOpen(const PanelContext& c, const std::string& name) {
    if (c.layout == nullptr) return;
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    c.layout->recordRect("open/" + name, a.x, a.y, b.x, b.y);
}

// A collapsing section header, recorded as "section/NAME" so that tests can open and close it,
// and as "open/NAME" too while it is open.
// Its title, name and whether it starts open are the lab model's (lab/panel_sections.h).
bool section(const PanelContext& c, PanelSection which, bool open = false) {
    const PanelSectionRow& row = panelSection(which);
    const std::string title(row.title), name(row.name);
    const bool shown = ImGui::CollapsingHeader(
        title.c_str(), row.open || open ? ImGuiTreeNodeFlags_DefaultOpen : 0);
    record(c, "section/" + name);
    if (shown) recordOpen(c, name);
    return shown;
}

bool button(const PanelContext& c, const char* label) {
    const bool pressed = ImGui::Button(label);
    record(c, std::string("button/") + label);
    return pressed;
}

// A value typed and applied on Enter (a mesh, a map's source): text that is no value is left in
// the box, not applied; while not being typed in, the box follows the scene.
void typedField(const ParamSpec& spec, const ValueRef& ref, const std::string& name,
                const std::string& label, const char* hint, const std::string& current,
                const PanelContext& c) {
    static std::map<std::string, std::string> editing;  // per widget, while typed
    auto [it, fresh] = editing.try_emplace(name, current);
    if (!ImGui::IsItemActive() && fresh) it->second = current;
    char buf[512];
    std::snprintf(buf, sizeof buf, "%s", it->second.c_str());
    const bool entered = ImGui::InputTextWithHint(label.c_str(), hint, buf, sizeof buf,
                                                  ImGuiInputTextFlags_EnterReturnsTrue);
    it->second = buf;
    record(c, name);
    if (entered) {
        if (!setFromText(spec, ref, it->second)) it->second = current;
    } else if (!ImGui::IsItemActive()) {
        it->second = current;
    }
}

// One parameter's widget. Whatever is typed or dragged, the value kept is one that `render`
// accepts: it goes through the same check as the command line, else the edit is undone.
template <typename Owner>
void paramWidget(const Param<Owner>& p, Owner& owner, const std::string& path,
                 const PanelContext& c) {
    // The value before the edit, as text: copying the owner would copy a scene's every object.
    const std::string before = toText(p.spec, p.bind(owner));
    const std::string name = path + std::string(p.spec.key);
    const std::string label = std::string(p.spec.key) + "##" + name;
    const ValueRef ref = p.bind(owner);
    const float lo = static_cast<float>(p.spec.lo);
    const float hi = static_cast<float>(p.spec.hi);
    switch (p.spec.type) {
        case ValueType::Number: {
            float* v = std::get<float*>(ref);
            const ImGuiSliderFlags flags =
                kClamp | (p.spec.widget == Widget::LogSlider ? ImGuiSliderFlags_Logarithmic : 0);
            ImGui::SliderFloat(label.c_str(), v, p.spec.panelLo, p.spec.panelHi, "%.3f", flags);
            record(c, name);
            break;
        }
        case ValueType::Color: {
            glm::vec3* v = std::get<glm::vec3*>(ref);
            ImGui::ColorEdit3(label.c_str(), &v->x, ImGuiColorEditFlags_Float);
            // Typed colour values are not clamped by Dear ImGui.
            *v = glm::clamp(*v, glm::vec3(lo), glm::vec3(hi));
            record(c, name);
            break;
        }
        case ValueType::OptionalColor: {
            // A box for "its own colour"; while it is off, the term takes the light's colour.
            auto* v = std::get<std::optional<glm::vec3>*>(ref);
            bool own = v->has_value();
            if (ImGui::Checkbox(("##own" + name).c_str(), &own)) {
                if (own) {
                    *v = glm::vec3(1.0f);
                } else {
                    v->reset();
                }
            }
            record(c, name + "/own");
            ImGui::SameLine();
            if (v->has_value()) {
                ImGui::ColorEdit3(label.c_str(), &(*v)->x, ImGuiColorEditFlags_Float);
                **v = glm::clamp(**v, glm::vec3(lo), glm::vec3(hi));
            } else {
                ImGui::TextDisabled("%s: the light's colour", std::string(p.spec.key).c_str());
            }
            record(c, name);
            break;
        }
        case ValueType::StrengthOrColor: {
            // A box for "its own colour" (the Materials chapter's), else the strength's slider
            // (the Basic Lighting chapter's, times the object colour).
            const StrengthOrColorRef r = std::get<StrengthOrColorRef>(ref);
            bool own = r.color->has_value();
            if (ImGui::Checkbox(("##own" + name).c_str(), &own)) {
                if (own) {
                    *r.color = glm::vec3(std::clamp(*r.strength, 0.0f, 1.0f));
                } else {
                    r.color->reset();
                }
            }
            record(c, name + "/own");
            ImGui::SameLine();
            if (r.color->has_value()) {
                ImGui::ColorEdit3(label.c_str(), &(*r.color)->x, ImGuiColorEditFlags_Float);
                **r.color = glm::clamp(**r.color, glm::vec3(lo), glm::vec3(hi));
            } else {
                ImGui::SliderFloat(label.c_str(), r.strength, p.spec.panelLo, p.spec.panelHi,
                                   "%.3f", kClamp);
            }
            record(c, name);
            break;
        }
        case ValueType::Vec3: {
            glm::vec3* v = std::get<glm::vec3*>(ref);
            ImGui::DragFloat3(label.c_str(), &v->x, 0.01f, p.spec.eitherSign ? -hi : lo, hi, "%.3f",
                              kClamp);
            record(c, name);
            break;
        }
        case ValueType::Cutoff: {
            glm::vec2* v = std::get<glm::vec2*>(ref);
            ImGui::DragFloat2(label.c_str(), &v->x, 0.1f, lo, hi, "%.1f", kClamp);
            record(c, name);
            break;
        }
        case ValueType::Choice: {
            const ChoiceRef& choice = std::get<ChoiceRef>(ref);
            int value = choice.get(choice.target);
            if (p.spec.widget == Widget::Combo) {
                // The combo is recorded as soon as it is drawn; its items while it is open.
                const std::string shown(p.spec.choices[static_cast<std::size_t>(value)]);
                const bool open = ImGui::BeginCombo(label.c_str(), shown.c_str());
                record(c, name);
                if (open) {
                    for (std::size_t i = 0; i < p.spec.choices.size(); ++i) {
                        const std::string option(p.spec.choices[i]);
                        if (ImGui::Selectable((option + "##" + name).c_str(),
                                              static_cast<int>(i) == value)) {
                            value = static_cast<int>(i);
                        }
                        record(c, name + "/" + option);
                    }
                    ImGui::EndCombo();
                }
                choice.set(choice.target, value);
                break;
            }
            ImGui::TextUnformatted(std::string(p.spec.key).c_str());
            for (std::size_t i = 0; i < p.spec.choices.size(); ++i) {
                ImGui::SameLine();
                const std::string option(p.spec.choices[i]);
                ImGui::RadioButton((option + "##" + name).c_str(), &value, static_cast<int>(i));
                record(c, name + "/" + option);
            }
            choice.set(choice.target, value);
            break;
        }
        case ValueType::Switch: {
            ImGui::Checkbox(label.c_str(), std::get<bool*>(ref));
            record(c, name);
            break;
        }
        case ValueType::Rotation: {
            Rotation* r = std::get<Rotation*>(ref);
            ImGui::SliderFloat(("rotate (deg)##" + name).c_str(), &r->degrees, p.spec.panelLo,
                               p.spec.panelHi, "%.2f", kClamp);
            record(c, name + "/degrees");
            ImGui::DragFloat3(("axis##" + name).c_str(), &r->axis.x, 0.01f, lo, hi, "%.3f", kClamp);
            record(c, name + "/axis");
            break;
        }
        case ValueType::Mesh: {
            MeshSpec* m = std::get<MeshSpec*>(ref);
            typedField(p.spec, ref, name, label, "cube, sphere:64, model.obj", meshText(*m), c);
            break;
        }
        case ValueType::MapFile: {
            // A box to switch the map on and off (the source is kept while it is off), and its
            // source typed: builtin:crate or a file.
            std::string* m = std::get<std::string*>(ref);
            static std::map<std::string, std::string> offSources;  // per widget, while off
            bool on = !m->empty();
            if (ImGui::Checkbox(("##on" + name).c_str(), &on)) {
                if (on) {
                    const auto kept = offSources.find(name);
                    *m = kept != offSources.end() ? kept->second : std::string("builtin:crate");
                } else {
                    offSources[name] = *m;
                    m->clear();
                }
            }
            record(c, name + "/on");
            ImGui::SameLine();
            typedField(p.spec, ref, name, label, "builtin:crate, map.png", toText(p.spec, ref), c);
            // A file read once that cannot be read now (mid-save, moved away): still drawn.
            if (const std::string why = m->empty() ? std::string() : mapReadProblem(*m);
                !why.empty()) {
                ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 120, 100, 255));
                ImGui::TextWrapped("%s; drawn from its last good read until the file reads again",
                                   why.c_str());
                ImGui::PopStyleColor();
                record(c, name + "/problem");
            }
            break;
        }
        case ValueType::Counts: {
            // Typed; a grid over the object limit is refused by the check below.
            glm::ivec3* n = std::get<glm::ivec3*>(ref);
            ImGui::InputInt3(label.c_str(), &n->x, ImGuiInputTextFlags_EnterReturnsTrue);
            record(c, name);
            break;
        }
        case ValueType::Size:
        case ValueType::OptionalNumber:
        case ValueType::OptionalPoint:
        case ValueType::Index:
            return;  // drawn by their sections: the window, the path's clock, the list, the
                     // inspect section's side view
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(p.spec.help).c_str());
    if (!setFromText(p.spec, p.bind(owner), toText(p.spec, p.bind(owner)))) {
        setFromText(p.spec, p.bind(owner), before);
    }
}

// The scene's parameters of `section` (lab/panel_sections.h). The window leaves out the size (the
// window's own), the viewer (the side view sets it) and exercise 1's time (the light's clock
// below): those without a widget, except the grid's two.
void sceneParamsOf(LabState& s, PanelSection section, const PanelContext& c) {
    for (const Param<Scene>& p : sceneParams()) {
        if (sceneParamSection(p.group, p.spec.key) != section) continue;
        if (p.spec.widget == Widget::None && section != PanelSection::Objects) continue;
        paramWidget(p, s.scene, p.group.empty() ? std::string() : std::string(p.group) + "/", c);
    }
}

void shadingSection(LabState& s, const PanelContext& c) {
    if (!section(c, PanelSection::Shading)) return;
    // The shorthands as buttons that set three axes at once; the axes follow.
    const auto current = shorthandOf(s.scene.shading);
    for (const ShadingShorthand& h : kShadingShorthands) {
        if (&h != &kShadingShorthands[0]) ImGui::SameLine();
        bool active = current && *current == h.name;
        if (ImGui::RadioButton(std::string(h.name).c_str(), active)) {
            applyShorthand(s.scene.shading, h);
        }
        record(c, "shading/shorthand/" + std::string(h.name));
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(h.meaning).c_str());
    }
    sceneParamsOf(s, PanelSection::Shading, c);
}

// The Materials chapter's table: choosing an entry gives the material its three colours and
// shininess; the box shows the entry the material is exactly, if any.
void tableChooser(MaterialSpec& m, const std::string& path, const PanelContext& c) {
    const std::string name = path + "table";
    const auto current = tableMaterialOf(m);
    const std::string shown(current ? kMaterialTableNames[*current] : "(none)");
    // All 24 at once: a scrolled list hides most of the table.
    const bool open =
        ImGui::BeginCombo(("table##" + name).c_str(), shown.c_str(), ImGuiComboFlags_HeightLargest);
    record(c, name);
    if (!open) return;
    for (std::size_t i = 0; i < kMaterialTable.size(); ++i) {
        const std::string option(kMaterialTableNames[i]);
        if (ImGui::Selectable((option + "##" + name).c_str(), current == i)) {
            m = withTableMaterial(m, kMaterialTable[i]);
        }
        record(c, name + "/" + option);
    }
    ImGui::EndCombo();
}

void materialsSection(LabState& s, const PanelContext& c) {
    if (!section(c, PanelSection::Materials)) {
        return;
    }
    for (std::size_t i = 0; i < s.scene.materials.size(); ++i) {
        const std::string path = "materials/" + std::to_string(i) + "/";
        ImGui::PushID(static_cast<int>(i));
        if (ImGui::TreeNodeEx(("material " + std::to_string(i)).c_str(),
                              i == 0 ? ImGuiTreeNodeFlags_DefaultOpen : 0)) {
            tableChooser(s.scene.materials[i], path, c);
            for (const Param<MaterialSpec>& p : materialParams()) {
                paramWidget(p, s.scene.materials[i], path, c);
            }
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    if (!c.mapError.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 120, 100, 255));
        ImGui::TextWrapped("%s", c.mapError.c_str());
        ImGui::PopStyleColor();
        record(c, "materials/map error");
    }
    if (s.scene.materials.size() < kMaxMaterials && button(c, "add material")) {
        s.scene.materials.push_back(s.scene.materials.back());
    }
    if (s.scene.materials.size() > 1) {
        ImGui::SameLine();
        if (button(c, "remove last material")) {
            s.scene.materials.pop_back();
            for (Object& o : s.scene.objects) {
                o.material = std::min(o.material, static_cast<int>(s.scene.materials.size()) - 1);
            }
        }
    }
}

void lightsSection(LabState& s, const PanelContext& c) {
    if (!section(c, PanelSection::Lights)) return;
    for (std::size_t i = 0; i < s.scene.lights.size(); ++i) {
        const std::string path = "lights/" + std::to_string(i) + "/";
        ImGui::PushID(static_cast<int>(i) + 1000);
        if (ImGui::TreeNodeEx(("light " + std::to_string(i)).c_str(),
                              i == 0 ? ImGuiTreeNodeFlags_DefaultOpen : 0)) {
            Light& l = s.scene.lights[i];
            for (const Param<Light>& p : lightParams()) {
                if (hasKey(p, l.kind)) paramWidget(p, l, path, c);
            }
            if (i == 0 && s.scene.time && hasPosition(l.kind)) {
                const glm::vec3 p = effectiveLightPosition(s.scene, 0);
                ImGui::Text("on the path: (%.2f, %.2f, %.2f)", p.x, p.y, p.z);
            }
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    if (s.scene.lights.size() < kMaxLights && button(c, "add light")) {
        Light l = s.scene.lights.back();
        l.position.x -= 1.0f;  // beside the last one, not inside it
        s.scene.lights.push_back(l);
    }
    if (s.scene.lights.size() > 1) {
        ImGui::SameLine();
        if (button(c, "remove last light")) s.scene.lights.pop_back();
    }
    sceneParamsOf(s, PanelSection::Lights, c);  // the light cubes' switch (and the background)

    LightAnimationState& a = s.animation;
    ImGui::Checkbox("light 0 on the sin/cos path", &a.onPath);
    record(c, "animation/on path");
    ImGui::SameLine();
    if (button(c, a.playing ? "pause" : "play")) togglePlay(s);
    ImGui::SliderFloat("speed", &a.speed, 0.0f, 4.0f, "%.3f", kClamp);
    record(c, "animation/speed");
    float t = static_cast<float>(std::fmod(a.time, 2.0 * kTwoPi));
    if (t < 0.0f) t += 2.0f * kTwoPi;
    // One period of the path: sin T repeats every 2 pi, sin T/2 every 4 pi.
    if (ImGui::SliderFloat("time", &t, 0.0f, 2.0f * kTwoPi, "%.2f s", kClamp)) {
        a.time = t;
        a.onPath = true;
    }
    record(c, "animation/time");
}

void objectsSection(LabState& s, const PanelContext& c) {
    if (!section(c, PanelSection::Objects)) return;
    sceneParamsOf(s, PanelSection::Objects, c);  // the grid and its spacing
    // A scene file may list up to 100,000 objects: the panel shows the first few.
    constexpr std::size_t kShown = 64;
    for (std::size_t i = 0; i < s.scene.objects.size() && i < kShown; ++i) {
        const std::string path = "objects/" + std::to_string(i) + "/";
        ImGui::PushID(static_cast<int>(i) + 2000);
        if (ImGui::TreeNodeEx(("object " + std::to_string(i)).c_str(),
                              i == 0 ? ImGuiTreeNodeFlags_DefaultOpen : 0)) {
            Object& o = s.scene.objects[i];
            for (const Param<Object>& p : objectParams()) paramWidget(p, o, path, c);
            const int last = static_cast<int>(s.scene.materials.size()) - 1;
            if (last > 0) {
                ImGui::SliderInt("material", &o.material, 0, last, "%d", kClamp);
                record(c, path + "material");
            }
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    if (s.scene.objects.size() > kShown) {
        ImGui::Text("... and %zu more (edit them in the scene file)",
                    s.scene.objects.size() - kShown);
    }
    if (s.scene.objects.size() < kShown && button(c, "add object")) {
        Object o = s.scene.objects.back();
        o.translate.x += 1.5f;
        s.scene.objects.push_back(o);
    }
    if (s.scene.objects.size() > 1) {
        ImGui::SameLine();
        if (button(c, "remove last object")) s.scene.objects.pop_back();
    }
    if (!c.meshError.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 120, 100, 255));
        ImGui::TextWrapped("%s", c.meshError.c_str());
        ImGui::PopStyleColor();
    }
    if (!c.normalMatrixError) return;
    const NormalMatrixError& e = *c.normalMatrixError;
    const MeshSpec& mesh = s.scene.objects[0].mesh;
    ImGui::TextWrapped("without the normal matrix, object 0's normals (%s) tilt by up to %.2f deg",
                       meshText(mesh).c_str(), e.drawnMeshDegrees);
    if (isChapterCube(mesh)) {
        ImGui::TextWrapped(
            "(the cube's axis-aligned normals survive translate * rotate * scale; a slanted "
            "direction would tilt by %.2f deg: try the sphere)",
            e.allDirectionsDegrees);
    }
}

void viewSection(LabState& s, LabRequests& r, const PanelContext& c) {
    if (!section(c, PanelSection::View)) return;
    sceneParamsOf(s, PanelSection::View, c);  // position, target, fov
    if (button(c, "reset camera")) r.resetCamera = true;
    ImGui::SameLine();
    if (button(c, "frame the light path")) r.framePath = true;
    int mode = static_cast<int>(s.cameraMode);
    ImGui::RadioButton("fly camera", &mode, 0);
    record(c, "view/fly camera");
    ImGui::SameLine();
    ImGui::RadioButton("orbit camera", &mode, 1);
    record(c, "view/orbit camera");
    s.cameraMode = static_cast<CameraMode>(mode);
    ImGui::Checkbox("wireframe", &s.wireframe);
    record(c, "view/wireframe");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("view only: not part of the copied command");
    ImGui::SameLine();
    if (c.msaaAvailable) {
        ImGui::Checkbox("MSAA 4x", &s.view.msaa);
    } else {
        ImGui::TextDisabled("MSAA: start with --msaa");
    }
    ImGui::SameLine();
    ImGui::Checkbox("vsync", &s.view.vsync);
}

// The lobes in the plane of N and L: N up, the diffuse cosine grey, the specular power white,
// L a yellow line, V a white dot on the specular curve where its value is.
ImU32 imColour(const glm::vec3& c) {
    return IM_COL32(static_cast<int>(c.x * 255.0f + 0.5f), static_cast<int>(c.y * 255.0f + 0.5f),
                    static_cast<int>(c.z * 255.0f + 0.5f), 255);
}

void lobePlot(const PixelLedger& l, const Material& m, bool blinn) {
    if (l.lights.empty()) return;
    const Lobe lobe =
        lobeAt(l.normal, l.lights[0].toLight, l.lights[0].toViewer, m.shininess, blinn);
    const ImVec2 size(ImGui::GetContentRegionAvail().x, 120.0f);
    const ImVec2 o = ImGui::GetCursorScreenPos();
    ImGui::Dummy(size);
    ImDrawList* d = ImGui::GetWindowDrawList();
    const ImVec2 centre(o.x + size.x * 0.5f, o.y + size.y - 8.0f);
    const float radius = std::min(size.x * 0.5f, size.y) - 12.0f;
    auto at = [&](float angle, float r) {
        return ImVec2(centre.x + std::sin(angle) * r * radius,
                      centre.y - std::cos(angle) * r * radius);
    };
    d->AddLine(ImVec2(centre.x - radius, centre.y), ImVec2(centre.x + radius, centre.y),
               IM_COL32(90, 90, 90, 255));
    d->AddLine(centre, at(0.0f, 1.05f), imColour(vectorColour(ModelVector::N)));
    d->AddLine(centre, at(lobe.lightAngle, 1.05f), imColour(vectorColour(ModelVector::L)));
    for (std::size_t i = 1; i < lobe.anglesRadians.size(); ++i) {
        const float a0 = lobe.anglesRadians[i - 1], a1 = lobe.anglesRadians[i];
        d->AddLine(at(a0, lobe.diffuse[i - 1]), at(a1, lobe.diffuse[i]),
                   imColour(kDiffuseLobeColour));
        d->AddLine(at(a0, lobe.specular[i - 1]), at(a1, lobe.specular[i]),
                   imColour(kSpecularLobeColour), 1.5f);
    }
    d->AddCircleFilled(at(lobe.viewAngle, lobe.specularAtView), 3.5f,
                       imColour(vectorColour(ModelVector::V)));
    ImGui::Text("specular power at V %.5f (shininess %.0f, %s)", lobe.specularAtView, m.shininess,
                blinn ? "N.H" : "R.V");
    // Recorded by the caller, as "inspect/lobe".
}

void inspectSection(LabState& s, const LabStats& st, LabRequests& req, const PanelContext& c) {
    if (!section(c, PanelSection::Inspect)) {
        return;
    }
    ImGui::Checkbox("inspect tool", &s.inspectTool);
    record(c, "inspect/tool");
    if (s.inspect) {
        ImGui::SameLine();
        if (button(c, "forget the point")) s.inspect.reset();
    }
    if (st.inspect || s.sideViewFrom) {
        if (button(c, s.sideViewFrom ? "back to your view (O)" : "side view of the arrows (O)"))
            req.sideView = true;
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip(
                "the camera turned to see N, L, V and R spread apart; the lighting "
                "still sees the point from your camera");
    }
    if (!st.inspect) {
        ImGui::TextDisabled(s.inspectTool ? "click a point of an object in the view"
                                          : "switch the tool on, then click the view");
        return;
    }
    const InspectReport& r = *st.inspect;
    const PixelLedger& l = r.cpu;
    if (r.yours) {
        // Your program drew the pixel; the figures are the chapter's model at the scene's values.
        const glm::vec3 e = glm::clamp(l.colorUnclamped, 0.0f, 1.0f) * 255.0f;
        ImGui::Text("your program: (%d, %d, %d)", r.yours->r, r.yours->g, r.yours->b);
        record(c, "inspect/yours");
        ImGui::Text("expected:     (%.0f, %.0f, %.0f)", e.x, e.y, e.z);
        record(c, "inspect/expected");
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled(
            "expected and the figures below: the chapter's model (CPU) at the "
            "scene's values, not your program");
        ImGui::PopTextWrapPos();
        record(c, "inspect/yours-note");
    }
    // Each line is recorded, so that a test sees every one of them fit the panel's column. A
    // vector's row is in its colour, as its arrow is in the view and its line in the lobe plot.
    std::string group;  // "light 0/", "view/": the recorded names' part before the label's
    auto v3 = [&](const char* name, const glm::vec3& v, std::optional<ModelVector> colour = {}) {
        if (colour) ImGui::PushStyleColor(ImGuiCol_Text, imColour(vectorColour(*colour)));
        ImGui::Text("%-9s %8.4f %8.4f %8.4f", name, v.x, v.y, v.z);
        if (colour) ImGui::PopStyleColor();
        std::string key(name);
        key.erase(0, key.find_first_not_of(' '));
        record(c, "inspect/" + group + key);
    };
    if (frameObjectCount(s.scene) == s.scene.objects.size()) {
        ImGui::Text("pixel (%d, %d), object %zu", r.x, r.y, l.object);
    } else {
        ImGui::Text("pixel (%d, %d), object %zu, copy %zu", r.x, r.y, l.object, l.copy);
    }
    record(c, "inspect/pixel");
    ImGui::Text("GL vs CPU: figures differ by %.2g at most", r.maxDifference);
    record(c, "inspect/gl-vs-cpu");
    v3("position", l.position);
    v3("N", l.normal, ModelVector::N);
    for (std::size_t i = 0; i < l.lights.size(); ++i) {
        const LightLedger& t = l.lights[i];
        const std::string light = "light " + std::to_string(i);
        ImGui::Text("%s: N.L %.4f  R.V %.4f  N.H %.4f", light.c_str(), t.nDotL, t.rDotV, t.nDotH);
        record(c, "inspect/" + light);
        group = light + "/";
        // The vectors the dot products are made of: what the arrows in the view show.
        v3(" L", t.toLight, ModelVector::L);
        v3(" V", t.toViewer, ModelVector::V);
        v3(" R", t.reflected, ModelVector::R);
        v3(" H", t.halfway, ModelVector::H);
        ImGui::Text(" distance %.4f  att %.4f  spot %.3f", t.distance, t.attenuation, t.spot);
        record(c, "inspect/" + group + "falloff");
        v3(" ambient", t.ambient);
        v3(" diffuse", t.diffuse);
        v3(" specular", t.specular);
        group.clear();
    }
    // The three contributions' shares of the colour, as one bar (summed over the channels).
    glm::vec3 parts(0.0f);
    for (const LightLedger& t : l.lights) {
        parts += glm::vec3(t.ambient.x + t.ambient.y + t.ambient.z,
                           t.diffuse.x + t.diffuse.y + t.diffuse.z,
                           t.specular.x + t.specular.y + t.specular.z);
    }
    const float total = std::max(1e-6f, parts.x + parts.y + parts.z);
    const ImVec2 o = ImGui::GetCursorScreenPos();
    const float w = ImGui::GetContentRegionAvail().x;
    ImGui::Dummy(ImVec2(w, 14.0f));
    ImDrawList* d = ImGui::GetWindowDrawList();
    const ImU32 colours[3] = {IM_COL32(120, 80, 60, 255), IM_COL32(240, 140, 80, 255),
                              IM_COL32(255, 255, 255, 255)};
    float x = o.x;
    for (int k = 0; k < 3; ++k) {
        const float part = w * parts[k] / total;
        d->AddRectFilled(ImVec2(x, o.y), ImVec2(x + part, o.y + 12.0f), colours[k]);
        x += part;
    }
    ImGui::Text("ambient %.0f%%  diffuse %.0f%%  specular %.0f%%", 100 * parts.x / total,
                100 * parts.y / total, 100 * parts.z / total);
    record(c, "inspect/shares");
    if (l.maps) {
        // The Lighting maps chapter's figures: where the maps are sampled, at which level, and
        // what they gave (the texels before a grid copy's tint).
        const MapLedger& m = *l.maps;
        ImGui::Text("maps: uv %.4f %.4f  level of detail %.2f", m.uv.x, m.uv.y, m.levelOfDetail);
        record(c, "inspect/maps");
        v3("diffuse texel", m.texels.diffuse);
        v3("specular texel", m.texels.specular);
        v3("emission texel", m.texels.emission);
    }
    v3("unclamped", l.colorUnclamped);
    if (l.gouraud) v3("gouraud err", l.colorUnclamped - l.fragmentColor);
    if (r.viewSpace) {
        // Exercise 3: the image is the same, the numbers the shader works with are not.
        const auto& vs = *r.viewSpace;
        ImGui::TextUnformatted("in view space, as the shader sees them:");
        record(c, "inspect/view-space");
        group = "view/";
        v3(" lightPos", vs.lightPosition);
        v3(" viewPos", vs.viewPos);
        v3(" FragPos", vs.ledger.position);
        v3(" N", vs.ledger.normal, ModelVector::N);
        if (!vs.ledger.lights.empty()) v3(" L", vs.ledger.lights[0].toLight, ModelVector::L);
        group.clear();
        ImGui::TextUnformatted(" normal matrix (view * model):");
        for (int row = 0; row < 3; ++row) {
            ImGui::Text("   %8.4f %8.4f %8.4f", vs.normalMatrix[0][row], vs.normalMatrix[1][row],
                        vs.normalMatrix[2][row]);
            record(c, "inspect/normal-matrix/" + std::to_string(row));
        }
    }
    lobePlot(l, l.material, s.scene.shading.specular == SpecularModel::Blinn);
    record(c, "inspect/lobe");
}

void splitSection(LabState& s, const PanelContext& c) {
    const bool open =
        ImGui::CollapsingHeader(std::string(panelSection(PanelSection::Split).title).c_str());
    record(c, "split/header");
    if (open) recordOpen(c, "split");
    if (!open) return;
    SplitView& v = s.split;
    bool on = v.on;
    if (ImGui::Checkbox("split view", &on)) toggleSplit(s);
    record(c, "split/on");
    ImGui::SliderFloat("divider", &v.divider, 0.05f, 0.95f, "%.2f", kClamp);
    ImGui::TextUnformatted("right of the divider:");
    const auto current = shorthandOf(v.right);
    for (const ShadingShorthand& h : kShadingShorthands) {
        if (&h != &kShadingShorthands[0]) ImGui::SameLine();
        const bool active = current && *current == h.name;
        if (ImGui::RadioButton((std::string(h.name) + "##split").c_str(), active)) {
            applyShorthand(v.right, h);
        }
        record(c, "split/shorthand/" + std::string(h.name));
    }
    auto combo = [&](const char* label, auto& value, const auto& names) {
        const std::string shown(names[static_cast<std::size_t>(value)]);
        if (ImGui::BeginCombo(label, shown.c_str())) {
            for (std::size_t i = 0; i < names.size(); ++i) {
                if (ImGui::Selectable(std::string(names[i]).c_str(),
                                      static_cast<std::size_t>(value) == i)) {
                    value = static_cast<std::remove_reference_t<decltype(value)>>(i);
                }
            }
            ImGui::EndCombo();
        }
    };
    combo("view##split", v.right.view, kTermViewNames);
    combo("mistake##split", v.right.mistake, kMistakeNames);
    ImGui::Checkbox("difference (heat map)", &v.difference);
    record(c, "split/difference");
    if (v.difference) {
        ImGui::SliderFloat("amplify", &v.amplify, 1.0f, SplitView::kMaxAmplify, "%.0fx", kClamp);
    }
}

// A text field over a std::string (Dear ImGui edits a fixed buffer).
void fileField(const PanelContext& c, const char* label, const char* hint, std::string& value) {
    char buf[1024];
    const std::size_t n = std::min(value.size(), sizeof buf - 1);
    value.copy(buf, n);
    buf[n] = '\0';
    if (ImGui::InputTextWithHint(label, hint, buf, sizeof buf)) value = buf;
    record(c, std::string("exercise/") + label);
}

// Your own chapter code: the two files drawn instead of phonglab's shading, checked against an
// exercise after each save, the verdict and the diagnosis, the first failing scene on demand.
void exerciseSection(LabState& s, const LabStats& st, LabRequests& r, const PanelContext& c) {
    if (!section(c, PanelSection::Exercise,
                 s.exercise.exercise >= 0 || s.scene.program.has_value())) {
        return;
    }
    ExerciseChoice& e = s.exercise;
    const char* none = "(none: draw only)";
    const std::string shown =
        e.exercise < 0 ? none : Exercise(static_cast<std::size_t>(e.exercise)).name();
    if (ImGui::BeginCombo("exercise", shown.c_str())) {
        if (ImGui::Selectable(none, e.exercise < 0)) e.exercise = -1;
        for (std::size_t i = 0; i < exerciseRows().size(); ++i) {
            const std::string name(exerciseRows()[i].name);
            if (ImGui::Selectable(name.c_str(), e.exercise == static_cast<int>(i))) {
                e.exercise = static_cast<int>(i);
                r.checkExercise = true;
            }
            record(c, "exercise/choose/" + name);
        }
        ImGui::EndCombo();
    }
    record(c, "exercise/exercise");
    if (e.exercise >= 0) {
        ImGui::TextWrapped(
            "%s", std::string(Exercise(static_cast<std::size_t>(e.exercise))->meaning).c_str());
    }
    fileField(c, "vertex", "mine.vert", e.vertexField);
    fileField(c, "fragment", "mine.frag", e.fragmentField);
    if (button(c, "use these files")) r.useProgramFiles = true;
    if (s.scene.program) {
        ImGui::SameLine();
        if (button(c, "phonglab's shading")) r.dropProgram = true;
        ImGui::TextDisabled("drawing your program; a save rebuilds it");
        if (s.scene.shading.gamma != Gamma::Linear) {
            ImGui::TextWrapped("gamma srgb is left out: your program writes its colour as it is");
            record(c, "exercise/gamma note");
        }
    }
    const ExerciseStatus& x = st.exercise;
    if (!x.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", x.error.c_str());
    if (e.exercise < 0 || !s.scene.program) {
        ImGui::TextDisabled("pick an exercise and use your files: each save is checked");
        return;
    }
    if (button(c, "check now")) r.checkExercise = true;
    ImGui::SameLine();
    if (x.running) {
        ImGui::TextUnformatted("checking...");
    } else if (x.done) {
        ImGui::TextColored(x.passed ? ImVec4(0.5f, 1, 0.5f, 1) : ImVec4(1, 0.45f, 0.4f, 1), "%s",
                           x.passed ? "PASSED" : "FAILED");
    }
    if (!x.done) return;
    ImGui::TextWrapped("%s", x.verdict.c_str());
    ImGui::TextWrapped("your constants: %s", x.constants.c_str());
    if (!x.diagnosis.empty()) {
        ImGui::TextColored(ImVec4(1, 0.75f, 0.4f, 1), "diagnosis:");
        ImGui::TextWrapped("%s", x.diagnosis.c_str());
        if (!x.pixel.empty()) ImGui::TextWrapped("%s", x.pixel.c_str());
        if (button(c, "show the first failing scene")) r.showFailingScene = true;
        ImGui::TextDisabled("(split: yours | the reference; tick difference for the heat map)");
    }
    for (const std::string& h : x.hints) ImGui::TextWrapped("hint: %s", h.c_str());
    if (ImGui::BeginTable("scenes", 3, ImGuiTableFlags_SizingStretchProp)) {
        for (const SceneVerdict& v : x.scenes) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextColored(v.passed ? ImVec4(0.6f, 0.9f, 0.6f, 1) : ImVec4(1, 0.45f, 0.4f, 1),
                               "%s", v.passed ? "pass" : "FAIL");
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(v.name.c_str());
            ImGui::TableNextColumn();
            ImGui::Text("%3d %.2f", v.max, v.mean);
        }
        ImGui::EndTable();
    }
}

void statsSection(const LabStats& st, const PanelContext& c) {
    if (!section(c, PanelSection::Stats)) return;
    if (st.gpuFrameMs >= 0.0) {
        ImGui::Text("frame %.2f ms CPU, %.3f ms GPU, %.0f fps", st.cpuFrameMs, st.gpuFrameMs,
                    st.fps);
    } else {
        ImGui::Text("frame %.2f ms CPU, ? ms GPU, %.0f fps", st.cpuFrameMs, st.fps);
    }
    if (st.renderer.find("llvmpipe") != std::string::npos) {
        // llvmpipe rasterizes when it flushes, outside the queries' span.
        ImGui::TextDisabled("(llvmpipe: GPU time excludes its rasterization)");
    }
    ImGui::Text("panel drawn in %ld frames (else its picture)", st.panelRedraws);
    record(c, "stats/panel");
    ImGui::TextWrapped("%s", st.renderer.c_str());
    ImGui::TextWrapped("OpenGL %s", st.version.c_str());
    if (st.shaderReloads > 0) {
        ImGui::Text("shaders reloaded %d times, the last in %.0f ms", st.shaderReloads,
                    st.shaderReloadMs);
    }
}

}  // namespace

ImDrawList* drawPanel(LabState& s, const LabStats& stats, LabRequests& r, const PanelContext& c) {
    const ImGuiIO& io = ImGui::GetIO();
    // A column of its own on the left: the 3D view beside it is never covered.
    ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(kPanelWidth, io.DisplaySize.y), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(1.0f);
    if (!ImGui::Begin(
            "phonglab  (Tab hides, F1 keys)", nullptr,
            ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse)) {
        ImGui::End();
        return nullptr;
    }
    ImDrawList* const list = ImGui::GetWindowDrawList();
    ImGui::PushItemWidth(-120.0f);  // room for the labels on the right
    if (button(c, "reset")) r.reset = true;
    ImGui::SameLine();
    if (button(c, "screenshot (F12)")) r.screenshot = true;
    ImGui::SameLine();
    if (button(c, "copy command")) r.copyCommand = true;
    if (button(c, "save scene (Ctrl+S)")) r.saveScene = true;
    ImGui::SameLine();
    ImGui::Text("%.2f ms/frame, %.0f fps", stats.cpuFrameMs, stats.fps);
    record(c, "stats/fps");
    // Where the learner compares: the seed's values (the defaults) or LearnOpenGL's code's.
    ImGui::TextUnformatted("preset:");
    for (std::size_t i = 0; i < kPresets.size(); ++i) {
        ImGui::SameLine();
        const char* label = kPresets[i].name == "seed" ? "the seed's" : "LearnOpenGL's code";
        if (button(c, label)) {
            applyPreset(s.scene, i);
            r.cameraSet = true;
        }
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("%s", std::string(kPresets[i].meaning).c_str());
    }
    // Scenes where a switch that changes nothing in the default view shows.
    ImGui::TextUnformatted("demos:");
    ImGui::PushID("demos");  // "gouraud" is a shading's radio button's label too
    // The buttons wrap onto a new line where the next would run out of the panel's column.
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    for (std::size_t i = 0; i < kDemoScenes.size(); ++i) {
        const std::string name(kDemoScenes[i].name);
        const float width =
            ImGui::CalcTextSize(name.c_str()).x + 2.0f * ImGui::GetStyle().FramePadding.x;
        if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width <= right) {
            ImGui::SameLine();
        }
        if (button(c, name.c_str())) r.demo = i;
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("%s", std::string(kDemoScenes[i].shows).c_str());
    }
    ImGui::PopID();
    if (!s.lastScreenshot.empty()) ImGui::TextWrapped("saved %s", s.lastScreenshot.c_str());
    if (!s.lastSceneFile.empty()) ImGui::TextWrapped("scene %s", s.lastSceneFile.c_str());
    if (!s.lastCommand.empty()) ImGui::TextWrapped("copied: %s", s.lastCommand.c_str());
    if (!s.lastError.empty()) {
        ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", s.lastError.c_str());
    }
    if (!c.refused.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 120, 100, 255));
        ImGui::TextWrapped("%s", c.refused.c_str());
        ImGui::PopStyleColor();
        record(c, "scene/refused");
    }
    if (!s.lastNote.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.85f, 0.45f, 1));
        ImGui::TextWrapped("%s", s.lastNote.c_str());
        ImGui::PopStyleColor();
        if (s.noteDemo) {
            const std::string label = "open demo " + std::string(kDemoScenes.at(*s.noteDemo).name);
            if (button(c, label.c_str())) r.demo = *s.noteDemo;
        }
    }
    ImGui::Separator();
    for (const PanelSectionRow& row : kPanelSections) {  // in the lab model's order
        switch (row.section) {
            case PanelSection::Inspect:
                inspectSection(s, stats, r, c);
                break;
            case PanelSection::Exercise:
                exerciseSection(s, stats, r, c);
                break;
            case PanelSection::Split:
                splitSection(s, c);
                break;
            case PanelSection::Materials:
                materialsSection(s, c);
                break;
            case PanelSection::Shading:
                shadingSection(s, c);
                break;
            case PanelSection::Lights:
                lightsSection(s, c);
                break;
            case PanelSection::Objects:
                objectsSection(s, c);
                break;
            case PanelSection::View:
                viewSection(s, r, c);
                break;
            case PanelSection::Stats:
                statsSection(stats, c);
                break;
        }
    }
    ImGui::PopItemWidth();
    ImGui::End();
    return list;
}

void drawHelpOverlay(LabState& s, const PanelContext& c) {
    if (!s.view.showHelp) return;
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.9f);
    if (ImGui::Begin("keys (F1 closes)", &s.view.showHelp,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
        // Tabs rather than one list: the keys and the exercises together are taller than the
        // default window (600 pixels), and a key list with a scrollbar hides its end.
        if (ImGui::BeginTabBar("help")) {
            const bool keys = ImGui::BeginTabItem("keys");
            record(c, "help/tab/keys");
            if (keys) {
                if (ImGui::BeginTable("keys", 2)) {
                    for (const KeyBinding& k : keyBindings()) {
                        ImGui::TableNextRow();
                        ImGui::TableNextColumn();
                        ImGui::TextUnformatted(k.keys.data(), k.keys.data() + k.keys.size());
                        ImGui::TableNextColumn();
                        ImGui::TextUnformatted(k.action.data(), k.action.data() + k.action.size());
                        record(c, "help/key/" + std::string(k.keys));
                    }
                    ImGui::EndTable();
                }
                ImGui::EndTabItem();
            }
            const bool exercises = ImGui::BeginTabItem("the chapter's exercises");
            record(c, "help/tab/exercises");
            if (exercises) {
                if (ImGui::BeginTable("exercises", 2)) {
                    for (const ExerciseGuide& g : exerciseGuides()) {
                        ImGui::TableNextRow();
                        ImGui::TableNextColumn();
                        ImGui::TextUnformatted(g.exercise.data(),
                                               g.exercise.data() + g.exercise.size());
                        ImGui::TableNextColumn();
                        ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 420.0f);
                        ImGui::TextUnformatted(g.how.data(), g.how.data() + g.how.size());
                        ImGui::PopTextWrapPos();
                        record(c, "help/exercise/" + std::string(g.exercise.substr(0, 1)));
                    }
                    ImGui::EndTable();
                }
                ImGui::EndTabItem();
            }
            ImGui::EndTabBar();
        }
    }
    ImGui::End();
}

}  // namespace phonglab
