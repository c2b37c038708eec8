// The page's Exercise section: the learner's two shaders built from the editors and checked.
#include "web/web_lab.h"

namespace phonglab::web {}  // namespace phonglab::web

using namespace phonglab;
using namespace phonglab::web;

extern "C" {

// The editors' program: both texts built (GLSL 330 core as the chapter writes it, printed as
// 300 es from glslang's tree, with the traced programs of the line analysis), drawing the lit
// objects from the next frame; "" then, else the compiler's message ("vertex shader:12:5: ..."
// and the line). Both empty: back to phonglab's shading. A program
// that does not build leaves the last good one drawing.
EMSCRIPTEN_KEEPALIVE const char* pl_program(const char* vertex, const char* fragment) {
    const Touch touch;
    WebLab& l = lab();
    const std::string v = vertex, f = fragment;
    if (v.empty() && f.empty()) {
        l.learner.reset();
        l.trace.reset();
        return give("");
    }
    try {
        const LearnerShaderFiles files{"vertex shader", "fragment shader"};
        l.learner.emplace(LearnerProgram::fromSource(files, v, f, /*es=*/true));
        l.trace.emplace(LearnerTrace::build(files, v, f, /*es=*/true));
        std::string warnings;
        for (const std::string& w : l.learner->warnings()) warnings += "warning: " + w + "\n";
        return give(warnings);
    } catch (const std::exception& e) {
        return give(e.what());
    }
}

// The exercises `check` grades, in the command line's order: [{name, meaning}].
EMSCRIPTEN_KEEPALIVE const char* pl_exercises() {
    nlohmann::json out = nlohmann::json::array();
    for (const ExerciseRow& r : exerciseRows()) {
        out.push_back({{"name", std::string(r.name)}, {"meaning", std::string(r.meaning)}});
    }
    return give(jsonText(out));
}

// The exercise's starter files, as `phonglab exercise start` writes them: {vertex, fragment}.
EMSCRIPTEN_KEEPALIVE const char* pl_starter(const char* exercise) {
    const auto e = exerciseNamed(exercise);
    if (!e) return give("{}");
    const ExerciseStarter s = exerciseStarter(*e);
    return give(jsonText(
        nlohmann::json{{"vertex", std::string(s.vertex)}, {"fragment", std::string(s.fragment)}}));
}

// `phonglab check EXERCISE` on the editors' program: the same battery drawn here (WebGL2), the
// same grading against the CPU reference, the same JSON as `check --json` (no render commands:
// the page has no files); {"error"} when there is nothing to check.
EMSCRIPTEN_KEEPALIVE const char* pl_check(const char* exercise) {
    const Touch touch;
    WebLab& l = lab();
    const auto e = exerciseNamed(exercise);
    if (!e) {
        return give(
            jsonText(nlohmann::json{{"error", "no exercise \"" + std::string(exercise) +
                                                  "\"; expected one of " + exerciseListText()}}));
    }
    if (!l.learner) {
        return give(jsonText(
            nlohmann::json{{"error", "no program to check: build your two shaders first (Run)"}}));
    }
    try {
        const std::vector<BatteryScene> battery = exerciseBattery(*e);
        const std::vector<Image> yours = drawBattery(*l.renderer, *l.learner, battery);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        // The browser's sampler weighs texels more coarsely than llvmpipe's: see gradeExercise.
        CheckReport r = gradeExercise(*e, battery, yours, std::nullopt,
                                      {l.learner->vertexText(), l.learner->fragmentText()},
                                      /*coarseWeights=*/true);
        r.warnings = l.learner->warnings();
        // The first wrong line, as the command line finds it (the probes drawn here).
        if (!r.passed && r.diagnosis && l.trace) {
            LineAnalysisRequest q = checkRequest(r, battery, {"vertex shader", "fragment shader"});
            q.tolerance = kCoarseTolerance;  // the browser's rasterizer, as coarseWeights
            addLineFinding(r, analyzeLines(*l.renderer, *l.trace, q));
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
        }
        return give(jsonText(checkReportJson(r, {})));
    } catch (const std::exception& ex) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        return give(jsonText(nlohmann::json{{"error", ex.what()}}));
    }
}

// Your program line by line at pixel (x, y) of the view (x right, y down), as `phonglab
// explain --vertex F --fragment F --pixel X,Y --json` gives it for the same scene: every
// variable of both stages, its value, the quantity it matches, what it should be, the vertex
// stage's at the triangle's corners, and the first wrong line (exercise/line_json.h), with
// "x" and "y"; {"error"} where there is no program or no object there.
EMSCRIPTEN_KEEPALIVE const char* pl_lines(int x, int y) {
    WebLab& l = lab();
    if (!l.learner || !l.trace) {
        return give(jsonText(
            nlohmann::json{{"error", "no program to follow: build your two shaders first (Run)"}}));
    }
    try {
        Scene scene = l.state.scene;
        scene.program = LearnerShaderFiles{"vertex shader", "fragment shader"};
        if (x < 0 || y < 0 || x >= scene.width || y >= scene.height ||
            referenceLedger(scene, x, y).hit != SurfaceKind::Object) {
            return give(jsonText(
                nlohmann::json{{"error", "pixel " + std::to_string(x) + "," + std::to_string(y) +
                                             " shows no object: pick a point on one"}}));
        }
        const LineAnalysis a = sceneLineAnalysis(*l.renderer, *l.learner, *l.trace, scene, x, y,
                                                 kCoarseTolerance, builtInMesh);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        nlohmann::ordered_json j = lineAnalysisJson(a);
        j["x"] = x;
        j["y"] = y;
        return give(jsonText(j));
    } catch (const std::exception& ex) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        return give(jsonText(nlohmann::json{{"error", ex.what()}}));
    }
}

}  // extern "C"
