// The learner's program with a probe at every assignment (src/glsl's printer), drawn at one
// pixel into float targets: each stage's values in the order the program ran, read back exactly.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "glsl/glsl_printer.h"
#include "glsl/glsl_tree.h"
#include "render/learner_program.h"
#include "render/scene_renderer.h"

namespace phonglab {

// One value a site took: its floats (a matrix by columns) and the how-manieth time the site
// ran at this pixel (0 first: a helper's second call, a loop's second iteration).
struct TraceValue {
    int site = -1;
    int occurrence = 0;
    std::vector<float> values;
};

struct StageTrace {
    std::vector<TraceValue> values;  // in the order the stage ran
    bool truncated = false;          // the stage ran past kTraceLimit floats
    // Why there is no trace: "the fragment was discarded", "the triangle's corners ran
    // different lines" (a vertex stage's values are the corners' interpolated); empty if none.
    std::string problem;
};

struct PixelTrace {
    bool drawn = false;  // the learner's program drew the pixel (an object is there)
    // The vertex stage's values are interpolated at the pixel, as a varying is: what the
    // fragment receives from each assignment.
    StageTrace vertex, fragment;
    // The vertex stage at each corner asked for (the triangle under the pixel): each corner's
    // own values, as that vertex ran. A corner's problem says why it was not read ("not a
    // corner of the triangle your program draws there").
    std::vector<StageTrace> corners;
    glm::vec4 color{0.0f};  // the learner's output 0 at the pixel, unclamped
};

class LearnerTrace {
  public:
    // Parses and prints the learner's stages and builds the two traced programs (the fragment
    // stage traced with the learner's vertex stage, the vertex stage traced with a fragment
    // stage that passes its values on). A current GL context. Not built (error() says why)
    // where the printer cannot print a stage or a traced program does not build.
    // `es`: for an ES context (the page), printed as GLSL ES 3.00.
    static LearnerTrace build(const LearnerShaderFiles& files, const std::string& vertexText,
                              const std::string& fragmentText, bool es = false);

    bool ok() const { return error_.empty(); }
    const std::string& error() const { return error_; }
    const std::vector<glsl::Site>& vertexSites() const { return vertexPrinted_.sites; }
    const std::vector<glsl::Site>& fragmentSites() const { return fragmentPrinted_.sites; }
    const glsl::StageTree& vertexTree() const { return vertexTree_; }
    // The fragment stage as printed: its functions' parameters' and its globals' types.
    const glsl::PrintedStage& fragmentPrinted() const { return fragmentPrinted_; }
    const glsl::StageTree& fragmentTree() const { return fragmentTree_; }
    // The program that traces the fragment stage: its colour (output 0) is the learner's.
    const LearnerProgram& fragmentProgram() const { return *fragmentProgram_; }

    // Pixel (x, y) (x right, y down) of `scene` drawn with the traced programs; with the
    // vertex stage also at each of `corners` (aPos, model space: the triangle's corners).
    PixelTrace at(SceneRenderer& renderer, const Scene& scene, int x, int y,
                  const std::vector<glm::vec3>& corners = {}) const;

  private:
    std::string error_;
    glsl::StageTree vertexTree_, fragmentTree_;
    glsl::PrintedStage vertexPrinted_, fragmentPrinted_;
    std::optional<LearnerProgram> fragmentProgram_, vertexProgram_;
};

}  // namespace phonglab
