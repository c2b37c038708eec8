// ShaderProgram: compiles and links GLSL stages; errors name the file and line they come from.
#pragma once

#include <span>
#include <string>
#include <vector>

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

    // Connects the uniform block `name` to a binding point. Throws GlError if the program has
    // no such block or its size differs from the C++ struct's: a block is never silently
    // skipped. Uniforms outside blocks are refused at build time, so no uniform is set by a
    // name that can miss.
    void bindBlock(const char* name, GLuint binding, std::size_t expectedSize);
    // The byte offset of a block member ("FrameBlock.lightCount") as the driver laid it out,
    // or -1; the tests hold these against the C++ structs' offsetof.
    GLint memberOffset(const char* member) const;

  private:
    ProgramName program_;
};

}  // namespace phonglab::gl
