// The learner's code line by line: every variable of both stages at a pixel beside what it should
// be (its values over several pixels and scenes matched to a chapter quantity or a known wrong
// form of one, exercise/chapter_quantities.h), and the first line whose value is not the
// quantity it stands for, with the lines that follow from it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "exercise/exercise.h"
#include "exercise/grade.h"
#include "exercise/line_finding.h"
#include "reference/reference_renderer.h"
#include "render/learner_trace.h"
#include "render/scene_renderer.h"
#include "scene/scene.h"

namespace phonglab {

// One scene to probe: drawn as the learner's program sees it and as the reference draws it for
// the exercise (at the learner's constants).
struct ProbeScene {
    std::string name;
    Scene drawn;
    Scene expected;
};

struct LineAnalysisRequest {
    ExerciseTraits traits;
    std::vector<ProbeScene> scenes;  // the first holds the pixel shown
    int x = -1, y = -1;              // the pixel shown, -1: the first probe of scenes[0]
    bool imagesPass = false;         // no line is named for a program whose images pass
    LearnerShaderFiles files;
    int pointsPerScene = 3;  // the probes of each scene besides the pixel shown
    // How near a value must be to a quantity, relative to max(1, its largest component): GL and
    // the reference's ledgers agree to 1e-4 on llvmpipe (tests/gl/es_context_test.cpp), and a
    // learner's equivalent formula (normalize before or after negating, FragPos through view
    // and back) moves the last digits a little more. A browser's rasterizer interpolates more
    // coarsely (SwiftShader's to about 5e-3): kCoarseTolerance.
    float tolerance = 2e-3f;
};
inline constexpr float kCoarseTolerance = 1e-2f;

// Needs a current GL context (the trace draws).
LineAnalysis analyzeLines(SceneRenderer& renderer, const LearnerTrace& trace,
                          const LineAnalysisRequest& request);

// A scene's request (explain, the lab's inspect): the scene drawn with the learner's program
// beside the reference, the exercise's traits as the scene's shading and the program's
// uniforms say (material.* read: the Materials chapter's; a map sampled: the maps').
LineAnalysisRequest sceneRequest(const Scene& scene, const LearnerProgram& program, int x, int y,
                                 bool imagesPass);

// explain's table and the page's: `scene` drawn with the learner's program (`trace` built
// from it) at pixel (x, y), matched over more pixels of the scene; no line named where the
// program's image is the reference's. `tolerance`: the request's (kCoarseTolerance in a
// browser).
LineAnalysis sceneLineAnalysis(SceneRenderer& renderer, const LearnerProgram& program,
                               const LearnerTrace& trace, const Scene& scene, int x, int y,
                               float tolerance, const MeshSource& meshes);

// The check's request: the battery's scenes (the worst pixel's first, then the failing ones, six
// at most) drawn as graded and as the reference draws them at the constants found.
LineAnalysisRequest checkRequest(const CheckReport& r, const std::vector<BatteryScene>& battery,
                                 const LearnerShaderFiles& files);
// The check's report with the first wrong line in its diagnosis (a failing check's; the message
// becomes the line's where no mistake or slip of the catalogue names the failure).
void addLineFinding(CheckReport& r, const LineAnalysis& a);

}  // namespace phonglab
