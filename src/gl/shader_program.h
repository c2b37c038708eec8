// ShaderProgram: compiles and links GLSL stages; errors name the file and line they come from.
#pragma once

#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "gl/gl_error.h"
#include "gl/gl_object.h"

namespace phonglab::gl {

// One stage's GLSL. The text may carry `#line N S` directives; sourceNames[S] is the file that
// source-string number S stands for, so that a driver's "0:12(3): error" becomes "x.frag:12:3".
struct ShaderStage {
    GLenum type;
    std::string text;
    std::vector<std::string> sourceNames;
};

class ShaderCompileError : public GlError {
  public:
    using GlError::GlError;
};

// Rewrites the source-string numbers at the start of each line of a driver's info log (Mesa's
// "0:12(3):" and NVIDIA's "0(12) :") into file names.
std::string translateInfoLog(const std::string& log, const std::vector<std::string>& sourceNames);

class ShaderProgram {
  public:
    ShaderProgram() = default;
    // Throws ShaderCompileError with the translated log of the first stage that fails.
    static ShaderProgram build(std::span<const ShaderStage> stages);

    void use() const { glUseProgram(program_.id()); }
    GLuint id() const { return program_.id(); }

    // Setters look a name up once; a name the linker removed (unused) is silently skipped,
    // because which uniforms a variant uses differs between shading models.
    void set(const char* name, int v);
    void set(const char* name, float v);
    void set(const char* name, const glm::vec3& v);
    void set(const char* name, const glm::mat3& v);
    void set(const char* name, const glm::mat4& v);

  private:
    GLint location(const char* name);
    ProgramName program_;
    std::unordered_map<std::string, GLint> locations_;
};

}  // namespace phonglab::gl
