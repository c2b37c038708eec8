// ShaderLibrary: finds shader files (embedded, or a folder given at run time) and assembles
// variants with their #defines and #includes, keeping file:line for the driver's messages.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gl/shader_program.h"

namespace phonglab {

class ShaderLibrary {
  public:
    // The shaders built into the binary.
    ShaderLibrary() = default;
    // Files in `folder` take the place of the embedded ones of the same name, so a shader can be
    // edited without rebuilding (and broken on purpose by the tests).
    explicit ShaderLibrary(std::filesystem::path folder) : folder_(std::move(folder)) {}
    // The folder named by PHONGLAB_SHADER_DIR when it is set, else the embedded shaders.
    static ShaderLibrary fromEnvironment();

    // The file's text; throws std::runtime_error naming the file if there is none.
    std::string text(const std::string& name) const;

    // The stage for `file` with `defines` ("GOURAUD", "USE_BLINN true") after its #version line
    // and every `#include "x"` replaced by x's text (nested, each file once; a cycle is an
    // error), with each line's origin so that errors name the original file and line.
    gl::ShaderStage stage(GLenum type, const std::string& file,
                          const std::vector<std::string>& defines) const;

  private:
    // Appends `file` (after its #version line, for the outermost) to the assembly, includes
    // expanded; throws naming file:line for a missing include or a cycle.
    void append(const std::string& file, void* assembly) const;

    std::optional<std::filesystem::path> folder_;
};

}  // namespace phonglab
