// Compile, link and uniform plumbing.
#include "gl/shader_program.h"

#include <algorithm>
#include <regex>
#include <sstream>
#include <string_view>

#include "util/signal_cleanup.h"

namespace phonglab::gl {

namespace {

const char* stageName(GLenum type) {
    switch (type) {
        case GL_VERTEX_SHADER:
            return "vertex";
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
    const CrashActivity activity(
        "compiling the shader " +
            (stage.sourceNames.empty() ? std::string(stageName(stage.type)) : stage.sourceNames[0]),
        true);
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
    throw ShaderCompileError(
        std::string("the ") + stageName(stage.type) + " shader does not compile:\n" +
        translateInfoLog(log, stage.sourceNames, stage.origins, stage.text, stage.quotedText));
}

// The program's active uniforms outside blocks, by name.
std::vector<std::string> looseUniformsOf(GLuint program) {
    std::vector<std::string> out;
    GLint count = 0;
    glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
    for (GLuint i = 0; i < static_cast<GLuint>(count); ++i) {
        GLint block = -1;
        glGetActiveUniformsiv(program, 1, &i, GL_UNIFORM_BLOCK_INDEX, &block);
        if (block >= 0) continue;
        char name[256] = {};
        GLsizei length = 0;
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(program, i, sizeof name, &length, &size, &type, name);
        out.emplace_back(name, static_cast<std::size_t>(length));
    }
    return out;
}

// Every uniform lives in a std140 block whose C++ struct is checked; a loose uniform would be
// set by name, and a misspelt name fails silently, so none is allowed.
void requireOnlyBlockUniforms(GLuint program, std::span<const char* const> allowed = {}) {
    for (const std::string& name : looseUniformsOf(program)) {
        if (std::any_of(allowed.begin(), allowed.end(),
                        [&](const char* a) { return std::string_view(a) == name; })) {
            continue;
        }
        throw ShaderCompileError("uniform " + name +
                                 " is outside a uniform block; put it in blocks.glsl");
    }
}

}  // namespace

std::string translateInfoLog(const std::string& log, const std::vector<std::string>& sourceNames,
                             const std::vector<LineOrigin>& origins, const std::string& text,
                             const std::string& quotedText) {
    auto linesOf = [](const std::string& all) {
        std::vector<std::string> out;
        std::istringstream t(all);
        for (std::string l; std::getline(t, l);) out.push_back(l);
        return out;
    };
    const std::vector<std::string> textLines = linesOf(text);
    const std::vector<std::string> quotedLines = linesOf(quotedText);
    // The line a message points at, as "  | code", so that the error reads without opening the
    // file. No caret: Mesa's columns are off by a token or two, and a caret would point wrong.
    auto quote = [&](const std::string& line) {
        std::size_t n = std::stoul(line);
        if (!quotedText.empty() && n >= 1 && n <= origins.size()) {
            n = static_cast<std::size_t>(origins[n - 1].line);
            if (n < 1 || n > quotedLines.size()) return std::string();
            return "\n  | " + quotedLines[n - 1];
        }
        if (n < 1 || n > textLines.size()) return std::string();
        return "\n  | " + textLines[n - 1];
    };
    // With origins, the line number alone says where: the file and its own line.
    auto where = [&](const std::string& source, const std::string& line) {
        const std::size_t n = std::stoul(line);
        if (n >= 1 && n <= origins.size()) {
            const LineOrigin& o = origins[n - 1];
            return nameFor(sourceNames, std::to_string(o.source)) + ':' + std::to_string(o.line);
        }
        return nameFor(sourceNames, source) + ':' + line;
    };
    static const std::regex mesa(R"(^(\d+):(\d+)\((\d+)\):\s*)");
    static const std::regex nvidia(R"(^(\d+)\((\d+)\)\s*:\s*)");
    // ANGLE (the browsers' WebGL): "ERROR: 0:16: 'vec3' : syntax error".
    static const std::regex angle(R"(^(?:ERROR|WARNING): (\d+):(\d+):\s*)");
    std::istringstream in(log);
    std::ostringstream out;
    std::string line;
    while (std::getline(in, line)) {
        std::smatch m;
        if (std::regex_search(line, m, mesa)) {
            out << where(m[1], m[2]) << ':' << m[3] << ": " << m.suffix() << quote(m[2]);
        } else if (std::regex_search(line, m, nvidia) || std::regex_search(line, m, angle)) {
            out << where(m[1], m[2]) << ": " << m.suffix() << quote(m[2]);
        } else {
            out << line;
        }
        out << '\n';
    }
    std::string s = out.str();
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
}

ShaderProgram ShaderProgram::build(std::span<const ShaderStage> stages,
                                   std::span<const SamplerBinding> samplers) {
    return buildWithLooseUniforms(stages, {}, samplers);
}

ShaderProgram ShaderProgram::buildWithLooseUniforms(std::span<const ShaderStage> stages,
                                                    std::span<const char* const> looseUniforms,
                                                    std::span<const SamplerBinding> samplers) {
    ShaderProgram p = linked(stages, {});
    std::vector<const char*> allowed(looseUniforms.begin(), looseUniforms.end());
    for (const SamplerBinding& b : samplers) allowed.push_back(b.name);
    requireOnlyBlockUniforms(p.program_.id(), allowed);
    if (!samplers.empty()) {
        // Left in use: the program that was may since have been deleted, and binding its name
        // again would be an error (every draw uses its own program first anyway).
        glUseProgram(p.program_.id());
        for (const SamplerBinding& b : samplers) {
            const GLint at = glGetUniformLocation(p.program_.id(), b.name);
            if (at >= 0) glUniform1i(at, b.unit);
        }
    }
    return p;
}

ShaderProgram ShaderProgram::buildOpen(std::span<const ShaderStage> stages,
                                       std::span<const AttributeBinding> attributes) {
    return linked(stages, attributes);
}

std::vector<std::string> ShaderProgram::looseUniformNames() const {
    return looseUniformsOf(program_.id());
}

ShaderProgram ShaderProgram::linked(std::span<const ShaderStage> stages,
                                    std::span<const AttributeBinding> attributes) {
    std::vector<ShaderName> shaders;
    for (const ShaderStage& stage : stages) shaders.push_back(compile(stage));
    ShaderProgram p;
    p.program_ = ProgramName(glCreateProgram());
    for (const ShaderName& s : shaders) glAttachShader(p.program_.id(), s.id());
    for (const AttributeBinding& a : attributes) {
        glBindAttribLocation(p.program_.id(), a.location, a.name);
    }
    {
        std::string names;
        for (const ShaderStage& stage : stages) {
            if (!stage.sourceNames.empty())
                names += (names.empty() ? "" : " and ") + stage.sourceNames[0];
        }
        const CrashActivity activity("linking the shader program of " + names, true);
        glLinkProgram(p.program_.id());
    }
    for (const ShaderName& s : shaders) glDetachShader(p.program_.id(), s.id());
    GLint ok = 0;
    glGetProgramiv(p.program_.id(), GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        GLint length = 0;
        glGetProgramiv(p.program_.id(), GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
        glGetProgramInfoLog(p.program_.id(), length, nullptr, log.data());
        log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
        throw ShaderCompileError("the shader program does not link:\n" + log);
    }
    return p;
}

void ShaderProgram::bindBlock(const char* name, GLuint binding, std::size_t expectedSize) {
    const GLuint index = glGetUniformBlockIndex(program_.id(), name);
    if (index == GL_INVALID_INDEX) {
        throw GlError(std::string("the shader program has no uniform block ") + name);
    }
    GLint size = 0;
    glGetActiveUniformBlockiv(program_.id(), index, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
    if (size != static_cast<GLint>(expectedSize)) {
        throw GlError(std::string("uniform block ") + name + " is " + std::to_string(size) +
                      " bytes in the shader but " + std::to_string(expectedSize) + " in C++");
    }
    glUniformBlockBinding(program_.id(), index, binding);
}

GLint ShaderProgram::memberOffset(const char* member) const {
    GLuint index = GL_INVALID_INDEX;
    glGetUniformIndices(program_.id(), 1, &member, &index);
    if (index == GL_INVALID_INDEX) return -1;
    GLint offset = -1;
    glGetActiveUniformsiv(program_.id(), 1, &index, GL_UNIFORM_OFFSET, &offset);
    return offset;
}

}  // namespace phonglab::gl
