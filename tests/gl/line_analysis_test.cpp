// The line-by-line analysis on real programs: the project's solutions have every variable matched
// and no line named even when asked for one; each slip, in the catalogue or out of it, has its
// line named with what its value is; the traced program draws the learner's images to the bit.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "exercise/battery_images.h"
#include "exercise/grade.h"
#include "exercise/line_analysis.h"
#include "gl_fixture.h"
#include "render/learner_trace.h"
#include "util/regular_file.h"

namespace phonglab {
namespace {

std::string dataFile(const std::string& name) {
    std::string path = PHONGLAB_SOURCE_DIR;  // appended to: GCC 12 warns falsely on a + b + c
    path += name.find('/') == std::string::npos ? "/tests/data/exercises/" : "/";
    path += name;
    return readRegularFile(path, 1 << 20, "a shader file");
}

// `text` with `from` replaced by `to` (which must be there).
std::string edited(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

struct Analysed {
    CheckReport report;
    LineAnalysis analysis;
};

class LineAnalysisTest : public test::GlTest {
  protected:
    // The check of `exercise` on the program, then the analysis; `askAnyway`: a line is asked
    // for whatever the images (a right program must still name none).
    Analysed analyse(const std::string& exercise, const std::string& vertex,
                     const std::string& fragment, bool askAnyway = false) {
        const Exercise e = phonglab::exercise(exercise);
        const LearnerShaderFiles files{"mine.vert", "mine.frag"};
        SceneRenderer renderer;
        const LearnerProgram program = LearnerProgram::fromSource(files, vertex, fragment);
        const std::vector<BatteryScene> battery = exerciseBattery(e);
        const std::vector<Image> yours = drawBattery(renderer, program, battery);
        Analysed a{gradeExercise(e, battery, yours, std::nullopt, {vertex, fragment}), {}};
        const LearnerTrace trace = LearnerTrace::build(files, vertex, fragment);
        EXPECT_TRUE(trace.ok()) << trace.error();
        LineAnalysisRequest request = checkRequest(a.report, battery, files);
        if (askAnyway) request.imagesPass = false;
        a.analysis = analyzeLines(renderer, trace, request);
        return a;
    }
};

std::string table(const LineAnalysis& a) {
    std::string s;
    for (const VariableRow& v : a.variables) {
        s += v.stage + ":" + std::to_string(v.line) + " " + v.variable + " [" + v.quantity + "] " +
             valueText(v.yours) + " " + v.relation + "\n";
    }
    return s;
}

struct Solution {
    const char* exercise;
    const char* vertex;
    const char* fragment;
};

class LineAnalysisSolution : public LineAnalysisTest,
                             public ::testing::WithParamInterface<Solution> {};

// Every variable of a right program is a quantity of the chapter's or a constant, over every
// probe (a matcher too loose names nothing wrong; this holds it to naming nothing false).
TEST_P(LineAnalysisSolution, EveryVariableIsMatchedAndNoLineIsNamed) {
    const Solution s = GetParam();
    const Analysed a = analyse(s.exercise, dataFile(s.vertex), dataFile(s.fragment), true);
    EXPECT_TRUE(a.report.passed);
    ASSERT_TRUE(a.analysis.unavailable.empty()) << a.analysis.unavailable;
    EXPECT_GE(a.analysis.points, 6);  // several pixels of several scenes
    EXPECT_FALSE(a.analysis.first) << table(a.analysis);
    ASSERT_FALSE(a.analysis.variables.empty());
    for (const VariableRow& v : a.analysis.variables) {
        EXPECT_TRUE(statusFine(v.status))
            << v.stage << " line " << v.line << " " << v.variable << ": " << v.relation << "\n"
            << table(a.analysis);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Solutions, LineAnalysisSolution,
    ::testing::Values(
        Solution{"specular", "phong.vert", "phong.frag"},
        Solution{"diffuse", "phong.vert", "diffuse.frag"},
        Solution{"blinn", "phong.vert", "blinn.frag"},
        Solution{"view-space", "view_space.vert", "view_space.frag"},
        Solution{"gouraud", "gouraud.vert", "gouraud.frag"},
        Solution{"materials", "phong.vert", "materials.frag"},
        Solution{"lighting-maps", "exercises/maps.vert", "lighting_maps.frag"},
        Solution{"emission", "exercises/maps.vert", "emission.frag"},
        Solution{"light-casters-directional", "exercises/maps.vert",
                 "light_casters_directional.frag"},
        Solution{"light-casters-point", "exercises/maps.vert", "light_casters_point.frag"},
        Solution{"light-casters-spot", "exercises/maps.vert", "light_casters_spot.frag"},
        Solution{"light-casters-spot-soft", "exercises/maps.vert", "light_casters_spot_soft.frag"},
        Solution{"multiple-lights", "exercises/maps.vert", "multiple_lights.frag"},
        Solution{"multiple-lights", "exercises/maps.vert", "multiple_lights_other_order.frag"}),
    [](const auto& row) {
        std::string n = row.param.exercise;
        for (char& c : n) c = c == '-' ? '_' : c;
        // Two solutions of one exercise: the second by its file.
        const std::string file = row.param.fragment;
        if (file.find("other_order") != std::string::npos) n += "_other_order";
        return n;
    });

struct Slip {
    const char* name;
    const char* exercise;
    const char* stage;  // "vertex" or "fragment": the file the slip is in
    const char* from;
    const char* to;
    int line;              // the line the analysis names
    const char* relation;  // words of what it says the value is
};

class LineAnalysisSlip : public LineAnalysisTest, public ::testing::WithParamInterface<Slip> {};

TEST_P(LineAnalysisSlip, ItsLineIsNamedWithWhatItsValueIs) {
    const Slip s = GetParam();
    const bool vertex = std::string(s.stage) == "vertex";
    std::string vs = dataFile("phong.vert"), fs = dataFile("phong.frag");
    if (std::string(s.exercise) == "diffuse") fs = dataFile("diffuse.frag");
    (vertex ? vs : fs) = edited(vertex ? vs : fs, s.from, s.to);
    const Analysed a = analyse(s.exercise, vs, fs);
    ASSERT_FALSE(a.report.passed);
    ASSERT_TRUE(a.analysis.first) << a.analysis.unavailable << "\n" << table(a.analysis);
    const LineFinding& f = *a.analysis.first;
    EXPECT_EQ(f.file, vertex ? "mine.vert" : "mine.frag") << table(a.analysis);
    EXPECT_EQ(f.line, s.line) << table(a.analysis);
    EXPECT_NE(f.relation.find(s.relation), std::string::npos) << f.relation << "\n"
                                                              << table(a.analysis);
    EXPECT_FALSE(f.yours.empty());
    // The check's report carries it, named first.
    CheckReport r = a.report;
    addLineFinding(r, a.analysis);
    ASSERT_TRUE(r.diagnosis && r.diagnosis->line);
    EXPECT_EQ(r.diagnosis->line->line, s.line);
}

// phong.frag's lines: 19 lightDir, 20 diff, 18 norm, 24 viewDir, 25 reflectDir, 26 spec;
// phong.vert's: 15 FragPos, 16 Normal.
INSTANTIATE_TEST_SUITE_P(
    Slips, LineAnalysisSlip,
    ::testing::Values(
        Slip{"light_reversed", "specular", "fragment", "normalize(lightPos - FragPos)",
             "normalize(FragPos - lightPos)", 19, "the light direction reversed"},
        Slip{"light_shifted", "specular", "fragment", "normalize(lightPos - FragPos)",
             "normalize(lightPos - FragPos + vec3(0, 0.5, 0))", 19, "none of the forms of L"},
        Slip{"reflect_sign", "specular", "fragment", "reflect(-lightDir, norm)",
             "reflect(lightDir, norm)", 25, "reflect() wants the vector from the light"},
        Slip{"view_reversed", "specular", "fragment", "normalize(viewPos - FragPos)",
             "normalize(FragPos - viewPos)", 24, "the view direction reversed"},
        Slip{"normal_untransformed", "specular", "vertex", "mat3(transpose(inverse(model))) *", "",
             16, "the normal matrix is not applied"},
        Slip{"chapter_2_1_as_diffuse", "diffuse", "vertex", "mat3(transpose(inverse(model))) *", "",
             16, "the normal matrix is not applied"},
        Slip{"normal_as_point", "specular", "vertex", "mat3(transpose(inverse(model))) * aNormal",
             "vec3(model * vec4(aNormal, 1.0))", 16, "as a point"},
        Slip{"normal_through_model", "specular", "vertex", "mat3(transpose(inverse(model)))",
             "mat3(model)", 16, "through mat3(model)"},
        Slip{"fragpos_model", "specular", "vertex", "vec3(model * vec4(aPos, 1.0))", "aPos", 15,
             "model space"},
        Slip{"fragpos_clip", "specular", "vertex", "vec3(model * vec4(aPos, 1.0))",
             "vec3(projection * view * model * vec4(aPos, 1.0))", 15, "clip space"},
        Slip{"light_unnormalized", "specular", "fragment", "normalize(lightPos - FragPos)",
             "lightPos - FragPos", 19, "not normalized"},
        Slip{"view_unnormalized", "specular", "fragment", "normalize(viewPos - FragPos)",
             "viewPos - FragPos", 24, "not normalized"},
        Slip{"normal_unnormalized", "specular", "fragment", "normalize(Normal)", "Normal", 18,
             "normalize(Normal) is missing"},
        Slip{"diffuse_unclamped", "specular", "fragment", "max(dot(norm, lightDir), 0.0)",
             "dot(norm, lightDir)", 20, "without max"},
        Slip{"specular_from_n_dot_l", "specular", "fragment", "max(dot(viewDir, reflectDir), 0.0)",
             "max(dot(norm, lightDir), 0.0)", 26, "from the diffuse factor"},
        Slip{"reciprocal_shininess", "specular", "fragment", "0.0), 32.0)", "0.0), 1.0 / 32.0)", 26,
             "reciprocal"},
        Slip{"ambient_uncoloured", "specular", "fragment", "ambientStrength * lightColor",
             "vec3(ambientStrength)", 16, "lightColor is not applied"},
        Slip{"blinn_in_phong", "specular", "fragment",
             "pow(max(dot(viewDir, reflectDir), 0.0), 32.0)",
             "pow(max(dot(norm, normalize(lightDir + viewDir)), 0.0), 32.0)", 26, "Blinn-Phong's"}),
    [](const auto& row) { return std::string(row.param.name); });

// Programs written against the shortcuts: unhelpful names, a helper that does the lighting, a
// loop, two statements on a line: the line is still the one whose value goes wrong.
TEST_F(LineAnalysisTest, UnhelpfulNamesAHelperAndALoopStillNameTheLine) {
    const std::string vs = dataFile("phong.vert");
    const std::string names = R"(#version 330 core
out vec4 FragColor;
in vec3 Normal;
in vec3 FragPos;
uniform vec3 lightPos;
uniform vec3 viewPos;
uniform vec3 lightColor;
uniform vec3 objectColor;
vec3 toLight(vec3 p) {
    return normalize(p - lightPos);
}
void main() {
    vec3 a = normalize(Normal); vec3 b = toLight(FragPos);
    float t1 = 0.0;
    for (int i = 0; i < 2; ++i) {
        t1 += 0.5 * max(dot(a, b), 0.0);
    }
    vec3 c = (0.1 + t1) * lightColor * objectColor;
    c = c + 0.0 * toLight(viewPos);
    FragColor = vec4(c, 1.0);
}
)";
    const Analysed a = analyse("diffuse", vs, names);
    ASSERT_FALSE(a.report.passed);
    ASSERT_TRUE(a.analysis.first) << table(a.analysis);
    // The helper's return is the reversed light vector: line 10, inside it.
    EXPECT_EQ(a.analysis.first->line, 10) << a.analysis.first->variable << "\n"
                                          << table(a.analysis);
    EXPECT_NE(a.analysis.first->relation.find("reversed"), std::string::npos);
    // The helper ran twice, the loop's body twice: each value a row of its own.
    int returns = 0, loop = 0;
    for (const VariableRow& v : a.analysis.variables) {
        returns += v.variable == "return of toLight()";
        loop += v.stage == "fragment" && v.line == 16 && !v.part;
    }
    EXPECT_EQ(loop, 2) << table(a.analysis);
    EXPECT_EQ(returns, 2) << table(a.analysis);
}

// The whole lighting in one expression: its line is named with its parts' values, the wrong part
// said.
TEST_F(LineAnalysisTest, ALineHoldingTheWholeLightingIsNamedWithItsParts) {
    const std::string fs = R"(#version 330 core
out vec4 FragColor;
in vec3 Normal;
in vec3 FragPos;
uniform vec3 lightPos;
uniform vec3 lightColor;
uniform vec3 objectColor;
void main() {
    FragColor = vec4((0.1 * lightColor + max(dot(normalize(Normal),
        normalize(FragPos - lightPos)), 0.0) * lightColor) * objectColor, 1.0);
}
)";
    const Analysed a = analyse("diffuse", dataFile("phong.vert"), fs);
    ASSERT_FALSE(a.report.passed);
    ASSERT_TRUE(a.analysis.first) << table(a.analysis);
    const LineFinding& f = *a.analysis.first;
    EXPECT_EQ(f.line, 9) << table(a.analysis);
    EXPECT_EQ(f.variable, "FragColor");
    ASSERT_GE(f.parts.size(), 4u) << table(a.analysis);
    bool normalizedLight = false;
    for (const VariableRow& p : f.parts) {
        normalizedLight = normalizedLight || (p.variable == "normalize(FragPos - lightPos)" &&
                                              p.status == VariableStatus::Wrong);
    }
    EXPECT_TRUE(normalizedLight) << table(a.analysis);
    EXPECT_NE(f.relation.find("the light direction reversed"), std::string::npos) << f.relation;
}

// Exercise 3 with the camera's position in world space beside a view-space FragPos: the viewDir
// line is named as mixing the spaces.
TEST_F(LineAnalysisTest, ViewPosInTheWrongSpaceIsNamedAtTheViewDirLine) {
    std::string fs = dataFile("view_space.frag");
    fs = edited(fs, "uniform vec3 objectColor;", "uniform vec3 objectColor; uniform vec3 viewPos;");
    fs = edited(fs, "normalize(-FragPos)", "normalize(viewPos - FragPos)");
    const Analysed a = analyse("view-space", dataFile("view_space.vert"), fs);
    ASSERT_FALSE(a.report.passed);
    ASSERT_TRUE(a.analysis.first) << table(a.analysis);
    EXPECT_EQ(a.analysis.first->line, 23) << table(a.analysis);
    EXPECT_NE(a.analysis.first->relation.find("different spaces"), std::string::npos)
        << a.analysis.first->relation;
}

// The chapter's Phong written against the shortcuts: a #define in pow, a macro that assigns, two
// declarators and two statements on a line, a helper with a ternary called twice, an assignment in
// a for header and int literals where floats are due (an int returned from a float function
// Mesa refuses):
// every value is matched and no line named; the same with the light reversed inside the macro
// names the macro's line. The program: tests/data/exercises/shortcuts.frag.

TEST_F(LineAnalysisTest, TheShortcutsLearnersTakeAreFollowed) {
    const std::string shortcuts = dataFile("shortcuts.frag");
    const Analysed right = analyse("specular", dataFile("phong.vert"), shortcuts, true);
    EXPECT_TRUE(right.report.passed);
    EXPECT_FALSE(right.analysis.first) << table(right.analysis);
    for (const VariableRow& v : right.analysis.variables) {
        EXPECT_TRUE(statusFine(v.status))
            << v.stage << " line " << v.line << " " << v.variable << ": " << v.relation << "\n"
            << table(right.analysis);
    }
    int helperReturns = 0;
    for (const VariableRow& v : right.analysis.variables) {
        helperReturns += v.variable == "return of clamped()";
    }
    EXPECT_EQ(helperReturns, 2) << table(right.analysis);  // a value a call

    const std::string reversed =
        edited(shortcuts, "normalize(lightPos - FragPos)", "normalize(FragPos - lightPos)");
    const Analysed wrong = analyse("specular", dataFile("phong.vert"), reversed);
    ASSERT_FALSE(wrong.report.passed);
    ASSERT_TRUE(wrong.analysis.first) << table(wrong.analysis);
    EXPECT_EQ(wrong.analysis.first->line, 13) << table(wrong.analysis);
    EXPECT_EQ(wrong.analysis.first->variable, "l");
    EXPECT_NE(wrong.analysis.first->relation.find("reversed"), std::string::npos);
}

// A struct's members, an array's elements, a matrix, a bool and an int: each a row of its own,
// matched to what it holds (the light's position, L, V), the matrix by its nine floats, the bool
// and the int shown but not graded; a slip in an element is named at its line.
TEST_F(LineAnalysisTest, StructMembersAndArrayElementsAreRowsOfTheirOwn) {
    const std::string vs = dataFile("phong.vert"), fs = dataFile("structs.frag");
    const Analysed a = analyse("specular", vs, fs, true);
    EXPECT_TRUE(a.report.passed);
    EXPECT_FALSE(a.analysis.first) << table(a.analysis);
    std::map<std::string, VariableRow> rows;
    for (const VariableRow& v : a.analysis.variables) {
        if (v.part) continue;
        EXPECT_TRUE(statusFine(v.status)) << v.variable << ": " << v.relation << "\n"
                                          << table(a.analysis);
        rows[v.variable] = v;
    }
    ASSERT_EQ(rows.count("l.position"), 1u) << table(a.analysis);
    EXPECT_EQ(rows["l.position"].quantity, "lightPos");
    EXPECT_EQ(rows["l.color"].quantity, "lightColor");
    EXPECT_EQ(rows["dirs[0]"].quantity, "L") << table(a.analysis);
    EXPECT_EQ(rows["dirs[1]"].quantity, "V");
    EXPECT_EQ(rows["m"].yours.size(), 9u);
    EXPECT_EQ(rows["m"].status, VariableStatus::Constant);
    EXPECT_EQ(rows["lit"].status, VariableStatus::Logic);
    EXPECT_EQ(rows["lit"].yours.size(), 1u);
    EXPECT_EQ(rows["count"].yours, std::vector<float>{2.0f});

    const Analysed slip =
        analyse("specular", vs,
                edited(fs, "normalize(l.position - FragPos)", "normalize(FragPos - l.position)"));
    ASSERT_TRUE(slip.analysis.first) << table(slip.analysis);
    EXPECT_EQ(slip.analysis.first->line, 17) << table(slip.analysis);
    EXPECT_EQ(slip.analysis.first->variable, "dirs[0]");
    EXPECT_NE(slip.analysis.first->relation.find("reversed"), std::string::npos)
        << slip.analysis.first->relation;
}

// Light casters' and Multiple lights' slips, each named at its line with what its value is: a
// row each (the line 0: any line, the variable named instead).
struct SlipLine {
    const char* name;  // the case's
    const char* exercise;
    const char* fragment;  // tests/data/exercises/ or exercises/ (a starter)
    int line;
    const char* variable;  // empty: any
    const char* said;      // in the relation; empty: anything
};

class LightCastersSlipLine : public LineAnalysisTest,
                             public ::testing::WithParamInterface<SlipLine> {};

TEST_P(LightCastersSlipLine, IsNamedAtItsLine) {
    const SlipLine c = GetParam();
    const Analysed a = analyse(c.exercise, dataFile("exercises/maps.vert"), dataFile(c.fragment));
    ASSERT_FALSE(a.report.passed);
    ASSERT_TRUE(a.analysis.first) << table(a.analysis);
    if (c.line != 0) {
        EXPECT_EQ(a.analysis.first->line, c.line) << table(a.analysis);
    }
    if (*c.variable != 0) {
        EXPECT_EQ(a.analysis.first->variable, c.variable) << table(a.analysis);
    }
    EXPECT_NE(a.analysis.first->relation.find(c.said), std::string::npos)
        << a.analysis.first->relation;
}

INSTANTIATE_TEST_SUITE_P(
    Slips, LightCastersSlipLine,
    ::testing::Values(
        // The sun's light.direction used as the direction to the light, in its own words.
        SlipLine{"direction_not_negated", "light-casters-directional",
                 "light_casters_directional_not_negated.frag", 33, "lightDir",
                 "light.direction not negated"},
        // The point light's distance not squared, and its ambient unattenuated at the colour.
        SlipLine{"not_squared", "light-casters-point", "light_casters_point_not_squared.frag", 47,
                 "attenuation", "not squared"},
        SlipLine{"ambient_unattenuated", "light-casters-point",
                 "light_casters_point_ambient_unattenuated.frag", 0, "result",
                 "ambient term not attenuated"},
        SlipLine{"diffuse_unattenuated", "light-casters-point",
                 "light_casters_point_diffuse_unattenuated.frag", 51, "result",
                 "diffuse term not attenuated"},
        SlipLine{"specular_unconed", "light-casters-spot-soft",
                 "light_casters_spot_soft_specular_unconed.frag", 59, "specular",
                 "not times the cone's intensity"},
        // The soft cone's intensity unclamped, theta from the unnegated direction, epsilon's
        // cut-offs swapped.
        SlipLine{"unclamped", "light-casters-spot-soft", "light_casters_spot_soft_unclamped.frag",
                 51, "", "not clamped"},
        SlipLine{"unnegated", "light-casters-spot-soft", "light_casters_spot_soft_unnegated.frag",
                 49, "theta", ""},
        SlipLine{"epsilon_swapped", "light-casters-spot-soft",
                 "light_casters_spot_soft_epsilon_swapped.frag", 50, "epsilon", "cut-offs swapped"},
        // 5.3: its ambient attenuated at that line; the starter's theta (1 everywhere: every
        // fragment inside the cut-off) named through the if it decides.
        SlipLine{"hard_ambient_attenuated", "light-casters-spot",
                 "light_casters_spot_ambient_attenuated.frag", 54, "", "ambient term attenuated"},
        SlipLine{"hard_angle", "light-casters-spot", "light_casters_spot_angle.frag", 37, "theta",
                 "theta as the angle"},
        SlipLine{"hard_starter", "light-casters-spot", "exercises/light_casters_spot.frag", 0,
                 "theta", ""},
        // Multiple lights: the spot's ambient not coned in CalcSpotLight, the loop a light
        // short at the sum's line, the flashlight never added at the output.
        SlipLine{"spot_ambient_not_coned", "multiple-lights", "multiple_lights_spot_ambient.frag",
                 127, "ambient", "not times the cone's intensity"},
        SlipLine{"loop_short", "multiple-lights", "multiple_lights_loop_short.frag", 70, "result",
                 "without pointLights[3]"},
        SlipLine{"no_spot", "multiple-lights", "multiple_lights_no_spot.frag", 0, "FragColor",
                 "without spotLight"}),
    [](const auto& row) { return std::string(row.param.name); });

// Multiple lights through its loop: each CalcPointLight's return is its own light's colour, the
// sum right as it grows, up to where the loop stops short.
TEST_F(LineAnalysisTest, MultipleLightsHelpersAreEachTheirOwnLights) {
    const Analysed shortLoop = analyse("multiple-lights", dataFile("exercises/maps.vert"),
                                       dataFile("multiple_lights_loop_short.frag"));
    int returns = 0;
    for (const VariableRow& v : shortLoop.analysis.variables) {
        if (v.variable != "return of CalcPointLight()") continue;
        ++returns;
        EXPECT_TRUE(statusFine(v.status)) << v.occurrence << ": " << v.relation;
    }
    EXPECT_EQ(returns, 3) << table(shortLoop.analysis);
}

// A loop that runs past the trace's most floats: the values up to there are shown, and the
// analysis says the rest is left out.
TEST_F(LineAnalysisTest, ALoopPastTheTracesLimitIsSaidToBeCut) {
    std::string fs = edited(dataFile("phong.frag"), "    vec3 result =",
                            "    float waste = 0.0;\n"
                            "    for (int i = 0; i < 3000; ++i) waste += 1e-9;\n"
                            "    vec3 result =");
    fs = edited(fs, "* objectColor;", "* objectColor + vec3(waste * 0.0);");
    const Analysed a = analyse("specular", dataFile("phong.vert"), fs, true);
    EXPECT_NE(a.analysis.truncated.find("stop after 4096 floats"), std::string::npos)
        << a.analysis.truncated;
    int waste = 0;
    for (const VariableRow& v : a.analysis.variables) waste += v.variable == "waste";
    EXPECT_GT(waste, 1000);  // each iteration's value up to the limit
    EXPECT_LT(waste, 2100);
    // Nothing shown after the loop: its values are past the limit.
    EXPECT_FALSE(a.analysis.variables.back().variable == "FragColor");
}

// Gouraud's program handed in as the per-fragment exercise: the vertex stage's lighting is named,
// as computed per vertex.
TEST_F(LineAnalysisTest, PerVertexLightingGivenAsPerFragmentIsNamedInTheVertexStage) {
    const Analysed a = analyse("specular", dataFile("gouraud.vert"), dataFile("gouraud.frag"));
    ASSERT_FALSE(a.report.passed);
    ASSERT_TRUE(a.analysis.first) << table(a.analysis);
    EXPECT_EQ(a.analysis.first->file, "mine.vert") << table(a.analysis);
    EXPECT_GE(a.analysis.first->line, 25) << table(a.analysis);
    EXPECT_LE(a.analysis.first->line, 27) << table(a.analysis);
    EXPECT_NE(a.analysis.first->relation.find("computed per vertex"), std::string::npos)
        << a.analysis.first->relation;
}

// Each of the vertex stage's values at the three corners of the triangle under the pixel, as
// each vertex ran it: three distinct cube corners whose FragPos span the pixel's FragPos, and
// a right program's values equal to what the chapter's quantities are at those corners (the
// Gouraud solution's lighting too, computed at each vertex).
TEST_F(LineAnalysisTest, TheVertexStageIsShownAtEachCornerOfTheTriangle) {
    for (const Solution s : {Solution{"specular", "phong.vert", "phong.frag"},
                             Solution{"gouraud", "gouraud.vert", "gouraud.frag"}}) {
        SCOPED_TRACE(s.exercise);
        const Analysed a = analyse(s.exercise, dataFile(s.vertex), dataFile(s.fragment), true);
        ASSERT_TRUE(a.analysis.cornersMissing.empty()) << a.analysis.cornersMissing;
        int rightCorners = 0;
        for (const VariableRow& v : a.analysis.variables) {
            if (v.stage != "vertex") {
                EXPECT_TRUE(v.cornersYours.empty()) << v.variable;
                continue;
            }
            ASSERT_EQ(v.cornersYours.size(), 3u) << v.variable;
            ASSERT_EQ(v.cornersExpected.size(), 3u) << v.variable;
            for (int k = 0; k < 3; ++k) {
                ASSERT_EQ(v.cornersYours[k].size(), v.yours.size()) << v.variable;
                if (v.cornersExpected[k].empty()) continue;
                ASSERT_EQ(v.cornersExpected[k].size(), v.yours.size()) << v.variable;
                for (std::size_t c = 0; c < v.yours.size(); ++c) {
                    // GL's vertex stage beside the reference's math at the vertex: float
                    // rounding of a few matrix products.
                    EXPECT_NEAR(v.cornersYours[k][c], v.cornersExpected[k][c], 1e-4f)
                        << v.variable << " corner " << k << "\n"
                        << cornersText(v);
                }
                ++rightCorners;
            }
            if (v.variable == "aPos") {
                // Cube corners, three different ones.
                for (const auto& corner : v.cornersYours) {
                    for (float x : corner) EXPECT_NEAR(std::fabs(x), 0.5f, 1e-6f);
                }
                EXPECT_NE(v.cornersYours[0], v.cornersYours[1]);
                EXPECT_NE(v.cornersYours[1], v.cornersYours[2]);
                EXPECT_NE(v.cornersYours[0], v.cornersYours[2]);
            }
            if (v.variable == "FragPos") {
                // The pixel's FragPos is a weighted mean of the corners', weights in [0, 1].
                auto at = [&](int k) {
                    return glm::vec3(v.cornersYours[k][0], v.cornersYours[k][1],
                                     v.cornersYours[k][2]);
                };
                const glm::vec3 p(v.yours[0], v.yours[1], v.yours[2]);
                const glm::vec3 e1 = at(1) - at(0), e2 = at(2) - at(0), d = p - at(0);
                const float d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
                const float det = d11 * d22 - d12 * d12;
                ASSERT_GT(det, 1e-6f);
                const float b1 = (d22 * glm::dot(d, e1) - d12 * glm::dot(d, e2)) / det;
                const float b2 = (d11 * glm::dot(d, e2) - d12 * glm::dot(d, e1)) / det;
                EXPECT_GE(b1, -1e-4f);
                EXPECT_GE(b2, -1e-4f);
                EXPECT_LE(b1 + b2, 1.0f + 1e-4f);
                const glm::vec3 back = at(0) + b1 * e1 + b2 * e2;
                EXPECT_LT(glm::length(back - p), 1e-4f);
            }
        }
        EXPECT_GE(rightCorners, 12);  // aPos, aNormal, FragPos, Normal, gl_Position at least
    }
}

// A slip in the vertex stage shows at the corners: the untransformed normal's corners are not
// the normal matrix's, and the table says what they should be.
TEST_F(LineAnalysisTest, AVertexSlipShowsAtTheCornersWithWhatTheyShouldBe) {
    const Analysed a =
        analyse("specular", edited(dataFile("phong.vert"), "mat3(transpose(inverse(model))) *", ""),
                dataFile("phong.frag"));
    ASSERT_TRUE(a.analysis.first) << table(a.analysis);
    const auto row = std::find_if(a.analysis.variables.begin(), a.analysis.variables.end(),
                                  [](const VariableRow& v) { return v.first; });
    ASSERT_NE(row, a.analysis.variables.end());
    ASSERT_EQ(row->cornersYours.size(), 3u);
    float worst = 0.0f;
    for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(row->cornersExpected[k].size(), 3u);
        for (int c = 0; c < 3; ++c) {
            worst =
                std::max(worst, std::fabs(row->cornersYours[k][c] - row->cornersExpected[k][c]));
        }
    }
    EXPECT_GT(worst, 0.05f) << cornersText(*row);  // the turned cube's normals
    EXPECT_NE(cornersText(*row).find("; expected ("), std::string::npos) << cornersText(*row);
    EXPECT_NE(variablesTable(a.analysis.variables).find("at the corners"), std::string::npos);
}

// The traced program's colour is the learner's: the same 8-bit images on every battery scene.
TEST_F(LineAnalysisTest, TheTracedProgramDrawsTheLearnersImagesToTheBit) {
    for (const Solution s :
         {Solution{"specular", "phong.vert", "phong.frag"},
          Solution{"view-space", "view_space.vert", "view_space.frag"},
          Solution{"lighting-maps", "exercises/maps.vert", "lighting_maps.frag"}}) {
        const std::string vs = dataFile(s.vertex), fs = dataFile(s.fragment);
        const LearnerShaderFiles files{"mine.vert", "mine.frag"};
        SceneRenderer renderer;
        const LearnerProgram program = LearnerProgram::fromSource(files, vs, fs);
        const LearnerTrace trace = LearnerTrace::build(files, vs, fs);
        ASSERT_TRUE(trace.ok()) << trace.error();
        const std::vector<BatteryScene> battery = exerciseBattery(phonglab::exercise(s.exercise));
        const std::vector<Image> plain = drawBattery(renderer, program, battery);
        const std::vector<Image> traced = drawBattery(renderer, trace.fragmentProgram(), battery);
        ASSERT_EQ(plain.size(), traced.size());
        std::size_t total = 0;
        for (std::size_t i = 0; i < plain.size(); ++i) {
            EXPECT_TRUE(plain[i] == traced[i]) << s.fragment << ": " << battery[i].name;
            // Not two blank images: the object is drawn in more than a few colours.
            std::vector<std::uint32_t> colours;
            for (int y = 0; y < plain[i].height(); ++y) {
                for (int x = 0; x < plain[i].width(); ++x) {
                    const Rgba8 c = plain[i].at(x, y);
                    const std::uint32_t k = c.r | (c.g << 8) | (c.b << 16);
                    if (std::find(colours.begin(), colours.end(), k) == colours.end())
                        colours.push_back(k);
                }
            }
            // A flat-lit cube's faces are a colour each.
            EXPECT_GE(colours.size(), 3u) << s.fragment << ": " << battery[i].name;
            total += colours.size();
        }
        EXPECT_GT(total, 100u * plain.size()) << s.fragment;  // the spheres' shading
    }
}

}  // namespace
}  // namespace phonglab

namespace phonglab {
namespace {

// The page's way: an OpenGL ES 3.0 context (WebGL2's API), the traced programs printed as GLSL
// ES: the same first wrong line as the desktop names.
class EsLineAnalysis : public test::EsGlTest {};

TEST_F(EsLineAnalysis, TheTraceOnAnEsContextNamesTheSameLine) {
    std::string fs = dataFile("phong.frag");
    fs = edited(fs, "reflect(-lightDir, norm)", "reflect(lightDir, norm)");
    const std::string vs = dataFile("phong.vert");
    const Exercise e = phonglab::exercise("specular");
    const LearnerShaderFiles files{"mine.vert", "mine.frag"};
    SceneRenderer renderer;
    const LearnerProgram program = LearnerProgram::fromSource(files, vs, fs, true);
    const std::vector<BatteryScene> battery = exerciseBattery(e);
    const std::vector<Image> yours = drawBattery(renderer, program, battery);
    const CheckReport r = gradeExercise(e, battery, yours, std::nullopt, {vs, fs});
    ASSERT_FALSE(r.passed);
    const LearnerTrace trace = LearnerTrace::build(files, vs, fs, true);
    ASSERT_TRUE(trace.ok()) << trace.error();
    const LineAnalysis a = analyzeLines(renderer, trace, checkRequest(r, battery, files));
    ASSERT_TRUE(a.first) << a.unavailable << "\n" << table(a);
    EXPECT_EQ(a.first->line, 25) << table(a);
}

}  // namespace
}  // namespace phonglab
