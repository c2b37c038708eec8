// GlContext: what the renderer needs from a platform, a current OpenGL 3.3+ core context.
#pragma once

#include <string>

namespace phonglab {

// Implemented by a windowless EGL context (HeadlessContext) and a GLFW window (LabWindow).
class GlContext {
  public:
    virtual ~GlContext() = default;
    virtual void makeCurrent() = 0;
    // How the context was made, e.g. "EGL surfaceless (Mesa)" or "GLFW window".
    virtual std::string platformName() const = 0;
};

}  // namespace phonglab
