// Panel widgets from the schema, grouped as the chapter introduces them.
#include "app/lab_panel.h"

#include "app/panel_widgets.h"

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
#include "lighting/learner_lights.h"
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

void shadingSection(LabState& s, const PanelContext& c) {
    if (!section(c, PanelSection::Shading)) return;
    // The shorthands as buttons that set three axes at once; the axes follow.
    const auto current = shorthandOf(s.scene.shading);
    for (const ShadingShorthand& h : kShadingShorthands) {
        if (&h != &kShadingShorthands[0]) sameLineIfFits(std::string(h.name));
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

void materialsSection(LabState& s, const LabStats& st, const PanelContext& c) {
    if (!section(c, PanelSection::Materials)) {
        return;
    }
    if (st.programsOwnStrengths) {
        // Your program's constants are its source's: these sliders draw phonglab's image (the
        // split's other half, the check's reference) but not yours.
        ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 210, 120, 255));
        const std::string found = st.exercise.done && !st.exercise.constants.empty()
                                      ? " The check found yours: " + st.exercise.constants + "."
                                      : "";
        ImGui::TextWrapped(
            "Your program has its own strengths and shininess: the ambient, diffuse, specular "
            "and shininess below do not reach it.%s",
            found.c_str());
        ImGui::PopStyleColor();
        record(c, "materials/own strengths");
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
    if (!s.mapError.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 120, 100, 255));
        ImGui::TextWrapped("%s", s.mapError.c_str());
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
    // Each light as the chapters' structs name it (dirLight, pointLights[0], spotLight), so that
    // its terms read as the learner's program's members.
    const std::vector<LightKind> kinds = lightKinds(s.scene);
    for (std::size_t i = 0; i < s.scene.lights.size(); ++i) {
        const std::string path = "lights/" + std::to_string(i) + "/";
        ImGui::PushID(static_cast<int>(i) + 1000);
        const std::string label = "light " + std::to_string(i) + ": " + learnerLightName(kinds, i) +
                                  "###light" + std::to_string(i);
        if (ImGui::TreeNodeEx(label.c_str(), i == 0 ? ImGuiTreeNodeFlags_DefaultOpen : 0)) {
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
    if (!s.meshError.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 120, 100, 255));
        ImGui::TextWrapped("%s", s.meshError.c_str());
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
        if (&h != &kShadingShorthands[0]) sameLineIfFits(std::string(h.name) + "##split");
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
                materialsSection(s, stats, c);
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
