// HeadlessContext: an OpenGL core (or ES) context through EGL with no display and no window.
#pragma once

#include <memory>
#include <string>

#include "platform/gl_context.h"

namespace phonglab {

// Desktop OpenGL 3.3 core (render, the tests), or OpenGL ES 3.0: WebGL2's API, so that the web
// page's shaders and render paths are tested against the reference without a browser.
enum class GlApi { DesktopCore, Es3 };

class HeadlessContext final : public GlContext {
  public:
    // Tries, in order: a hardware EGL device (EGL_EXT_platform_device, e.g. NVIDIA), Mesa's
    // surfaceless platform (llvmpipe where there is no GPU), then the default display. The
    // context is current when this returns. Throws std::runtime_error with every reason.
    explicit HeadlessContext(GlApi api = GlApi::DesktopCore);
    ~HeadlessContext() override;
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    void makeCurrent() override;
    std::string platformName() const override { return platform_; }

  private:
    struct Egl;
    std::unique_ptr<Egl> egl_;
    std::string platform_;
};

}  // namespace phonglab
