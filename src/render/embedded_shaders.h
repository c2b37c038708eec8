// The GLSL files of shaders/ and exercises/, compiled into the binary (see
// cmake/EmbedShaders.cmake).
#pragma once

#include <string_view>
#include <vector>

namespace phonglab {

struct EmbeddedShader {
    std::string_view name;  // file name, e.g. "object.frag"
    std::string_view text;
};

const std::vector<EmbeddedShader>& embeddedShaders();
// The exercises' starter files of exercises/ (`phonglab exercise start`), the same way.
const std::vector<EmbeddedShader>& embeddedStarters();

}  // namespace phonglab
