// OffscreenTarget: the renderer's own framebuffer (RGBA8 colour, 24-bit depth, no stencil).
#pragma once

#include "gl/gl_object.h"
#include "image/image.h"

namespace phonglab {

class OffscreenTarget {
  public:
    // Throws gl::GlError if the driver cannot make the framebuffer complete.
    OffscreenTarget(int width, int height);

    void bind() const;
    int width() const { return width_; }
    int height() const { return height_; }

    // Reads the colour attachment back as an image with its rows top first.
    Image readback() const;
    // The same into an existing image of the right size (no allocation per frame).
    void readbackInto(Image& img) const;

  private:
    int width_;
    int height_;
    gl::FramebufferName framebuffer_;
    gl::RenderbufferName color_;
    // Depth only: on llvmpipe a depth buffer with stencil bits whose stencil is never cleared
    // makes every clear slow, and nothing here uses a stencil.
    gl::RenderbufferName depth_;
};

}  // namespace phonglab
