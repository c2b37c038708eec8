// A broken shader names its file and line, whether the error is in a file or in an #include.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "support/shading_shorthand.h"

#include "gl/gl_fixture.h"
#include "render/embedded_shaders.h"
#include "render/render_image.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;

// Copies the embedded shaders to a folder and replaces line `line` (1-based) of `file`.
fs::path brokenShaderFolder(const std::string& tag, const std::string& file, int line) {
    const fs::path dir = fs::path(PHONGLAB_TEST_TMP) / ("shaders-" + tag);
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const EmbeddedShader& s : embeddedShaders()) {
        std::ofstream out(dir / std::string(s.name));
        if (s.name != file) {
            out << s.text;
            continue;
        }
        std::istringstream in{std::string(s.text)};
        int n = 0;
        for (std::string l; std::getline(in, l);) {
            out << (++n == line ? "this is not glsl;" : l) << '\n';
        }
    }
    return dir;
}

int lineOf(const std::string& file, const std::string& needle) {
    for (const EmbeddedShader& s : embeddedShaders()) {
        if (s.name != file) continue;
        std::istringstream in{std::string(s.text)};
        int n = 0;
        for (std::string l; std::getline(in, l);) {
            ++n;
            if (l.find(needle) != std::string::npos) return n;
        }
    }
    return -1;
}

class ShaderErrors : public test::GlTest {};

std::string errorOf(const fs::path& dir, ShadingModel m) {
    SceneRenderer renderer{ShaderLibrary(dir)};
    Scene s;
    s.width = 16;
    s.height = 16;
    test::useShading(s, m);
    try {
        renderImage(renderer, s);
    } catch (const gl::ShaderCompileError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST_F(ShaderErrors, NameTheFileAndLineInTheMainFile) {
    const int line = lineOf("object.frag", "out vec4 FragColor;");
    ASSERT_GT(line, 3);
    const std::string msg =
        errorOf(brokenShaderFolder("frag", "object.frag", line), ShadingModel::Phong);
    EXPECT_NE(msg.find("object.frag:" + std::to_string(line) + ":"), std::string::npos) << msg;
    EXPECT_NE(msg.find("fragment"), std::string::npos) << msg;
}

TEST_F(ShaderErrors, NameTheIncludedFileAndItsOwnLine) {
    const int line = lineOf("lighting.glsl", "float specularPower(float cosine, float shininess)");
    ASSERT_GT(line, 3);
    const std::string msg =
        errorOf(brokenShaderFolder("include", "lighting.glsl", line), ShadingModel::Phong);
    EXPECT_NE(msg.find("lighting.glsl:" + std::to_string(line) + ":"), std::string::npos) << msg;
}

TEST_F(ShaderErrors, LinesAfterAnIncludeKeepTheirNumbers) {
    const int line = lineOf("object.vert", "layout(location = 1) in vec3 aNormal;");
    ASSERT_GT(line, 5);
    const std::string msg =
        errorOf(brokenShaderFolder("after-include", "object.vert", line), ShadingModel::Gouraud);
    EXPECT_NE(msg.find("object.vert:" + std::to_string(line) + ":"), std::string::npos) << msg;
}

TEST_F(ShaderErrors, TheGeometryStageOfFlatShading) {
    const int line = lineOf("object_flat.geom", "layout(triangles) in;");
    const std::string msg =
        errorOf(brokenShaderFolder("geom", "object_flat.geom", line), ShadingModel::Flat);
    EXPECT_NE(msg.find("object_flat.geom:" + std::to_string(line) + ":"), std::string::npos) << msg;
}

TEST(ShaderInfoLog, TranslatesMesaAndNvidiaFormats) {
    const std::vector<std::string> names = {"a.frag", "lighting.glsl"};
    EXPECT_EQ(gl::translateInfoLog("0:12(3): error: syntax error", names),
              "a.frag:12:3: error: syntax error");
    EXPECT_EQ(gl::translateInfoLog("1(7) : error C0000: syntax error", names),
              "lighting.glsl:7: error C0000: syntax error");
    EXPECT_EQ(gl::translateInfoLog("something else", names), "something else");
}

}  // namespace
}  // namespace phonglab
