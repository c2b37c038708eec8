// Compile, link and uniform plumbing.
#include "gl/shader_program.h"

#include <regex>
#include <sstream>

#include <glm/gtc/type_ptr.hpp>

namespace phonglab::gl {

namespace {

const char* stageName(GLenum type) {
    switch (type) {
        case GL_VERTEX_SHADER:
            return "vertex";
        case GL_GEOMETRY_SHADER:
            return "geometry";
        case GL_FRAGMENT_SHADER:
            return "fragment";
        default:
            return "shader";
    }
}

std::string nameFor(const std::vector<std::string>& names, const std::string& index) {
    const std::size_t i = std::stoul(index);
    return i < names.size() ? names[i] : "source " + index;
}

ShaderName compile(const ShaderStage& stage) {
    ShaderName shader(glCreateShader(stage.type));
    const char* text = stage.text.c_str();
    glShaderSource(shader.id(), 1, &text, nullptr);
    glCompileShader(shader.id());
    GLint ok = 0;
    glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    if (ok == GL_TRUE) return shader;
    GLint length = 0;
    glGetShaderiv(shader.id(), GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader.id(), length, nullptr, log.data());
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    throw ShaderCompileError(std::string("the ") + stageName(stage.type) +
                             " shader does not compile:\n" +
                             translateInfoLog(log, stage.sourceNames));
}

}  // namespace

std::string translateInfoLog(const std::string& log, const std::vector<std::string>& sourceNames) {
    static const std::regex mesa(R"(^(\d+):(\d+)\((\d+)\):\s*)");
    static const std::regex nvidia(R"(^(\d+)\((\d+)\)\s*:\s*)");
    std::istringstream in(log);
    std::ostringstream out;
    std::string line;
    while (std::getline(in, line)) {
        std::smatch m;
        if (std::regex_search(line, m, mesa)) {
            out << nameFor(sourceNames, m[1]) << ':' << m[2] << ':' << m[3] << ": " << m.suffix();
        } else if (std::regex_search(line, m, nvidia)) {
            out << nameFor(sourceNames, m[1]) << ':' << m[2] << ": " << m.suffix();
        } else {
            out << line;
        }
        out << '\n';
    }
    std::string s = out.str();
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
}

ShaderProgram ShaderProgram::build(std::span<const ShaderStage> stages) {
    std::vector<ShaderName> shaders;
    for (const ShaderStage& stage : stages) shaders.push_back(compile(stage));
    ShaderProgram p;
    p.program_ = ProgramName(glCreateProgram());
    for (const ShaderName& s : shaders) glAttachShader(p.program_.id(), s.id());
    glLinkProgram(p.program_.id());
    for (const ShaderName& s : shaders) glDetachShader(p.program_.id(), s.id());
    GLint ok = 0;
    glGetProgramiv(p.program_.id(), GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        GLint length = 0;
        glGetProgramiv(p.program_.id(), GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
        glGetProgramInfoLog(p.program_.id(), length, nullptr, log.data());
        throw ShaderCompileError("the shader program does not link:\n" + log);
    }
    return p;
}

GLint ShaderProgram::location(const char* name) {
    auto it = locations_.find(name);
    if (it == locations_.end()) {
        it = locations_.emplace(name, glGetUniformLocation(program_.id(), name)).first;
    }
    return it->second;
}

void ShaderProgram::set(const char* name, int v) {
    glUniform1i(location(name), v);
}
void ShaderProgram::set(const char* name, float v) {
    glUniform1f(location(name), v);
}
void ShaderProgram::set(const char* name, const glm::vec3& v) {
    glUniform3fv(location(name), 1, glm::value_ptr(v));
}
void ShaderProgram::set(const char* name, const glm::mat3& v) {
    glUniformMatrix3fv(location(name), 1, GL_FALSE, glm::value_ptr(v));
}
void ShaderProgram::set(const char* name, const glm::mat4& v) {
    glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(v));
}

}  // namespace phonglab::gl
