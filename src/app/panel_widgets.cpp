// The panel's widgets from the schema.
#include "app/panel_widgets.h"

#include <cstdio>
#include <map>
#include <tuple>
#include <type_traits>

#include "geometry/mesh_spec.h"
#include "image/map_source.h"

namespace phonglab {

namespace {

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

}  // namespace

void record(const PanelContext& c, const std::string& name) {
    if (c.layout != nullptr) c.layout->recordLastItem(name);
}

void recordOpen(const PanelContext& c, const std::string& name) {
    if (c.layout == nullptr) return;
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    c.layout->recordRect("open/" + name, a.x, a.y, b.x, b.y);
}

bool section(const PanelContext& c, PanelSection which, bool open) {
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

void sceneParamsOf(LabState& s, PanelSection section, const PanelContext& c) {
    for (const Param<Scene>& p : sceneParams()) {
        if (sceneParamSection(p.group, p.spec.key) != section) continue;
        if (p.spec.widget == Widget::None && section != PanelSection::Objects) continue;
        paramWidget(p, s.scene, p.group.empty() ? std::string() : std::string(p.group) + "/", c);
    }
}

template void paramWidget(const Param<Scene>&, Scene&, const std::string&, const PanelContext&);
template void paramWidget(const Param<Light>&, Light&, const std::string&, const PanelContext&);
template void paramWidget(const Param<MaterialSpec>&, MaterialSpec&, const std::string&,
                          const PanelContext&);
template void paramWidget(const Param<Object>&, Object&, const std::string&, const PanelContext&);

void sameLineIfFits(const std::string& label) {
    const ImGuiStyle& style = ImGui::GetStyle();
    const float width = ImGui::GetFrameHeight() + style.ItemInnerSpacing.x +
                        ImGui::CalcTextSize(label.c_str(), nullptr, true).x;
    const float limit = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    if (ImGui::GetItemRectMax().x + style.ItemSpacing.x + width <= limit) ImGui::SameLine();
}

}  // namespace phonglab
