// Building the learner's program and setting the chapter's uniforms.
#include "render/learner_program.h"

#include <regex>

#include <glm/gtc/type_ptr.hpp>

#include "render/vertex_layout.h"
#include "util/regular_file.h"

namespace phonglab {

namespace {
constexpr std::size_t kMaxShaderBytes = std::size_t{1} << 20;  // as the shader folder's files

gl::ShaderStage stageOf(GLenum type, const std::string& path, const std::string& text) {
    gl::ShaderStage s;
    s.type = type;
    s.text = text;
    s.sourceNames = {path};
    return s;
}
}  // namespace

std::string learnerSourceFor(const std::string& text, bool es) {
    if (!es) return text;
    static const std::regex version(R"(^[ \t]*#[ \t]*version[ \t]+330([ \t]+core)?[ \t]*$)",
                                    std::regex::multiline);
    // #line 2: the learner's next line keeps its number under the added precision line.
    return std::regex_replace(
        text, version, "#version 300 es\nprecision highp float; precision highp int;\n#line 2",
        std::regex_constants::format_first_only);
}

LearnerProgram LearnerProgram::build(const LearnerShaderFiles& files, bool es) {
    return fromSource(files, readRegularFile(files.vertex, kMaxShaderBytes, "a shader file"),
                      readRegularFile(files.fragment, kMaxShaderBytes, "a shader file"), es);
}

LearnerProgram LearnerProgram::fromSource(const LearnerShaderFiles& files,
                                          const std::string& vertexText,
                                          const std::string& fragmentText, bool es) {
    LearnerProgram p;
    p.vertexText_ = vertexText;
    p.fragmentText_ = fragmentText;
    const gl::ShaderStage stages[] = {
        stageOf(GL_VERTEX_SHADER, files.vertex, learnerSourceFor(p.vertexText_, es)),
        stageOf(GL_FRAGMENT_SHADER, files.fragment, learnerSourceFor(p.fragmentText_, es))};
    const gl::ShaderProgram::AttributeBinding attributes[] = {{"aPos", location::kPosition},
                                                              {"aNormal", location::kNormal}};
    p.program_ = gl::ShaderProgram::buildOpen(stages, attributes);
    const GLuint id = p.program_.id();
    const GLint aPos = glGetAttribLocation(id, "aPos");
    if (aPos < 0) {
        throw gl::ShaderCompileError(files.vertex +
                                     ": the vertex shader has no input aPos (the chapter's "
                                     "`layout (location = 0) in vec3 aPos;`, used)");
    }
    if (aPos != static_cast<GLint>(location::kPosition)) {
        throw gl::ShaderCompileError(files.vertex + ": aPos is at location " +
                                     std::to_string(aPos) + "; phonglab's meshes give it at 0");
    }
    const GLint aNormal = glGetAttribLocation(id, "aNormal");
    if (aNormal >= 0 && aNormal != static_cast<GLint>(location::kNormal)) {
        throw gl::ShaderCompileError(files.vertex + ": aNormal is at location " +
                                     std::to_string(aNormal) + "; phonglab's meshes give it at 1");
    }
    for (std::size_t i = 0; i < std::size(kChapterUniformNames); ++i) {
        p.locations_[i] = glGetUniformLocation(id, kChapterUniformNames[i]);
    }
    std::string set;
    for (const char* n : kChapterUniformNames) set += (set.empty() ? "" : ", ") + std::string(n);
    for (const std::string& name : p.program_.looseUniformNames()) {
        bool known = false;
        for (const char* n : kChapterUniformNames) known = known || name == n;
        if (!known) {
            p.warnings_.push_back("uniform " + name +
                                  " is declared but phonglab does not set it (it sets " + set +
                                  "); it keeps its initial value, 0 unless it has an initializer");
        }
    }
    return p;
}

void LearnerProgram::use() const {
    program_.use();
}

void LearnerProgram::setObject(const ChapterUniforms& u) const {
    auto mat = [&](int i, const glm::mat4& m) {
        if (locations_[i] >= 0) glUniformMatrix4fv(locations_[i], 1, GL_FALSE, glm::value_ptr(m));
    };
    auto vec = [&](int i, const glm::vec3& v) {
        if (locations_[i] >= 0) glUniform3fv(locations_[i], 1, glm::value_ptr(v));
    };
    mat(kModelUniform, u.model);
    mat(kViewUniform, u.view);
    mat(kProjectionUniform, u.projection);
    vec(kLightPosUniform, u.lightPos);
    vec(kViewPosUniform, u.viewPos);
    vec(kLightColorUniform, u.lightColor);
    vec(kObjectColorUniform, u.objectColor);
    if (locations_[kTimeUniform] >= 0) glUniform1f(locations_[kTimeUniform], u.time);
}

}  // namespace phonglab
