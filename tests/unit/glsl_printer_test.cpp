// The printer over glslang's tree: what it prints parses again (glslang, as 330 and as 300 es),
// keeps the learner's lines, writes the conversions out, and records each site once.
#include <string>

#include <gtest/gtest.h>

#include "glsl/glsl_printer.h"
#include "glsl/glsl_tree.h"
#include "util/regular_file.h"

namespace phonglab::glsl {
namespace {

std::string exerciseFile(const std::string& name) {
    std::string path = PHONGLAB_SOURCE_DIR;  // appended to: GCC 12 warns falsely on a + b + c
    path += "/tests/data/exercises/";
    path += name;
    return readRegularFile(path, 1 << 20, "a shader file");
}

// glslang reads what was printed (the ES text as an ES 300 stage: glslang checks its rules).
void expectParses(Stage stage, const PrintedStage& p) {
    ASSERT_TRUE(p.ok) << p.error;
    const StageTree again = StageTree::parse(stage, "printed", p.text);
    EXPECT_TRUE(again.ok()) << again.log() << "\n" << p.text;
}

// The chapter's code with the int exponent GLSL ES refuses: printed for ES, the 32 is a float.
std::string chaptersFragment() {
    std::string text = exerciseFile("phong.frag");
    text.replace(text.find("0.0), 32.0)"), 11, "0.0), 32)");
    return text;
}

TEST(GlslPrinter, TheChaptersCodePrintsAsGlslEsWithItsConversionsWrittenOut) {
    const StageTree tree = StageTree::parse(Stage::Fragment, "chapter.frag", chaptersFragment());
    ASSERT_TRUE(tree.ok()) << tree.log();
    const PrintedStage es = printStage(tree, {Dialect::Es300, false, false});
    ASSERT_TRUE(es.ok) << es.error;
    EXPECT_EQ(es.text.rfind("#version 300 es\n", 0), 0u) << es.text;
    EXPECT_NE(es.text.find("32.0)"), std::string::npos) << es.text;
    // glslang as an ES compiler accepts it: the learner's own text it refuses.
    const auto esParse = [](const std::string& text) {
        return StageTree::parse(Stage::Fragment, "es", text);
    };
    std::string asEs = chaptersFragment();
    asEs.replace(0, std::string("#version 330 core").size(),
                 "#version 300 es\nprecision highp float;");
    EXPECT_FALSE(esParse(asEs).ok());
    EXPECT_TRUE(esParse(es.text).ok()) << esParse(es.text).log() << es.text;
    // Each printed line that came from the learner's says which: the pow line is line 26.
    bool found = false;
    for (std::size_t i = 0; i < es.origins.size(); ++i) {
        std::size_t start = 0;
        for (std::size_t k = 0; k < i; ++k) start = es.text.find('\n', start) + 1;
        const std::string line = es.text.substr(start, es.text.find('\n', start) - start);
        if (line.find("pow(") != std::string::npos) {
            EXPECT_EQ(es.origins[i], 26) << line;
            found = true;
        }
    }
    EXPECT_TRUE(found) << es.text;
}

// Recording: a site for each input and assignment, in the order of the source, and a printed
// stage that parses.
TEST(GlslPrinter, RecordingListsEverySiteAndStillParses) {
    const StageTree tree = StageTree::parse(Stage::Fragment, "chapter.frag", chaptersFragment());
    const PrintedStage p = printStage(tree, {Dialect::Core330, true, false});
    expectParses(Stage::Fragment, p);
    std::string listed, parts;
    std::vector<Site> sites;  // the variables' (the parts' listed apart)
    for (const Site& s : p.sites) {
        if (s.kind == Site::Kind::Part) {
            parts += std::to_string(s.line) + " " + s.target + "\n";
            continue;
        }
        listed += std::to_string(s.line) + " " + s.target + "\n";
        sites.push_back(s);
    }
    // Each built-in's value on the way, as the learner wrote it.
    EXPECT_EQ(parts,
              "18 normalize(Normal)\n19 normalize(lightPos - FragPos)\n"
              "20 dot(norm, lightDir)\n20 max(dot(norm, lightDir), 0.0)\n"
              "24 normalize(viewPos - FragPos)\n25 reflect(-lightDir, norm)\n"
              "26 dot(viewDir, reflectDir)\n26 max(dot(viewDir, reflectDir), 0.0)\n"
              "26 pow(max(dot(viewDir, reflectDir), 0.0), 32.0)\n");
    EXPECT_EQ(listed,
              "5 Normal\n6 FragPos\n"
              "15 ambientStrength\n16 ambient\n18 norm\n19 lightDir\n20 diff\n21 diffuse\n"
              "23 specularStrength\n24 viewDir\n25 reflectDir\n26 spec\n27 specular\n29 result\n"
              "30 FragColor\n");
    EXPECT_EQ(sites[4].type, "vec3");
    EXPECT_EQ(sites[4].components, 3);
    // What lightDir is made of, and spec: the data flow the first wrong line follows.
    EXPECT_EQ(sites[5].reads, (std::vector<std::string>{"lightPos", "FragPos"}));
    EXPECT_EQ(sites[11].reads, (std::vector<std::string>{"viewDir", "reflectDir"}));
    const PrintedStage esRecorded = printStage(tree, {Dialect::Es300, true, false});
    ASSERT_TRUE(esRecorded.ok);
    EXPECT_TRUE(StageTree::parse(Stage::Fragment, "es", esRecorded.text).ok());
}

// The shortcuts learners take: a helper called twice, a loop, a ternary, an assignment in a
// for header, a macro that assigns, a #define in pow, int literals where floats are due, two
// statements on a line and one over three, a local that shadows a uniform, a const array.
TEST(GlslPrinter, TheShortcutsLearnersTakePrintAndParse) {
    const std::string text = R"(#version 330 core
#define SHINY 32
#define SET(x, v) x = v
out vec4 FragColor;
in vec3 Normal;
uniform vec3 lightPos;
uniform float gain = 0.5;
const vec3 kWeights[2] = vec3[2](vec3(1.0), vec3(0.5));
float half_(float x) { float y = x / 2; return y; }
float one() { return 1; }
void main() {
    vec3 lightPos = lightPos * 2.0; float a = half_(1.0); float b = half_(a);
    float t = 0.0;
    for (int i = 0; i < 2; t += 1.0, i++) t += kWeights[i].x;
    float c = a > b ? a : b;
    float d;
    SET(d, pow(c, SHINY));
    float e = 1;
    vec3 n = normalize(
        Normal +
        lightPos);
    FragColor = vec4(n * (d + e + t + one() + gain), 1);
}
)";
    const StageTree tree = StageTree::parse(Stage::Fragment, "short.frag", text);
    ASSERT_TRUE(tree.ok()) << tree.log();
    for (Dialect d : {Dialect::Core330, Dialect::Es300}) {
        for (bool record : {false, true}) {
            const PrintedStage p = printStage(tree, {d, record, false});
            ASSERT_TRUE(p.ok) << p.error;
            const StageTree again = StageTree::parse(Stage::Fragment, "printed", p.text);
            EXPECT_TRUE(again.ok()) << again.log() << "\n" << p.text;
        }
    }
    const PrintedStage p = printStage(tree, {Dialect::Core330, true, false});
    int halfReturns = 0;
    for (const Site& s : p.sites) halfReturns += s.root == "half_()";
    EXPECT_EQ(halfReturns, 1);  // one site, recorded per call
    // The local lightPos under a name of its own: the uniform it reads stays the uniform.
    EXPECT_NE(p.text.find("lightPos_2 = (lightPos * 2.0)"), std::string::npos) << p.text;
}

// The project's own solutions print and parse, vertex and fragment, both dialects.
TEST(GlslPrinter, TheProjectsSolutionsPrintAndParse) {
    for (const char* name :
         {"phong.vert", "phong.frag", "gouraud.vert", "gouraud.frag", "view_space.vert",
          "view_space.frag", "blinn.frag", "materials.frag", "lighting_maps.frag", "emission.frag",
          "diffuse.frag", "structs.frag", "light_casters_directional.frag",
          "light_casters_point.frag", "light_casters_spot_soft.frag", "light_casters_spot.frag"}) {
        const Stage stage =
            std::string(name).find(".vert") != std::string::npos ? Stage::Vertex : Stage::Fragment;
        const StageTree tree = StageTree::parse(stage, name, exerciseFile(name));
        ASSERT_TRUE(tree.ok()) << name << tree.log();
        for (Dialect d : {Dialect::Core330, Dialect::Es300}) {
            for (bool record : {false, true}) {
                SCOPED_TRACE(name);
                const PrintedStage p = printStage(tree, {d, record, false});
                ASSERT_TRUE(p.ok) << p.error;
                const StageTree again = StageTree::parse(stage, "printed", p.text);
                EXPECT_TRUE(again.ok()) << again.log() << "\n" << p.text;
            }
        }
    }
}

}  // namespace
}  // namespace phonglab::glsl
