// The exceptions GL code throws: a failed GL step, with the driver's own words.
#pragma once

#include <stdexcept>
#include <string>

namespace phonglab::gl {

class GlError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Throws GlError naming `what` if glGetError reports anything (and drains the error queue);
// GL_OUT_OF_MEMORY reads "out of memory while <what>".
void checkGlError(const char* what);

// The current context's GL_RENDERER and GL_VERSION strings.
std::string rendererString();
std::string versionString();

// Throws GlError unless the current context is OpenGL 3.3 or newer (or OpenGL ES 3.0: WebGL2).
void requireGl33();

}  // namespace phonglab::gl
