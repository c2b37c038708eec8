// The Exercise section: the learner's two files drawn instead of phonglab's shading, checked
// against an exercise after each save, the verdict and the diagnosis.
#include <algorithm>
#include <array>
#include <cmath>

#include <imgui.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "app/panel_widgets.h"
#include "exercise/exercise.h"
#include "lab/lab_controller.h"

namespace phonglab {

namespace {

// A text field over a std::string (Dear ImGui edits a fixed buffer).
void fileField(const PanelContext& c, const char* label, const char* hint, std::string& value) {
    char buf[1024];
    const std::size_t n = std::min(value.size(), sizeof buf - 1);
    value.copy(buf, n);
    buf[n] = '\0';
    if (ImGui::InputTextWithHint(label, hint, buf, sizeof buf)) value = buf;
    record(c, std::string("exercise/") + label);
}

}  // namespace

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
    if (!x.line.empty() && x.line != x.diagnosis) {
        ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "first wrong line:");
        ImGui::TextWrapped("%s", x.line.c_str());
        record(c, "exercise/line");
    }
    if (!x.diagnosis.empty()) {
        ImGui::TextColored(ImVec4(1, 0.75f, 0.4f, 1), "diagnosis:");
        ImGui::TextWrapped("%s", x.diagnosis.c_str());
        if (!x.pixel.empty()) ImGui::TextWrapped("%s", x.pixel.c_str());
        if (button(c, "show the first failing scene")) r.showFailingScene = true;
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
        ImGui::TextWrapped("(split: yours | the reference; tick difference for the heat map)");
        ImGui::PopStyleColor();
        record(c, "exercise/split hint");
    }
    for (const std::string& h : x.hints) ImGui::TextWrapped("hint: %s", h.c_str());
    // The verdict and the figures as wide as they are, the scene's name wrapped between: no
    // number is cut.
    if (ImGui::BeginTable("scenes", 3)) {
        ImGui::TableSetupColumn("verdict", ImGuiTableColumnFlags_WidthFixed);
        ImGui::TableSetupColumn("scene", ImGuiTableColumnFlags_WidthStretch);
        ImGui::TableSetupColumn("max mean", ImGuiTableColumnFlags_WidthFixed);
        for (std::size_t i = 0; i < x.scenes.size(); ++i) {
            const SceneVerdict& v = x.scenes[i];
            const std::string row = "exercise/scenes/" + std::to_string(i) + "/";
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextColored(v.passed ? ImVec4(0.6f, 0.9f, 0.6f, 1) : ImVec4(1, 0.45f, 0.4f, 1),
                               "%s", v.passed ? "pass" : "FAIL");
            record(c, row + "verdict");
            ImGui::TableNextColumn();
            ImGui::TextWrapped("%s", v.name.c_str());
            record(c, row + "name");
            ImGui::TableNextColumn();
            ImGui::Text("%3d %.2f", v.max, v.mean);
            record(c, row + "figures");
        }
        ImGui::EndTable();
    }
}

}  // namespace phonglab
