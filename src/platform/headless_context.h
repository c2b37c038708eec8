// HeadlessContext: an OpenGL core context through EGL with no display and no window.
#pragma once

#include <memory>
#include <string>

#include "platform/gl_context.h"

namespace phonglab {

class HeadlessContext final : public GlContext {
  public:
    // Tries, in order: a hardware EGL device (EGL_EXT_platform_device, e.g. NVIDIA), Mesa's
    // surfaceless platform (llvmpipe where there is no GPU), then the default display. The
    // context is current when this returns. Throws std::runtime_error with every reason.
    HeadlessContext();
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
