// glslang's tree of the learner's shaders: every assignment named with its line and type.
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "glsl/glsl_tree.h"
#include "util/regular_file.h"

namespace phonglab::glsl {
namespace {

std::string listed(const ParsedStage& p) {
    std::ostringstream out;
    for (const Assignment& a : p.assignments) {
        out << a.line << ' ' << a.function << ' ' << a.type << ' ' << a.target << ' ' << a.op
            << '\n';
    }
    return out.str();
}

// The chapter's Phong fragment shader: each line that sets a variable, in order, with the
// variable's type; FragColor last.
TEST(GlslTree, TheChaptersFragmentShadersAssignmentsAreListedInOrder) {
    std::string path = PHONGLAB_SOURCE_DIR;
    path += "/tests/data/exercises/phong.frag";
    const ParsedStage p =
        parseStage(Stage::Fragment, "phong.frag", readRegularFile(path, 1 << 20, "a shader file"));
    ASSERT_TRUE(p.ok) << p.log;
    EXPECT_EQ(listed(p),
              "15 main float ambientStrength =\n"
              "16 main vec3 ambient =\n"
              "18 main vec3 norm =\n"
              "19 main vec3 lightDir =\n"
              "20 main float diff =\n"
              "21 main vec3 diffuse =\n"
              "23 main float specularStrength =\n"
              "24 main vec3 viewDir =\n"
              "25 main vec3 reflectDir =\n"
              "26 main float spec =\n"
              "27 main vec3 specular =\n"
              "29 main vec3 result =\n"
              "30 main vec4 FragColor =\n");
}

// Struct members, array elements, swizzles, compound assignments, a helper function, two
// statements on a line and one over three, an int literal where a float is due, a loop (its
// body before its increment, as it runs): each named as the learner wrote it.
TEST(GlslTree, MembersElementsSwizzlesAndHelpersAreNamed) {
    const std::string text = R"(#version 330 core
struct Light { vec3 position; float constant; };
uniform Light lights[2];
out vec4 FragColor;
float helper(float x) {
    float y = x * 2.0;
    return y;
}
void main() {
    Light l = lights[1];
    l.position = vec3(1.0); l.constant = 2.0;
    vec3 c = vec3(0.0);
    c.xy = vec2(0.5,
                0.25);
    c += vec3(helper(1.0));
    float f = 1;
    for (int i = 0; i < 2; i += 1) c *= 0.5;
    FragColor = vec4(c, f);
}
)";
    const ParsedStage p = parseStage(Stage::Fragment, "mine.frag", text);
    ASSERT_TRUE(p.ok) << p.log;
    EXPECT_EQ(listed(p),
              "6 helper float y =\n"
              "10 main Light l =\n"
              "11 main vec3 l.position =\n"
              "11 main float l.constant =\n"
              "12 main vec3 c =\n"
              "13 main vec2 c.xy =\n"
              "15 main vec3 c +=\n"
              "16 main float f =\n"
              "17 main int i =\n"
              "17 main vec3 c *=\n"  // the body runs before the loop's increment
              "17 main int i +=\n"
              "18 main vec4 FragColor =\n");
}

// The vertex stage: a matrix's type, the outputs and gl_Position.
TEST(GlslTree, TheVertexStagesMatricesAndOutputsAreNamed) {
    const ParsedStage p = parseStage(Stage::Vertex, "mine.vert", R"(#version 330 core
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
out vec3 FragPos;
out vec3 Normal;
uniform mat4 model, view, projection;
void main() {
    FragPos = vec3(model * vec4(aPos, 1.0));
    mat3 normalMatrix = transpose(inverse(mat3(model)));
    Normal = normalMatrix * aNormal;
    gl_Position = projection * view * vec4(FragPos, 1.0);
}
)");
    ASSERT_TRUE(p.ok) << p.log;
    EXPECT_EQ(listed(p),
              "8 main vec3 FragPos =\n"
              "9 main mat3 normalMatrix =\n"
              "10 main vec3 Normal =\n"
              "11 main vec4 gl_Position =\n");
}

// A program that does not compile says where, in glslang's words, and lists nothing.
TEST(GlslTree, AnErrorNamesTheFileAndLine) {
    const ParsedStage p =
        parseStage(Stage::Vertex, "broken.vert",
                   "#version 330 core\nvoid main() {\n  gl_Position = vec4(1.0)\n}\n");
    EXPECT_FALSE(p.ok);
    EXPECT_NE(p.log.find("broken.vert:4"), std::string::npos) << p.log;
    EXPECT_TRUE(p.assignments.empty());
}

}  // namespace
}  // namespace phonglab::glsl
