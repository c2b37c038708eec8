// The learner's stage printed back as GLSL from glslang's tree: for the page as GLSL ES 3.00
// (every implicit conversion written out, which ES does not make), and for the line-by-line
// analysis with a probe after every assignment, each value written to the trace in the order
// the program runs. Each printed line keeps the learner's line it came from, so that a
// driver's message still names the learner's file and line.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "glsl/glsl_tree.h"

namespace phonglab::glsl {

enum class Dialect { Core330, Es300 };

// A place the trace records: an assignment, a function's return, a fragment input as main
// starts. Its values are the trace's floats after its id (ints and bools as floats, a matrix
// by columns).
struct Site {
    // Part: a built-in function's value inside an assignment or a return (normalize(...),
    // max(dot(...), 0.0)), so that a line holding the whole lighting shows its steps.
    enum class Kind { Assignment, Return, Input, Part };
    Kind kind = Kind::Assignment;
    int line = 0, column = 0;
    std::string target;  // as the learner names it: "lightDir", "l.position", "color.rgb"
    // The variable it sets ("l" for l.position), or a function's "calcLight()" for a return.
    std::string root;
    std::string type;  // "vec3", "float", "mat3"
    int components = 0;
    std::string function;
    std::string op;  // "=", "+=", ...; "return", "in"
    // The variables and functions ("calcLight()") its value is made of.
    std::vector<std::string> reads;
    bool output = false;  // it sets the stage's output (an `out` variable, gl_Position)
};

// The trace leaves a stage through kTraceVec4s vec4s: the fragment stage's outputs 1 to 7 (the
// learner's colour stays at 0), the vertex stage's varyings _plV0 to _plV6. The first float is
// how many the program wrote, then kTraceSlots of them from the uniform _plBase on.
inline constexpr int kTraceVec4s = 7;
inline constexpr int kTraceSlots = kTraceVec4s * 4 - 1;
// The most floats a trace counts (a loop that runs on stops being recorded).
inline constexpr int kTraceLimit = 4096;
// The traced vertex stage's corner: with _plCornerOn 1, only the vertex whose aPos is
// _plCorner (model space) passes its values on, so the pixel reads that corner's, not the
// three corners' interpolated (the passing fragment stage divides by the corner's weight).
inline constexpr const char* kCornerUniform = "_plCorner";
inline constexpr const char* kCornerOnUniform = "_plCornerOn";

struct PrintOptions {
    Dialect dialect = Dialect::Core330;
    bool record = false;  // a probe at every site, the trace out as the stage's
    // A fragment stage that hands the vertex stage's trace (varyings _plV0..6) to its outputs.
    bool passThrough = false;
};

struct PrintedStage {
    bool ok = false;
    std::string error;  // what the printer cannot print ("switch statements"), when not ok
    std::string text;
    // Each line of `text` (1-based through origins[0]): the learner's line it came from, 0 for
    // a line of phonglab's.
    std::vector<int> origins;
    std::vector<Site> sites;  // by id, when recording
    // Each function's parameters' types, by the name its sites give ("CalcPointLight":
    // {"PointLight", "vec3", ...}): which light a helper's values are of.
    std::map<std::string, std::vector<std::string>> parameterTypes;
    // Each global's type without its array sizes ("pointLights": "PointLight"), and an array's
    // size ("pointLights": 4).
    std::map<std::string, std::string> globalTypes;
    std::map<std::string, int> globalArraySizes;
    // What the dialect changes that the learner should know ("uniform gain's initializer ...").
    std::vector<std::string> warnings;
};

PrintedStage printStage(const StageTree& tree, const PrintOptions& options);

}  // namespace phonglab::glsl
