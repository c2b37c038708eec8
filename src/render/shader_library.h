// ShaderLibrary: finds shader files (embedded, or a folder given at run time) and assembles
// variants with their #defines and #includes, keeping file:line for the driver's messages.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gl/shader_program.h"

namespace phonglab {

// The largest shader file read (the folder's, an include, --custom): 1 MiB, a hundred times the
// largest of phonglab's own.
inline constexpr std::size_t kMaxShaderFileBytes = 1u << 20;

class ShaderLibrary {
  public:
    // The shaders built into the binary.
    ShaderLibrary() = default;
    // Files in `folder` take the place of the embedded ones of the same name, so a shader can be
    // edited without rebuilding (and broken on purpose by the tests).
    explicit ShaderLibrary(std::filesystem::path folder) : folder_(std::move(folder)) {}
    // The folder named by PHONGLAB_SHADER_DIR when it is set, else the embedded shaders.
    static ShaderLibrary fromEnvironment();

    // `name` ("custom_light.glsl") is read from `path` instead, wherever the rest come from: the
    // custom lighting function of --custom. Throws std::runtime_error naming the path when it is
    // not a readable file.
    void setFile(const std::string& name, const std::filesystem::path& path);
    // The name a program's stages know a file on disk by (a file of the folder: its name; one
    // given to setFile: its path, as given), or nullopt when it is none of the library's: what
    // a watcher's change means to SceneRenderer::reloadShaders.
    std::optional<std::string> nameOf(const std::filesystem::path& path) const;

    // GLSL ES 3.00 (WebGL2, an ES context): every stage's `#version 330 core` becomes
    // `#version 300 es` with high precision declared; the files are the same.
    void setEs(bool es) { es_ = es; }
    bool es() const { return es_; }

    // The file's text; throws std::runtime_error naming the file if there is none.
    std::string text(const std::string& name) const;

    // The stage for `file` with `defines` ("EVALUATE_VERTEX", "SPECULAR_BLINN true") after its
    // #version line and every `#include "x"` replaced by x's text (nested, each file once; a cycle
    // is an error), with each line's origin so that errors name the original file and line. An
    // include of a file in `omit` is left out altogether (the stage does not read it, so a live
    // edit of it does not touch the program).
    gl::ShaderStage stage(GLenum type, const std::string& file,
                          const std::vector<std::string>& defines,
                          const std::vector<std::string>& omit = {}) const;

  private:
    // Appends `file` (after its #version line, for the outermost) to the assembly, includes
    // expanded; throws naming file:line for a missing include or a cycle.
    void append(const std::string& file, void* assembly) const;

    std::optional<std::filesystem::path> folder_;
    bool es_ = false;
    std::map<std::string, std::filesystem::path> files_;
};

}  // namespace phonglab
