// What the line-by-line analysis finds (exercise/line_analysis.h): each variable of the learner's
// program at a pixel beside what it should be, and the first wrong line. No GL: the check's
// report carries it.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace phonglab {

enum class VariableStatus {
    Right,      // a chapter quantity (or a step towards one)
    Wrong,      // a known wrong form, or in the other space
    Unmatched,  // no form phonglab knows
    Constant,   // the same at every pixel and scene (a strength, a literal)
    Logic,      // a bool or an integer: a condition, a count, an index; shown, not graded
};
// Neither wrong nor unmatched: no expected value is shown beside it.
inline bool statusFine(VariableStatus s) {
    return s == VariableStatus::Right || s == VariableStatus::Constant ||
           s == VariableStatus::Logic;
}

// One value a variable took, as the table lists it.
struct VariableRow {
    std::string stage;  // "vertex", "fragment"
    std::string file;
    int line = 0;
    std::string code;      // the line's text, trimmed
    std::string variable;  // "lightDir", "return of calcLight()"
    std::string type;
    std::string function;
    int occurrence = 0;  // the how-manieth time it ran at the pixel (a loop's, a helper's)
    std::vector<float> yours, expected;  // at the pixel; expected empty when unknown
    // A vertex stage's value at each corner of the triangle under the pixel (what that vertex
    // ran, before the interpolation) and what it should be there: three each, or none where
    // the corners were not read (a value a corner did not reach is empty).
    std::vector<std::vector<float>> cornersYours, cornersExpected;
    std::string quantity;  // the chapter's quantity it stands for ("L"), or empty
    std::string relation;  // what yours is, in words
    VariableStatus status = VariableStatus::Right;
    bool first = false;   // the first wrong line
    int followsFrom = 0;  // a wrong value downstream of the first wrong line: that line
    // A built-in's value inside the line (normalize(...), max(dot(...), 0.0)): `variable` is the
    // expression as written.
    bool part = false;
};

struct LineFinding {
    std::string file;
    int line = 0;
    std::string code;
    std::string variable;  // empty when the line sets no variable of its own
    std::vector<float> yours, expected;
    std::string quantity;  // what the variable should be, in words ("L, the unit vector to ...")
    std::string relation;
    // The built-ins' values on the line, in the order they ran: a line that holds the whole
    // lighting in one expression shows which of its steps goes wrong.
    std::vector<VariableRow> parts;
};

// The analysis of one program at one pixel (exercise/line_analysis.h makes it).
struct LineAnalysis {
    std::string unavailable;  // why there is no analysis ("the trace cannot follow ..."), or empty
    std::string scene;        // the pixel the values are at
    int x = -1, y = -1;
    std::vector<VariableRow> variables;  // vertex stage first, each in the order it ran
    // Why the vertex stage's rows have no corners' values, or empty.
    std::string cornersMissing;
    // Where a stage ran past the trace's most floats (a long loop): what is left out.
    std::string truncated;
    std::optional<LineFinding> first;
    int points = 0;           // pixels the values were matched over
    bool imagesPass = false;  // the program's images are the reference's: no line is named
};

// "0.412": a number as the messages write it, 3 significant digits.
std::string numberText(float v);
// "(0.41, -0.55, 0.73)": a value as the messages write it, 3 significant digits.
std::string valueText(const std::vector<float>& v);

// "line 19 of phong.frag, `vec3 lightDir = normalize(FragPos - lightPos);`: lightDir is (...)
// where L is (...): the light direction reversed: ..."
std::string lineFindingText(const LineFinding& f);

// "at the corners (0.5, 0.5, 0.5), (...), (...)", and where the row is not right, "; expected
// (...), (...), (...)" after; empty for a row without corners.
std::string cornersText(const VariableRow& r);

// The rows as a table of text: stage, line, variable, yours, expected, what yours is; the first
// wrong line and those that follow from it marked.
std::string variablesTable(const std::vector<VariableRow>& rows);
// "right", "wrong", "unmatched", "constant", "logic"
const char* statusName(VariableStatus s);

}  // namespace phonglab
