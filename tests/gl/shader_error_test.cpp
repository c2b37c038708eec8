// A broken shader names its file and line, whether the error is in a file or in an #include.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "support/shading_shorthand.h"

#include "gl/gl_fixture.h"
#include "render/embedded_shaders.h"
#include "render/render_image.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;

// Copies the embedded shaders to a folder and replaces line `line` (1-based) of `file`.
fs::path brokenShaderFolder(const std::string& tag, const std::string& file, int line,
                            const std::string& replacement = "this is not glsl;") {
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
            out << (++n == line ? replacement : l) << '\n';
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

TEST_F(ShaderErrors, ATypeErrorInAnIncludedFileNamesThatFile) {
    // Mesa reports semantic errors with source string 0 whatever #line said; the stage's line
    // origins still name the included file.
    const int line = lineOf("lighting.glsl", "return reflect(incident, normal);");
    ASSERT_GT(line, 3);
    const std::string msg = errorOf(
        brokenShaderFolder("type-error", "lighting.glsl", line, "    float broken = vec3(1.0);"),
        ShadingModel::Phong);
    EXPECT_NE(msg.find("lighting.glsl:" + std::to_string(line) + ":"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("object.vert:"), std::string::npos) << msg;
}

// A folder of small shader files for the include tests.
fs::path includeFolder(const std::string& tag,
                       const std::vector<std::pair<std::string, std::string>>& files) {
    const fs::path dir = fs::path(PHONGLAB_TEST_TMP) / ("shaders-" + tag);
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const auto& [name, text] : files) std::ofstream(dir / name) << text;
    return dir;
}

TEST(ShaderIncludes, NestWithEachFileOnceAndLinesTracedToTheirFiles) {
    const auto dir = includeFolder(
        "nested",
        {{"main.frag",
          "#version 330 core\n#include \"a.glsl\"\n#include \"b.glsl\"\nvoid main() {}\n"},
         {"a.glsl", "// a\n#include \"b.glsl\"\nfloat a() { return b(); }\n"},
         {"b.glsl", "float b() { return 1.0; }\n"}});
    const gl::ShaderStage st =
        ShaderLibrary(dir).stage(GL_FRAGMENT_SHADER, "main.frag", {"SOME_DEFINE 1"});
    // b.glsl once, before a's function that needs it.
    EXPECT_EQ(st.text.find("float b()"), st.text.rfind("float b()"));
    EXPECT_LT(st.text.find("float b()"), st.text.find("float a()"));
    // The origin of each line: "float a()" is a.glsl line 3; "void main" main.frag line 4.
    std::istringstream in(st.text);
    int n = 0;
    for (std::string l; std::getline(in, l);) {
        const gl::LineOrigin& o = st.origins.at(static_cast<std::size_t>(n++));
        if (l.rfind("float a()", 0) == 0) {
            EXPECT_EQ(st.sourceNames.at(static_cast<std::size_t>(o.source)), "a.glsl");
            EXPECT_EQ(o.line, 3);
        }
        if (l.rfind("void main", 0) == 0) {
            EXPECT_EQ(st.sourceNames.at(static_cast<std::size_t>(o.source)), "main.frag");
            EXPECT_EQ(o.line, 4);
        }
    }
    EXPECT_EQ(static_cast<std::size_t>(n), st.origins.size());
    EXPECT_EQ(gl::translateInfoLog("0:" + std::to_string(n) + "(1): error: x", st.sourceNames,
                                   st.origins),
              "main.frag:4:1: error: x");
}

// A chain of includes deeper than 64 is refused with the line that went one too deep, where a
// chain of 20,000 overflowed the stack; 64 deep is assembled.
TEST(ShaderIncludes, AChainTooDeepIsRefusedByItsLineNotByTheStack) {
    auto chain = [](int depth) {
        std::vector<std::pair<std::string, std::string>> files = {
            {"main.frag", "#version 330 core\n#include \"f1.glsl\"\n"}};
        for (int i = 1; i <= depth; ++i) {
            files.emplace_back(
                "f" + std::to_string(i) + ".glsl",
                i < depth ? "#include \"f" + std::to_string(i + 1) + ".glsl\"\n" : "float x;\n");
        }
        return files;
    };
    const auto fits = includeFolder("deep-63", chain(63));  // main.frag and 63: 64 deep
    EXPECT_NE(ShaderLibrary(fits).stage(GL_FRAGMENT_SHADER, "main.frag", {}).text.find("float x;"),
              std::string::npos);
    const auto deep = includeFolder("deep-20000", chain(20000));
    try {
        ShaderLibrary(deep).stage(GL_FRAGMENT_SHADER, "main.frag", {});
        FAIL() << "a chain of 20,000 includes was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(
                      "f63.glsl:1: #include \"f64.glsl\": includes nested more than 64 deep "
                      "(from main.frag)"),
                  std::string::npos)
            << e.what();
    }
}

TEST(ShaderIncludes, ACycleIsNamedAsACycleAndAMissingFileByItsLine) {
    const auto cycle =
        includeFolder("cycle", {{"main.frag", "#version 330 core\n#include \"a.glsl\"\n"},
                                {"a.glsl", "#include \"b.glsl\"\n"},
                                {"b.glsl", "\n#include \"a.glsl\"\n"}});
    try {
        ShaderLibrary(cycle).stage(GL_FRAGMENT_SHADER, "main.frag", {});
        FAIL() << "a cycle was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("b.glsl:2: #include cycle: main.frag -> a.glsl -> "
                                             "b.glsl -> a.glsl"),
                  std::string::npos)
            << e.what();
    }
    const auto missing = includeFolder(
        "missing", {{"main.frag", "#version 330 core\n\n#include \"nowhere.glsl\"\n"}});
    try {
        ShaderLibrary(missing).stage(GL_FRAGMENT_SHADER, "main.frag", {});
        FAIL() << "a missing include was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("main.frag:3: #include \"nowhere.glsl\""),
                  std::string::npos)
            << e.what();
    }
}

// An include names a file of the shader folder: a path out of it had been read (and its first
// line echoed in the compiler's message), /dev/zero read until memory ran out. A folder, a FIFO
// and a NUL byte are each named as what they are, on the file that has them.
TEST(ShaderIncludes, StayInsideTheFolderAndNameWhatIsWrong) {
    const auto folder = includeFolder(
        "escape", {{"up.frag", "#version 330 core\n#include \"../../../../../etc/passwd\"\n"},
                   {"abs.frag", "#version 330 core\n\n#include \"/dev/zero\"\n"},
                   {"dir.frag", "#version 330 core\n#include \"sub\"\n"},
                   {"nul.frag", "#version 330 core\n#include \"nul.glsl\"\n"},
                   {"nul.glsl", std::string("float a;\nfloat b;\0\n", 19)}});
    std::filesystem::create_directories(folder / "sub");
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"up.frag",
         "up.frag:2: #include \"../../../../../etc/passwd\": an include names a file "
         "of the shader folder"},
        {"abs.frag",
         "abs.frag:3: #include \"/dev/zero\": an include names a file of the "
         "shader folder"},
        {"dir.frag", "dir.frag:2: #include \"sub\": " + (folder / "sub").string() +
                         ": is a folder, not a file"},
        {"nul.frag", "nul.glsl:2: a NUL byte"},
    };
    for (const auto& [file, expected] : cases) {
        try {
            ShaderLibrary(folder).stage(GL_FRAGMENT_SHADER, file, {});
            ADD_FAILURE() << file << " was accepted";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
            EXPECT_EQ(std::string(e.what()).find("root:"), std::string::npos) << e.what();
        }
    }
}

TEST_F(ShaderErrors, LinesAfterAnIncludeKeepTheirNumbers) {
    const int line = lineOf("object.vert", "layout(location = LOCATION_NORMAL) in vec3 aNormal;");
    ASSERT_GT(line, 5);
    const std::string msg =
        errorOf(brokenShaderFolder("after-include", "object.vert", line), ShadingModel::Gouraud);
    EXPECT_NE(msg.find("object.vert:" + std::to_string(line) + ":"), std::string::npos) << msg;
}

TEST_F(ShaderErrors, TheFaceNormalsOfFlatShading) {
    // Flat shading's corners (no geometry stage): a line only its variant compiles.
    const int line =
        lineOf("object.vert", "layout(location = LOCATION_SECOND_CORNER) in vec3 aSecond;");
    const std::string msg =
        errorOf(brokenShaderFolder("flat", "object.vert", line), ShadingModel::Flat);
    EXPECT_NE(msg.find("object.vert:" + std::to_string(line) + ":"), std::string::npos) << msg;
}

TEST(ShaderInfoLog, TranslatesMesaNvidiaAndAngleFormats) {
    const std::vector<std::string> names = {"a.frag", "lighting.glsl"};
    EXPECT_EQ(gl::translateInfoLog("0:12(3): error: syntax error", names),
              "a.frag:12:3: error: syntax error");
    EXPECT_EQ(gl::translateInfoLog("1(7) : error C0000: syntax error", names),
              "lighting.glsl:7: error C0000: syntax error");
    // The browsers' WebGL (ANGLE), as the web page's editors see it.
    EXPECT_EQ(gl::translateInfoLog("ERROR: 0:16: 'vec3' : syntax error", names),
              "a.frag:16: 'vec3' : syntax error");
    EXPECT_EQ(gl::translateInfoLog("something else", names), "something else");
}

}  // namespace
}  // namespace phonglab
