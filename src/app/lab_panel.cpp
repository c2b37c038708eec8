// Panel widgets, grouped as the chapter introduces them.
#include "app/lab_panel.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <imgui.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "app/key_bindings.h"
#include "geometry/cube.h"
#include "geometry/mesh_kind.h"
#include "lighting/normal_matrix.h"

namespace phonglab {

namespace {

constexpr float kTwoPi = 6.2831853f;
constexpr float kMaxCoordinate = 1.0e4f;  // what `render` accepts, so a copied command is valid
// Dear ImGui 1.86 clamps a value typed with Ctrl+click only with this flag.
constexpr ImGuiSliderFlags kClamp = ImGuiSliderFlags_AlwaysClamp;

glm::vec3 clamped(const glm::vec3& v, float lo, float hi) {
    return glm::clamp(v, glm::vec3(lo), glm::vec3(hi));
}

void lightingSection(LabState& s) {
    if (!ImGui::CollapsingHeader("Lighting (exercise 2)", ImGuiTreeNodeFlags_DefaultOpen)) return;
    PhongParams& p = s.scene.phong;
    ImGui::SliderFloat("ambient", &p.ambientStrength, 0.0f, 2.0f, "%.3f", kClamp);
    ImGui::SliderFloat("diffuse", &p.diffuseStrength, 0.0f, 2.0f, "%.3f", kClamp);
    ImGui::SliderFloat("specular", &p.specularStrength, 0.0f, 2.0f, "%.3f", kClamp);
    ImGui::SliderFloat("shininess", &p.shininess, 1.0f, 1024.0f, "%.1f",
                       ImGuiSliderFlags_Logarithmic | kClamp);
    // Typed colour values are not clamped by Dear ImGui; keep them to what `render` accepts.
    ImGui::ColorEdit3("light colour", &s.scene.light.color.x, ImGuiColorEditFlags_Float);
    s.scene.light.color = clamped(s.scene.light.color, 0.0f, 10.0f);
    ImGui::ColorEdit3("object colour", &s.scene.objectColor.x, ImGuiColorEditFlags_Float);
    s.scene.objectColor = clamped(s.scene.objectColor, 0.0f, 1.0f);
    ImGui::Checkbox("specular guard", &p.specularGuard);
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("no highlight where N.L <= 0; off is the chapter's exact formula");
    }
}

void shadingSection(LabState& s) {
    if (!ImGui::CollapsingHeader("Shading (exercises 3, 4)", ImGuiTreeNodeFlags_DefaultOpen)) {
        return;
    }
    int model = static_cast<int>(s.scene.shading);
    for (std::size_t i = 0; i < kShadingModelNames.size(); ++i) {
        if (i > 0) ImGui::SameLine();
        ImGui::RadioButton(std::string(kShadingModelNames[i]).c_str(), &model, static_cast<int>(i));
    }
    s.scene.shading = static_cast<ShadingModel>(model);
    int space = static_cast<int>(s.scene.space);
    ImGui::RadioButton("world space", &space, 0);
    ImGui::SameLine();
    ImGui::RadioButton("view space", &space, 1);
    s.scene.space = static_cast<LightingSpace>(space);
}

void lightSection(LabState& s) {
    if (!ImGui::CollapsingHeader("Light (exercise 1)", ImGuiTreeNodeFlags_DefaultOpen)) return;
    LightAnimationState& a = s.animation;
    if (a.onPath) {
        ImGui::DragFloat("z of the path", &s.scene.light.position.z, 0.01f, -kMaxCoordinate,
                         kMaxCoordinate, "%.3f", kClamp);
        const glm::vec3 p = effectiveLightPosition(s.scene);
        ImGui::Text("position (%.2f, %.2f, %.2f)", p.x, p.y, p.z);
    } else {
        ImGui::DragFloat3("position", &s.scene.light.position.x, 0.01f, -kMaxCoordinate,
                          kMaxCoordinate, "%.3f", kClamp);
    }
    ImGui::Checkbox("on the sin/cos path", &a.onPath);
    ImGui::SameLine();
    if (ImGui::Button(a.playing ? "pause" : "play")) {
        a.playing = !a.playing;
        if (a.playing) a.onPath = true;
    }
    ImGui::SliderFloat("speed", &a.speed, 0.0f, 4.0f, "%.3f", kClamp);
    float t = static_cast<float>(std::fmod(a.time, 2.0 * kTwoPi));
    if (t < 0.0f) t += 2.0f * kTwoPi;
    // One period of the path: sin T repeats every 2 pi, sin T/2 every 4 pi.
    if (ImGui::SliderFloat("time", &t, 0.0f, 2.0f * kTwoPi, "%.2f s", kClamp)) {
        a.time = t;
        a.onPath = true;
    }
    ImGui::Checkbox("show the light cube", &s.scene.showLightCube);
}

void objectSection(LabState& s) {
    if (!ImGui::CollapsingHeader("Object")) return;
    int mesh = static_cast<int>(s.scene.mesh);
    ImGui::RadioButton("cube", &mesh, 0);
    ImGui::SameLine();
    ImGui::RadioButton("sphere (smooth normals)", &mesh, 1);
    s.scene.mesh = static_cast<MeshKind>(mesh);
    ObjectTransform& t = s.scene.object;
    ImGui::DragFloat3("translate", &t.translate.x, 0.01f, -kMaxCoordinate, kMaxCoordinate, "%.3f",
                      kClamp);
    ImGui::SliderFloat("rotate (deg)", &t.rotateDegrees, -180.0f, 180.0f, "%.3f", kClamp);
    ImGui::DragFloat3("axis", &t.rotateAxis.x, 0.01f, -kMaxCoordinate, kMaxCoordinate, "%.3f",
                      kClamp);
    if (glm::length(t.rotateAxis) < 1e-6f) t.rotateAxis = {0.0f, 1.0f, 0.0f};
    ImGui::DragFloat3("scale", &t.scale.x, 0.01f, 0.001f, 1000.0f, "%.3f", kClamp);
    ImGui::Checkbox("use the normal matrix", &s.scene.useNormalMatrix);
    const NormalMatrixError e = normalMatrixError(s.scene);
    ImGui::TextWrapped("without it, normals of this %s tilt by up to %.2f deg",
                       std::string(name(s.scene.mesh)).c_str(), e.drawnMeshDegrees);
    if (s.scene.mesh == MeshKind::Cube) {
        ImGui::TextWrapped(
            "(the cube's axis-aligned normals survive translate * rotate * "
            "scale; a slanted direction would tilt by %.2f deg: try the sphere)",
            e.allDirectionsDegrees);
    }
}

void viewSection(LabState& s, const PanelContext& c) {
    if (!ImGui::CollapsingHeader("View")) return;
    ImGui::ColorEdit3("background", &s.scene.background.x, ImGuiColorEditFlags_Float);
    s.scene.background = clamped(s.scene.background, 0.0f, 1.0f);
    ImGui::SliderFloat("fov", &s.scene.camera.fovDegrees, 1.0f, 90.0f, "%.3f", kClamp);
    int mode = static_cast<int>(s.cameraMode);
    ImGui::RadioButton("fly camera", &mode, 0);
    ImGui::SameLine();
    ImGui::RadioButton("orbit camera", &mode, 1);
    s.cameraMode = static_cast<CameraMode>(mode);
    ImGui::Checkbox("wireframe", &s.wireframe);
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

void statsSection(const LabStats& st) {
    if (!ImGui::CollapsingHeader("Stats")) return;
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
    ImGui::TextWrapped("%s", st.renderer.c_str());
    ImGui::TextWrapped("OpenGL %s", st.version.c_str());
}

}  // namespace

NormalMatrixError normalMatrixError(const Scene& scene) {
    static const std::vector<glm::vec3> directions = [] {
        std::vector<glm::vec3> d;
        for (int x = -1; x <= 1; ++x) {
            for (int y = -1; y <= 1; ++y) {
                for (int z = -1; z <= 1; ++z) {
                    if (x != 0 || y != 0 || z != 0) d.push_back(glm::normalize(glm::vec3(x, y, z)));
                }
            }
        }
        return d;
    }();
    // Each mesh's distinct normals, found once: the panel asks every frame, and the sphere's
    // 2880 vertices share a few hundred normals.
    static const std::array<std::vector<glm::vec3>, kMeshKindNames.size()> meshNormals = [] {
        std::array<std::vector<glm::vec3>, kMeshKindNames.size()> all;
        for (std::size_t k = 0; k < all.size(); ++k) {
            for (const Vertex& v : meshVertices(static_cast<MeshKind>(k))) {
                if (std::find(all[k].begin(), all[k].end(), v.normal) == all[k].end()) {
                    all[k].push_back(v.normal);
                }
            }
        }
        return all;
    }();
    const glm::mat4 model = modelMatrix(scene.object);
    return {maxNormalAngleErrorDegrees(model, meshNormals[static_cast<std::size_t>(scene.mesh)]),
            maxNormalAngleErrorDegrees(model, directions)};
}

void drawPanel(LabState& s, const LabStats& stats, LabRequests& r, const PanelContext& c) {
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    // Grows and shrinks as sections open and close, never taller than the window.
    const float maxHeight = std::max(100.0f, ImGui::GetIO().DisplaySize.y - 20.0f);
    ImGui::SetNextWindowSizeConstraints(ImVec2(350, 0), ImVec2(350, maxHeight));
    ImGui::SetNextWindowBgAlpha(0.85f);
    // In a small window the open panel would hide the whole view: start it folded there.
    ImGui::SetNextWindowCollapsed(ImGui::GetIO().DisplaySize.x < 640.0f, ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("phonglab  (Tab hides, F1 keys)", nullptr,
                      ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        return;
    }
    ImGui::PushItemWidth(-110.0f);  // room for the labels on the right
    lightingSection(s);
    shadingSection(s);
    lightSection(s);
    objectSection(s);
    viewSection(s, c);
    statsSection(stats);
    ImGui::Separator();
    ImGui::Text("%.2f ms/frame, %.0f fps", stats.cpuFrameMs, stats.fps);
    if (ImGui::Button("reset")) r.reset = true;
    ImGui::SameLine();
    if (ImGui::Button("screenshot (F12)")) r.screenshot = true;
    ImGui::SameLine();
    if (ImGui::Button("copy command")) r.copyCommand = true;
    if (!s.lastScreenshot.empty()) ImGui::TextWrapped("saved %s", s.lastScreenshot.c_str());
    if (!s.lastCommand.empty()) ImGui::TextWrapped("copied: %s", s.lastCommand.c_str());
    if (!s.lastError.empty())
        ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", s.lastError.c_str());
    ImGui::PopItemWidth();
    ImGui::End();
}

void drawHelpOverlay(LabState& s) {
    if (!s.view.showHelp) return;
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.9f);
    if (ImGui::Begin("keys (F1 closes)", &s.view.showHelp,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
        if (ImGui::BeginTable("keys", 2)) {
            for (const KeyBinding& k : keyBindings()) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(k.keys.data(), k.keys.data() + k.keys.size());
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(k.action.data(), k.action.data() + k.action.size());
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

}  // namespace phonglab
