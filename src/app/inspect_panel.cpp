// The Inspect section: the inspected point's ledger, the CPU reference's beside the shader's,
// its vectors and the lobe plot.
#include <algorithm>
#include <array>
#include <cmath>

#include <imgui.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "app/panel_widgets.h"
#include "lab/lab_controller.h"
#include "lighting/lobe.h"
#include "lighting/vector_colours.h"
#include "scene/lighting_frame.h"

namespace phonglab {

namespace {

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

// Your program at the pixel, line by line: each line's code, then its variable, yours and what
// it should be; the first wrong line red, those that follow from it orange.
void linesTable(const LineTable& t, const PanelContext& c) {
    if (!t.unavailable.empty()) {
        ImGui::TextWrapped("your program line by line: %s", t.unavailable.c_str());
        record(c, "inspect/lines");
        return;
    }
    ImGui::Text("your program line by line at (%d, %d), matched over %d pixels:", t.x, t.y,
                t.points);
    record(c, "inspect/lines");
    for (const VariableRow& v : t.variables) {
        const ImVec4 colour = v.first                ? ImVec4(1.0f, 0.4f, 0.35f, 1)
                              : v.followsFrom > 0    ? ImVec4(1.0f, 0.7f, 0.35f, 1)
                              : statusFine(v.status) ? ImVec4(0.75f, 0.9f, 0.75f, 1)
                                                     : ImVec4(0.9f, 0.9f, 0.6f, 1);
        const std::string key = v.stage + "/" + std::to_string(v.line) + "/" + v.variable +
                                (v.occurrence > 0 ? "#" + std::to_string(v.occurrence + 1) : "");
        // A built-in's value inside a line follows the line's code, indented.
        if (!v.part) {
            ImGui::TextColored(colour, "%s %d%s  %s", v.stage == "vertex" ? "vs" : "fs", v.line,
                               v.first ? "  <- first wrong" : "", v.code.c_str());
            record(c, "inspect/line/" + key);
        }
        ImGui::PushTextWrapPos(0.0f);
        std::string what = (v.part ? "      " : "    ") + v.variable + " = " + valueText(v.yours);
        if (!v.expected.empty() && !statusFine(v.status)) {
            what += ", expected " + valueText(v.expected);
        }
        what += ": " + v.relation;
        if (v.followsFrom > 0) what += " (follows from line " + std::to_string(v.followsFrom) + ")";
        ImGui::TextDisabled("%s", what.c_str());
        record(c, "inspect/line/" + key + "/value");
        // The vertex stage's value at each corner, before the interpolation.
        if (const std::string corners = cornersText(v); !corners.empty()) {
            ImGui::TextDisabled("      %s", corners.c_str());
            record(c, "inspect/line/" + key + "/corners");
        }
        ImGui::PopTextWrapPos();
    }
}

}  // namespace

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
        if (st.lines) linesTable(*st.lines, c);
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

}  // namespace phonglab
