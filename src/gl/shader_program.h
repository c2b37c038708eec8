// ShaderProgram: compiles and links GLSL stages; errors name the file and line they come from.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "gl/gl_error.h"
#include "gl/gl_object.h"

namespace phonglab::gl {

// Where one line of a stage's text came from: file sourceNames[source], line `line`.
struct LineOrigin {
    int source = 0;
    int line = 1;
};

// One stage's GLSL, assembled from files. `origins[i]` says where line i + 1 of the text came
// from, so that a driver's "0:12(3): error" becomes "lighting.glsl:7:3" whatever the driver does
// with #line (Mesa drops the source number from semantic errors). Without origins, a line's
// source-string number S names sourceNames[S].
struct ShaderStage {
    GLenum type;
    std::string text;
    std::vector<std::string> sourceNames;
    std::vector<LineOrigin> origins;
    // A message quotes the line it names from here (through `origins`) when set: the learner's
    // own file, where `text` was printed from it (the page's GLSL ES), not the printed line.
    std::string quotedText;
};

class ShaderCompileError : public GlError {
  public:
    using GlError::GlError;
};

// Rewrites the source-string numbers at the start of each line of a driver's info log (Mesa's
// "0:12(3):" and NVIDIA's "0(12) :") into file names. Given the stage's `text`, each message is
// followed by the line it points at.
std::string translateInfoLog(const std::string& log, const std::vector<std::string>& sourceNames,
                             const std::vector<LineOrigin>& origins = {},
                             const std::string& text = {}, const std::string& quotedText = {});

class ShaderProgram {
  public:
    ShaderProgram() = default;
    // A sampler's texture unit, fixed when the program is built (a lighting map's unit).
    struct SamplerBinding {
        const char* name;
        GLint unit;
    };
    // Throws ShaderCompileError with the translated log of the first stage that fails. The
    // `samplers` are the only loose uniforms allowed, each set to its unit here once (a listed
    // one may be inactive in some variants: it then reads nothing). With samplers, the program is
    // left in use.
    static ShaderProgram build(std::span<const ShaderStage> stages,
                               std::span<const SamplerBinding> samplers = {});
    // The same for a program that sets uniforms by name (the naive render path, the chapter's
    // way): any loose uniform not in `looseUniforms` is refused. A listed one may be inactive
    // (optimized out in some variants); the tests check that each is active in one.
    static ShaderProgram buildWithLooseUniforms(std::span<const ShaderStage> stages,
                                                std::span<const char* const> looseUniforms,
                                                std::span<const SamplerBinding> samplers = {});

    // A program written outside phonglab (the learner's own shaders, the chapter's interface):
    // loose uniforms are allowed, and each of `attributes` (name, location) is bound before the
    // link, so that a vertex shader without layout qualifiers still reads the mesh's attributes.
    struct AttributeBinding {
        const char* name;
        GLuint location;
    };
    static ShaderProgram buildOpen(std::span<const ShaderStage> stages,
                                   std::span<const AttributeBinding> attributes);
    // The active uniforms outside blocks, by name ("model", "material.diffuse").
    std::vector<std::string> looseUniformNames() const;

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
    // glGetUniformLocation, asked every time as the chapter's Shader::setMat4 does (the naive
    // path measures what that costs); -1 when the uniform is inactive.
    GLint uniformLocation(const char* name) const {
        return glGetUniformLocation(program_.id(), name);
    }

  private:
    static ShaderProgram linked(std::span<const ShaderStage> stages,
                                std::span<const AttributeBinding> attributes);
    ProgramName program_;
};

}  // namespace phonglab::gl
